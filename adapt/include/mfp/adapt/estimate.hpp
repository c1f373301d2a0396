// Error estimation from the computed solution alone.
//  - recover_hessians: a cubic weighted least-squares fit of nodal values over each node's
//    stencil (20 nodes) gives the Hessian at the node.
//  - directional errors along stencil edges from |H|: e_ij = 1/2 d_ij^T |H_i| d_ij, the
//    interpolation error of a quadratic along the edge.
//  - the nodal estimate is |u_quadratic - u_cubic|: the difference between the solution
//    with the quadratic basis and the one with the cubic basis (a higher-order recovery).
#pragma once

#include "mfp/core/point_cloud.hpp"
#include "mfp/solver/stencil.hpp"

#include <Eigen/Core>

#include <vector>

namespace mfp::adapt {

// `stencils` is a StencilBuilder over `cloud` (built once, shared by both calls).
std::vector<Eigen::Matrix2d> recover_hessians(const core::PointCloud& cloud, const solver::StencilBuilder& stencils,
                                              const std::vector<double>& u, int stencil_size = 20);

// For each node, its stencil neighbours (12 nearest, the node excluded) and the directional
// error estimate along each edge.
std::vector<std::vector<std::pair<int, double>>> directional_errors(const core::PointCloud& cloud,
                                                                    const solver::StencilBuilder& stencils,
                                                                    const std::vector<Eigen::Matrix2d>& hessians,
                                                                    bool anisotropic, int stencil_size = 12);

}  // namespace mfp::adapt
