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
  std::vector<int> build(int i, int n) const { return build(i, n, metric(i)); }
  // The same in another metric (the solver's fallback for nodes whose own metric does not
  // match their neighbourhood).
  std::vector<int> build(int i, int n, const core::Metric2& metric) const;
  // The metric distance (in m) from p to the nearest boundary or crack segment, or +infinity
  // when none is within `radius` metric units (flat domains). Thread-safe.
  double boundary_distance(const core::Vec2& p, const core::Metric2& m, double radius) const;

  // Whether the cloud lies on a surface model (then the frames below are tangent planes).
  bool on_surface() const;
  // Node i's metric in the frame of its stencil: PointCloud::metric on a flat domain, the
  // restriction of PointCloud::metric3 to the tangent plane on a surface.
  const core::Metric2& metric(int i) const;
  // The coordinates of node j in the frame of node i: its parameters on a flat domain, its
  // projection onto i's tangent plane (origin at node i) on a surface.
  core::Vec2 local(int i, int j) const;
  // The components of a vector in space along node i's tangent basis (surface clouds).
  core::Vec2 tangent_components(int i, const core::Vec3& v) const;
  // Surface clouds: the outward unit conormal of a node on the surface's boundary in its
  // tangent basis (normal to the boundary there, pointing away from the surface's nodes;
  // zero elsewhere), and a vector of node i's tangent basis in space.
  core::Vec2 conormal(int i) const;
  core::Vec3 in_space(int i, const core::Vec2& v) const;
  // Surface clouds: whether node j is unfolded into node i's frame, across a fold between
  // their patches (docs/surfaces.md, "Folds"); false on a flat domain.
  bool across_fold(int i, int j) const;
  // The matrix taking vectors of node j's frame to node i's: T_i^T T_j on a surface (T the
  // tangent bases), the identity on a flat domain.
  Eigen::Matrix2d to_frame_of(int i, int j) const;
  // A metric of node i's tangent plane as a 3D tensor: T M T^T + n n^T sqrt(det M), whose
  // restriction to the plane is M (the normal direction takes the mean spacing). Surfaces.
  Eigen::Matrix3d lifted(int i, const core::Metric2& m) const;
  // Whether node i lies on a boundary of the surface (a curve that is not a shared model edge
  // or seam); on a flat domain, whether it is a boundary node.
  bool on_boundary(int i) const;

 private:
  std::vector<int> build_on_surface(int i, int n, const core::Metric2& metric) const;
  struct Impl;
  const core::PointCloud& cloud_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mfp::solver
