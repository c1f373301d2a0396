// The generator's working state: every node (control, boundary, interior) with its metric,
// a dynamic spatial index over them, and the boundary segments. Shared by the phases in
// offsetting.cpp, deletion.cpp, insertion.cpp, smoothing.cpp and connectivity.cpp.
#pragma once

#include "mfp/core/metric_field.hpp"
#include "mfp/core/point_cloud.hpp"
#include "mfp/core/point_index.hpp"
#include "mfp/core/segment_index.hpp"
#include "mfp/generator/boundary.hpp"

#include <cstddef>
#include <vector>

namespace mfp::generator::detail {

using core::Metric2;
using core::NodeKind;
using core::Vec2;

// The distance between two nodes used by every proximity test: the mean of the metric
// lengths of pq seen from p and from q (the paper's l(M_p, p, q) for a constant metric).
inline double pair_distance(const Vec2& p, const Metric2& mp, const Vec2& q, const Metric2& mq) {
  return 0.5 * (mp.distance(p, q) + mq.distance(p, q));
}

class WorkCloud {
 public:
  // Takes the boundary nodes; interior nodes are added by the phases.
  WorkCloud(const BoundaryNodes& boundary, const core::MetricField& field, const core::Box2& bounds, std::size_t max_nodes);

  const core::MetricField& field() const { return field_; }
  const core::SegmentIndex& segments() const { return segments_; }
  std::size_t size() const { return pos_.size(); }
  std::size_t boundary_count() const { return boundary_count_; }
  std::size_t alive_interior() const { return alive_interior_; }
  const Vec2& pos(int id) const { return pos_[id]; }
  const Metric2& metric(int id) const { return metric_[id]; }
  NodeKind kind(int id) const { return id < static_cast<int>(boundary_count_) ? kind_[id] : NodeKind::Interior; }
  bool alive(int id) const { return alive_[id]; }
  bool interior(int id) const { return id >= static_cast<int>(boundary_count_); }

  // Adds an interior node (throws when the cloud grows past the node budget).
  int add(const Vec2& p, const Metric2& m);
  void remove(int id);
  void move(int id, const Vec2& p, const Metric2& m);

  // The boundary node id at p, or -1 for interior nodes (for the crossing tests).
  int boundary_id(int id) const { return interior(id) ? -1 : id; }
  bool visible(int a, int b) const { return !segments_.crosses(pos_[a], pos_[b], boundary_id(a), boundary_id(b)); }
  // The segment from node `from` to the point p crosses no boundary segment.
  bool can_reach(int from, const Vec2& p) const { return !segments_.crosses(pos_[from], p, boundary_id(from), -1); }
  // Metric distance (in m) from p to the boundary is at least `limit`.
  bool clear_of_boundary(const Vec2& p, const Metric2& m, double limit) const { return !(segments_.metric_distance(p, m, limit) < limit); }
  // Every alive node other than `ignore` is at pair distance >= limit (limit <= 1) from p.
  bool clear_of_nodes(const Vec2& p, const Metric2& m, double limit, int ignore = -1) const;

  // The node index's version and whether its nodes inside `box` (their set or their order)
  // changed after version v: core::PointIndex::changed_since.
  std::uint64_t index_version() const { return index_.version(); }
  bool index_changed_since(const core::Box2& box, std::uint64_t v) const { return index_.changed_since(box, v); }

  // Calls f(id) for every alive node q != self with l(m, p, q) <= r.
  template <class F>
  void for_each_in_ellipse(const Vec2& p, const Metric2& m, double r, int self, F&& f) const {
    index_.query_ellipse(p, m, r, [&](int id, const Vec2&) {
      if (id != self) f(id);
    });
  }

  // Drops deleted nodes and renumbers the interior nodes along a Morton (Z-order) curve, so
  // that nodes close in space are close in memory (and in the final numbering). Rebuilds
  // the spatial index in that order.
  void compact_in_space_order();

  // The alive nodes as a cloud: control, boundary, then interior in id order.
  core::PointCloud extract(const core::PointCloud& boundary_cloud) const;

 private:
  const core::MetricField& field_;
  core::SegmentIndex segments_;
  core::Box2 bounds_;
  core::PointIndex index_;
  std::vector<Vec2> pos_;
  std::vector<Metric2> metric_;
  std::vector<NodeKind> kind_;
  std::vector<char> alive_;
  std::size_t boundary_count_ = 0;
  std::size_t alive_interior_ = 0;
  std::size_t max_nodes_ = 0;
};

}  // namespace mfp::generator::detail
