// Stencils (the FPM "clouds"): for every node, the node itself and its nearest neighbours in
// the node's own metric, so that a stretched cloud gets a stretched stencil. Only nodes that
// the centre sees (the segment crosses no boundary segment) are taken, so a stencil never
// reaches across a crack or a hole. Balance rule: the nearest candidate of every quadrant
// (in the metric-normalised frame) that has one among the 8n nearest is taken first, then
// the rest by distance; at the boundary the quadrants outside the domain are empty and the
// stencil is one-sided.
#pragma once

#include "mfp/core/point_cloud.hpp"

#include <memory>
#include <vector>

namespace mfp::solver {

class StencilBuilder {
 public:
  explicit StencilBuilder(const core::PointCloud& cloud);
  ~StencilBuilder();
  StencilBuilder(const StencilBuilder&) = delete;
  StencilBuilder& operator=(const StencilBuilder&) = delete;

  // The stencil of node i with n nodes (fewer when fewer are reachable), centre first,
  // deterministic (ties by node id). Thread-safe.
  std::vector<int> build(int i, int n) const { return build(i, n, cloud_.metric[i]); }
  // The same in another metric (the solver's fallback for nodes whose own metric does not
  // match their neighbourhood).
  std::vector<int> build(int i, int n, const core::Metric2& metric) const;
  // The metric distance (in m) from p to the nearest boundary or crack segment, or +infinity
  // when none is within `radius` metric units. Thread-safe.
  double boundary_distance(const core::Vec2& p, const core::Metric2& m, double radius) const;

 private:
  struct Impl;
  const core::PointCloud& cloud_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mfp::solver
