#include "mfp/solver/stencil.hpp"

#include "mfp/core/point_index.hpp"
#include "mfp/core/segment_index.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mfp::solver {

using core::Vec2;

struct StencilBuilder::Impl {
  core::PointIndex index;
  core::SegmentIndex segments;
  Impl(const core::Box2& b, std::vector<core::BoundarySegment> segs) : index(b), segments(std::move(segs)) {}
};

namespace {
core::Box2 bounds_of(const core::PointCloud& c) {
  core::Box2 b;
  for (const auto& p : c.uv) b.extend(p);
  return b.inflated(1e-9 * (1.0 + b.diagonal()));
}
}  // namespace

namespace {
std::vector<core::BoundarySegment> segments_of(const core::PointCloud& c) {
  std::vector<core::BoundarySegment> out;
  out.reserve(c.segments.size());
  for (const auto& s : c.segments) out.push_back({s[0], s[1], c.uv[s[0]], c.uv[s[1]]});
  return out;
}
}  // namespace

StencilBuilder::StencilBuilder(const core::PointCloud& cloud)
    : cloud_(cloud), impl_(std::make_unique<Impl>(bounds_of(cloud), segments_of(cloud))) {
  for (std::size_t i = 0; i < cloud.size(); ++i) impl_->index.insert(static_cast<int>(i), cloud.uv[i]);
}

StencilBuilder::~StencilBuilder() = default;

double StencilBuilder::boundary_distance(const Vec2& p, const core::Metric2& m, double radius) const {
  return impl_->segments.metric_distance(p, m, radius);
}

std::vector<int> StencilBuilder::build(int i, int n, const core::Metric2& m) const {
  const Vec2 p = cloud_.uv[i];
  const Eigen::Matrix2d L = m.sqrt().matrix();
  const int p_node = cloud_.kind[i] == core::NodeKind::Interior ? -1 : i;
  struct Candidate {
    double d;
    int id;
    int quadrant;
  };
  // Quadrant frame: the coordinate axes inside, the tangent and inward normal at the boundary.
  Vec2 axis_a(1.0, 0.0), axis_b(0.0, 1.0);
  if (p_node >= 0 && cloud_.normal[i].squaredNorm() > 0.0) {
    axis_b = -cloud_.normal[i];
    axis_a = Vec2(axis_b.y(), -axis_b.x());
  }
  std::vector<Candidate> cand, visible;
  // Collects the `want` nearest candidates and scans them, nearest first, for visible ones;
  // the scan stops as soon as it holds n - 1 of them and one in every quadrant (the
  // selection below is then the same as from a longer list). Returns whether it stopped so.
  auto collect = [&](std::size_t want) {
    // Unit spacing in the metric: a disc of radius R holds about pi R^2 nodes.
    double radius = std::sqrt(static_cast<double>(want) / std::numbers::pi) + 1.0;
    for (int attempt = 0; attempt < 12; ++attempt, radius *= 2.0) {
      cand.clear();
      const double r2 = radius * radius;
      impl_->index.query_ellipse(p, m, radius, [&](int j, const Vec2& q) {
        if (j == i) return;
        const Vec2 xi = L * (q - p);
        const double d2 = xi.squaredNorm();
        if (d2 > r2) return;
        const Vec2 dq = q - p;
        cand.push_back({d2, j, (dq.dot(axis_a) >= 0 ? 0 : 1) + (dq.dot(axis_b) >= 0 ? 0 : 2)});
      });
      if (cand.size() >= want || cand.size() + 1 >= cloud_.size()) break;
    }
    std::sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& b) { return a.d < b.d || (a.d == b.d && a.id < b.id); });
    if (cand.size() > want) cand.resize(want);
    visible.clear();
    bool seen[4] = {false, false, false, false};
    int quadrants_seen = 0;
    for (const Candidate& c : cand) {
      if (quadrants_seen == 4 && static_cast<int>(visible.size()) >= n - 1) return true;
      const int q_node = cloud_.kind[c.id] == core::NodeKind::Interior ? -1 : c.id;
      if (impl_->segments.crosses(p, cloud_.uv[c.id], p_node, q_node)) continue;
      visible.push_back(c);
      if (!seen[c.quadrant]) {
        seen[c.quadrant] = true;
        ++quadrants_seen;
      }
    }
    return quadrants_seen == 4 && static_cast<int>(visible.size()) >= n - 1;
  };
  // The 3n nearest suffice for most nodes; the 8n nearest where a quadrant is still empty
  // (at the boundary, and next to abrupt changes of spacing).
  if (!collect(static_cast<std::size_t>(3 * n))) collect(static_cast<std::size_t>(8 * n));
  std::vector<int> stencil{i};
  std::vector<char> taken(visible.size(), 0);
  for (int quadrant = 0; quadrant < 4 && static_cast<int>(stencil.size()) < n; ++quadrant) {
    for (std::size_t k = 0; k < visible.size(); ++k)
      if (visible[k].quadrant == quadrant) {
        stencil.push_back(visible[k].id);
        taken[k] = 1;
        break;
      }
  }
  for (std::size_t k = 0; k < visible.size() && static_cast<int>(stencil.size()) < n; ++k)
    if (!taken[k]) stencil.push_back(visible[k].id);
  // Centre first, the rest by id for a canonical order.
  std::sort(stencil.begin() + 1, stencil.end());
  return stencil;
}

}  // namespace mfp::solver
