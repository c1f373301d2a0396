#include "mfp/core/segment_index.hpp"

#include "mfp/core/error.hpp"
#include "mfp/core/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
  // About one segment per cell, at most 2048 cells a side, and at most 64 cells per segment
  // (plus 4096): a few tiny segments (a hole of radius 1e-6 in a domain of size 1e-3) must
  // not make the median a cell size that asks for millions of empty cells.
  const double max_cells = 64.0 * static_cast<double>(segments_.size()) + 4096.0;
  const double by_count = std::sqrt(bounds_.size().x() * bounds_.size().y() / max_cells);
  cell_ = std::max({median, extent / 2048.0, by_count, 1e-300});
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
  for (int i = 0; i < static_cast<int>(segments_.size()); ++i) for_cells(segments_[i], [&](int k) { items_[fill[k]++] = i; });
  row_start_.assign(static_cast<std::size_t>(ny_) + 1, 0);
  for (int r = 0; r < ny_; ++r) {
    for (int c = 0; c < nx_; ++c)
      if (count[r * nx_ + c + 1] > 0) occupied_.push_back(c);
    row_start_[r + 1] = static_cast<int>(occupied_.size());
  }
  // The Chebyshev distance transform of the occupied cells: two chamfer passes with the
  // eight neighbours are exact for this distance.
  std::vector<int> d(static_cast<std::size_t>(nx_) * ny_);
  for (std::size_t k = 0; k < d.size(); ++k) d[k] = count[k + 1] > 0 ? 0 : 255;
  auto relax = [&](int r, int c, int dr, int dc) {
    const int rr = r + dr, cc = c + dc;
    if (rr < 0 || rr >= ny_ || cc < 0 || cc >= nx_) return;
    int& here = d[static_cast<std::size_t>(r) * nx_ + c];
    here = std::min(here, d[static_cast<std::size_t>(rr) * nx_ + cc] + 1);
  };
  for (int r = 0; r < ny_; ++r)
    for (int c = 0; c < nx_; ++c) {
      relax(r, c, -1, -1);
      relax(r, c, -1, 0);
      relax(r, c, -1, 1);
      relax(r, c, 0, -1);
    }
  for (int r = ny_ - 1; r >= 0; --r)
    for (int c = nx_ - 1; c >= 0; --c) {
      relax(r, c, 1, 1);
      relax(r, c, 1, 0);
      relax(r, c, 1, -1);
      relax(r, c, 0, 1);
    }
  clearance_.assign(d.begin(), d.end());
}

int SegmentIndex::column(double x) const {
  const double c = std::floor((x - bounds_.lo.x()) / cell_);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(nx_ - 1)));
}

int SegmentIndex::row(double y) const {
  const double r = std::floor((y - bounds_.lo.y()) / cell_);
  return static_cast<int>(std::clamp(r, 0.0, static_cast<double>(ny_ - 1)));
}

// A segment stored in several cells is visited once per cell: harmless for the questions
// asked here (any crossing, smallest distance).
template <class Visit>
bool SegmentIndex::visit_row(int r, int c0, int c1, Visit&& visit) const {
  c0 = std::max(c0, 0);
  c1 = std::min(c1, nx_ - 1);
  for (int c = c0; c <= c1; ++c) {
    const int k = r * nx_ + c;
    for (int j = cell_start_[k]; j < cell_start_[k + 1]; ++j)
      if (!visit(items_[j])) return false;
  }
  return true;
}

template <class Visit>
void SegmentIndex::visit_along(const Vec2& p, const Vec2& q, Visit&& visit) const {
  Box2 box;
  box.extend(p);
  box.extend(q);
  if (segments_.empty() || !box.overlaps(bounds_)) return;
  const int r0 = row(box.lo.y()), r1 = row(box.hi.y());
  const double dy = q.y() - p.y();
  for (int r = r0; r <= r1; ++r) {
    // The x range of the segment within the row's band of y, widened by a cell each side
    // (so that rounding in the interpolation never loses a cell it touches).
    double x_lo = box.lo.x(), x_hi = box.hi.x();
    if (r0 != r1 && dy != 0.0) {
      const double y_lo = std::max(box.lo.y(), bounds_.lo.y() + r * cell_), y_hi = std::min(box.hi.y(), bounds_.lo.y() + (r + 1) * cell_);
      const double xa = p.x() + (q.x() - p.x()) * std::clamp((y_lo - p.y()) / dy, 0.0, 1.0);
      const double xb = p.x() + (q.x() - p.x()) * std::clamp((y_hi - p.y()) / dy, 0.0, 1.0);
      x_lo = std::min(xa, xb);
      x_hi = std::max(xa, xb);
    }
    if (!visit_row(r, column(x_lo) - 1, column(x_hi) + 1, visit)) return;
  }
}

