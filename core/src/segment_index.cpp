#include "mfp/core/segment_index.hpp"

#include "mfp/core/error.hpp"
#include "mfp/core/predicates.hpp"

#include <algorithm>
#include <cmath>

namespace mfp::core {

SegmentIndex::SegmentIndex(std::vector<BoundarySegment> segments) : segments_(std::move(segments)) {
  if (segments_.empty()) return;  // every query answers "nothing there"
  std::vector<double> lengths;
  lengths.reserve(segments_.size());
  for (const auto& s : segments_) {
    bounds_.extend(s.p0);
    bounds_.extend(s.p1);
    lengths.push_back((s.p1 - s.p0).norm());
  }
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  const double median = lengths[lengths.size() / 2];
  const double extent = std::max(bounds_.size().x(), bounds_.size().y());
  // About one segment per cell, and at most 2048 cells a side.
  cell_ = std::max({median, extent / 2048.0, 1e-300});
  bounds_ = bounds_.inflated(0.5 * cell_);
  nx_ = std::max(1, static_cast<int>(std::ceil(bounds_.size().x() / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(bounds_.size().y() / cell_)));

  std::vector<int> count(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  auto for_cells = [&](const BoundarySegment& s, auto&& f) {
    const int c0 = column(std::min(s.p0.x(), s.p1.x())), c1 = column(std::max(s.p0.x(), s.p1.x()));
    const int r0 = row(std::min(s.p0.y(), s.p1.y())), r1 = row(std::max(s.p0.y(), s.p1.y()));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) f(r * nx_ + c);
  };
  for (const auto& s : segments_) for_cells(s, [&](int k) { ++count[k + 1]; });
  cell_start_.assign(count.size(), 0);
  for (std::size_t k = 1; k < count.size(); ++k) cell_start_[k] = cell_start_[k - 1] + count[k];
  items_.resize(cell_start_.back());
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < static_cast<int>(segments_.size()); ++i)
    for_cells(segments_[i], [&](int k) { items_[fill[k]++] = i; });
}

int SegmentIndex::column(double x) const {
  const double c = std::floor((x - bounds_.lo.x()) / cell_);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(nx_ - 1)));
}

int SegmentIndex::row(double y) const {
  const double r = std::floor((y - bounds_.lo.y()) / cell_);
  return static_cast<int>(std::clamp(r, 0.0, static_cast<double>(ny_ - 1)));
}

template <class Visit>
void SegmentIndex::visit_box(const Box2& box, Visit&& visit) const {
  // A segment stored in several cells is visited once per cell: harmless for the questions
  // asked here (any crossing, smallest distance).
  if (segments_.empty() || !box.overlaps(bounds_)) return;
  const int c0 = column(box.lo.x()), c1 = column(box.hi.x());
  const int r0 = row(box.lo.y()), r1 = row(box.hi.y());
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const int k = r * nx_ + c;
      for (int j = cell_start_[k]; j < cell_start_[k + 1]; ++j) {
        if (!visit(items_[j])) return;
      }
    }
  }
}

int SegmentIndex::find_crossing(const Vec2& p, const Vec2& q, int p_node, int q_node) const {
  Box2 box;
  box.extend(p);
  box.extend(q);
  bool hit = false;
  int found = -1;
  visit_box(box, [&](int i) {
    const BoundarySegment& s = segments_[i];
    const bool at_p = p_node >= 0 && (s.node0 == p_node || s.node1 == p_node);
    const bool at_q = q_node >= 0 && (s.node0 == q_node || s.node1 == q_node);
    if (at_p && at_q) {
      // [p, q] is this very boundary segment: it lies on the boundary, it does not cross it.
      hit = false;
    } else if (at_p || at_q) {
      const Vec2& common = at_p ? p : q;
      const Vec2& other = at_p ? q : p;
      const Vec2& far = (s.node0 == (at_p ? p_node : q_node)) ? s.p1 : s.p0;
      hit = segments_intersect_beyond_common_end(common, other, far);
    } else {
      hit = segments_intersect(p, q, s.p0, s.p1);
    }
    if (hit) found = i;
    return !hit;
  });
  return found;
}

double SegmentIndex::metric_distance(const Vec2& p, const Metric2& m, double radius) const {
  const Vec2 half = m.ellipse_half_widths(radius);
  double best = std::numeric_limits<double>::infinity();
  visit_box(Box2::around(p, half.x(), half.y()), [&](int i) {
    const BoundarySegment& s = segments_[i];
    best = std::min(best, m.distance_to_segment(p, s.p0, s.p1));
    return true;
  });
  return best <= radius ? best : std::numeric_limits<double>::infinity();
}

bool SegmentIndex::contains(const Vec2& p) const {
  if (segments_.empty()) return false;
  if (!(p.y() > bounds_.lo.y() && p.y() < bounds_.hi.y() && p.x() > bounds_.lo.x())) return false;
  const int r = row(p.y());
  const int c_last = column(p.x());
  int crossings = 0;
  for (int c = 0; c <= c_last; ++c) {
    const int k = r * nx_ + c;
    for (int j = cell_start_[k]; j < cell_start_[k + 1]; ++j) {
      const BoundarySegment& s = segments_[items_[j]];
      // A segment is counted in the first cell of this row that holds it.
      if (c != std::max(0, column(std::min(s.p0.x(), s.p1.x())))) continue;
      const bool up = s.p0.y() <= p.y() && p.y() < s.p1.y();
      const bool down = s.p1.y() <= p.y() && p.y() < s.p0.y();
      if (!up && !down) {
        // Horizontal segment through p, or not straddling: p on it means not inside.
        if (s.p0.y() == p.y() && s.p1.y() == p.y() && std::min(s.p0.x(), s.p1.x()) <= p.x() &&
            p.x() <= std::max(s.p0.x(), s.p1.x()))
          return false;
        continue;
      }
      const int o = orient2d(s.p0, s.p1, p);
      if (o == 0) return false;
      if ((up && o < 0) || (down && o > 0)) ++crossings;
    }
  }
  return (crossings & 1) == 1;
}

}  // namespace mfp::core
