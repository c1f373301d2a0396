#include "work_cloud.hpp"

#include "mfp/core/error.hpp"

#include <algorithm>
#include <cstdint>

namespace mfp::generator::detail {

WorkCloud::WorkCloud(const BoundaryNodes& boundary, const core::MetricField& field, const core::Box2& bounds, std::size_t max_nodes)
    : field_(field), segments_(boundary.segments), bounds_(bounds), index_(bounds), max_nodes_(max_nodes) {
  const core::PointCloud& b = boundary.cloud;
  boundary_count_ = b.size();
  pos_ = b.uv;
  metric_ = b.metric;
  kind_ = b.kind;
  alive_.assign(b.size(), 1);
  for (std::size_t i = 0; i < b.size(); ++i) index_.insert(static_cast<int>(i), pos_[i]);
}

int WorkCloud::add(const Vec2& p, const Metric2& m) {
  if (pos_.size() >= max_nodes_)
    throw core::InputError(
        {"", 0, 0, "generator.max_points"},
        "the cloud grew past " + std::to_string(max_nodes_) + " nodes while generating; raise generator.max_points or coarsen the metric");
  const int id = static_cast<int>(pos_.size());
  pos_.push_back(p);
  metric_.push_back(m);
  alive_.push_back(1);
  index_.insert(id, p);
  ++alive_interior_;
  return id;
}

void WorkCloud::remove(int id) {
  MFP_CHECK(interior(id) && alive_[id], "only alive interior nodes can be removed");
  index_.remove(id, pos_[id]);
  alive_[id] = 0;
  --alive_interior_;
}

void WorkCloud::move(int id, const Vec2& p, const Metric2& m) {
  MFP_CHECK(interior(id) && alive_[id], "only alive interior nodes can move");
  index_.remove(id, pos_[id]);
  pos_[id] = p;
  metric_[id] = m;
  index_.insert(id, p);
}

bool WorkCloud::clear_of_nodes(const Vec2& p, const Metric2& m, double limit, int ignore) const {
  // A pair distance 0.5 (l(m) + l(M_q)) < limit needs l(m) < 2 limit: the ellipse of
  // radius 2 limit around p holds every node that can violate it.
  return index_.query_ellipse_until(p, m, 2.0 * limit,
                                    [&](int id, const Vec2& q) { return id == ignore || !(pair_distance(p, m, q, metric_[id]) < limit); });
}

namespace {
// Interleaves the bits of two 21-bit integers.
std::uint64_t morton(std::uint32_t x, std::uint32_t y) {
  auto spread = [](std::uint64_t v) {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  return spread(x) | (spread(y) << 1);
}
}  // namespace

void WorkCloud::compact_in_space_order() {
  const double scale = static_cast<double>((1u << 21) - 1);
  const Vec2 lo = bounds_.lo, size = bounds_.size();
  std::vector<std::pair<std::uint64_t, int>> order;
  order.reserve(alive_interior_);
  for (std::size_t id = boundary_count_; id < pos_.size(); ++id) {
    if (!alive_[id]) continue;
    const Vec2 f = (pos_[id] - lo).cwiseQuotient(size).cwiseMax(0.0).cwiseMin(1.0) * scale;
    order.emplace_back(morton(static_cast<std::uint32_t>(f.x()), static_cast<std::uint32_t>(f.y())), static_cast<int>(id));
  }
  std::sort(order.begin(), order.end());
  std::vector<Vec2> pos(pos_.begin(), pos_.begin() + boundary_count_);
  std::vector<Metric2> metric(metric_.begin(), metric_.begin() + boundary_count_);
  for (const auto& [key, id] : order) {
    pos.push_back(pos_[id]);
    metric.push_back(metric_[id]);
  }
  pos_ = std::move(pos);
  metric_ = std::move(metric);
  alive_.assign(pos_.size(), 1);
  index_ = core::PointIndex(bounds_);  // the old tree's memory back first, for the new one to reuse
  index_ = core::PointIndex(bounds_, pos_);
}

core::PointCloud WorkCloud::extract(const core::PointCloud& boundary_cloud) const {
  core::PointCloud out = boundary_cloud;
  out.reserve(boundary_count_ + alive_interior_);
  for (std::size_t id = boundary_count_; id < pos_.size(); ++id) {
    if (!alive_[id]) continue;
    const Vec2& p = pos_[id];
    out.add(p, core::Vec3(p.x(), p.y(), 0.0), NodeKind::Interior, -1, Vec2::Zero(), metric_[id]);
  }
  return out;
}

}  // namespace mfp::generator::detail