template <class Visit>
void SegmentIndex::visit_ellipse(const Vec2& p, const Metric2& m, double radius, Visit&& visit) const {
  const Vec2 half = m.ellipse_half_widths(radius);
  const Box2 box = Box2::around(p, half.x(), half.y());
  if (segments_.empty() || !box.overlaps(bounds_)) return;
  const double a = m.a(), b = m.b(), c = m.c(), r2 = radius * radius;
  // On the line y = p.y + t the ellipse spans dx in [(-b t - w) / a, (-b t + w) / a] with
  // w = sqrt(b^2 t^2 - a (c t^2 - r^2)). Over a band of t the span is widest at the band's
  // edges or at the ellipse's rightmost point (t = -b / c half.x) or leftmost (its negative).
  const double t_right = -b / c * half.x();
  auto ends = [&](double t, double& lo, double& hi) {
    const double w = std::sqrt(std::max(0.0, b * b * t * t - a * (c * t * t - r2)));
    lo = std::min(lo, (-b * t - w) / a);
    hi = std::max(hi, (-b * t + w) / a);
  };
  const int r0 = row(box.lo.y()), r1 = row(box.hi.y());
  for (int r = r0; r <= r1; ++r) {
    const double t_lo = std::max(box.lo.y(), bounds_.lo.y() + r * cell_) - p.y();
    const double t_hi = std::min(box.hi.y(), bounds_.lo.y() + (r + 1) * cell_) - p.y();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    ends(t_lo, lo, hi);
    ends(t_hi, lo, hi);
    if (t_lo <= t_right && t_right <= t_hi) ends(t_right, lo, hi);
    if (t_lo <= -t_right && -t_right <= t_hi) ends(-t_right, lo, hi);
    if (!visit_row(r, column(p.x() + lo) - 1, column(p.x() + hi) + 1, visit)) return;
  }
}

int SegmentIndex::find_crossing(const Vec2& p, const Vec2& q, int p_node, int q_node) const {
  if (segments_.empty()) return -1;  // (and the grid has no cells)
  {
    // visit_along visits the rows between p's and q's and the columns between theirs with
    // one more on each side (and one for rounding in the row's span): all within this
    // Chebyshev distance of p's cell.
    const int reach = std::max(std::abs(column(p.x()) - column(q.x())) + 2, std::abs(row(p.y()) - row(q.y())));
    if (clear_within(p, reach)) return -1;
  }
  bool hit = false;
  int found = -1;
  // Segments whose boxes miss [p, q]'s (closed boxes) cannot meet it: a cheap exact test
  // before the four orientations.
  const double lo_x = std::min(p.x(), q.x()), hi_x = std::max(p.x(), q.x());
  const double lo_y = std::min(p.y(), q.y()), hi_y = std::max(p.y(), q.y());
  visit_along(p, q, [&](int i) {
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
    } else if (std::max(s.p0.x(), s.p1.x()) < lo_x || std::min(s.p0.x(), s.p1.x()) > hi_x || std::max(s.p0.y(), s.p1.y()) < lo_y ||
               std::min(s.p0.y(), s.p1.y()) > hi_y) {
      hit = false;
    } else {
      hit = segments_intersect(p, q, s.p0, s.p1);
    }
    if (hit) found = i;
    return !hit;
  });
  return found;
}

double SegmentIndex::metric_distance(const Vec2& p, const Metric2& m, double radius) const {
  if (segments_.empty()) return std::numeric_limits<double>::infinity();  // (and the grid has no cells)
  {
    // visit_ellipse visits the rows of the ellipse's box and its columns with one more on
    // each side (and one for rounding in the row's span): all within this Chebyshev
    // distance of p's cell.
    const Vec2 half = m.ellipse_half_widths(radius);
    const int reach =
        std::max(std::max(std::abs(column(p.x() + half.x()) - column(p.x())), std::abs(column(p.x() - half.x()) - column(p.x()))) + 2,
                 std::max(std::abs(row(p.y() + half.y()) - row(p.y())), std::abs(row(p.y() - half.y()) - row(p.y()))));
    if (clear_within(p, reach)) return std::numeric_limits<double>::infinity();
  }
  double best = std::numeric_limits<double>::infinity();
  visit_ellipse(p, m, radius, [&](int i) {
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
  for (int n = row_start_[r]; n < row_start_[r + 1] && occupied_[n] <= c_last; ++n) {
    const int c = occupied_[n];
    const int k = r * nx_ + c;
    for (int j = cell_start_[k]; j < cell_start_[k + 1]; ++j) {
      const BoundarySegment& s = segments_[items_[j]];
      // A segment is counted in the first cell of this row that holds it.
      if (c != std::max(0, column(std::min(s.p0.x(), s.p1.x())))) continue;
      const bool up = s.p0.y() <= p.y() && p.y() < s.p1.y();
      const bool down = s.p1.y() <= p.y() && p.y() < s.p0.y();
      if (!up && !down) {
        // Horizontal segment through p, or not straddling: p on it means not inside.
        if (s.p0.y() == p.y() && s.p1.y() == p.y() && std::min(s.p0.x(), s.p1.x()) <= p.x() && p.x() <= std::max(s.p0.x(), s.p1.x()))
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
