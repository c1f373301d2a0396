// The leading singular functions of a scalar elliptic operator at the domain's corners, and
// the fits enriched with them (docs/solver.md, "Corner singularities").
//
// At a corner of interior angle omega between two straight edges, the solution of a
// second-order elliptic problem behaves as r^lambda times an angular function, with
// lambda = pi / omega for Dirichlet or flux conditions on both edges and pi / (2 omega)
// for one of each (Kondrat'ev; Grisvard, "Elliptic problems in nonsmooth domains"). Where
// lambda < 2 is not an integer the second derivatives are unbounded at the corner and a
// polynomial fit on a stencil that reaches it is inconsistent: its rows' truncation error
// stays O(1) relative to the solution's scale there. Adding that function to the fit's basis
// makes the rows exact for it.
#pragma once

#include "mfp/core/metric.hpp"
#include "mfp/core/point_cloud.hpp"
#include "mfp/solver/shape_functions.hpp"

#include <array>
#include <vector>

namespace mfp::solver::detail {

// The condition a boundary node carries, for the corner's exponent.
enum class EdgeCondition : unsigned char { None, Dirichlet, Flux };

struct SingularCorner {
  core::Vec2 at;       // the corner
  core::Vec2 first;    // unit direction of the edge theta = 0 (the boundary leaving the corner)
  double omega = 0.0;  // interior angle, (0, 2 pi]
  double lambda = 0.0;
  bool sine = true;  // r^lambda sin(lambda theta) (Dirichlet at theta = 0), else cos
  // Rows within this distance fit the function: the distance to the nearest other control
  // node along the boundary either way (the singular expansion's reach is set by the next
  // corner or curve end; half of it left the largest error on the ring just outside).
  double radius = 0.0;
  int node = -1;  // the corner's control node in the cloud
};

// The corners of a flat cloud (its control nodes with one boundary segment in and one out)
// whose leading exponent is below 2 and not an integer. condition: per curve (cloud.curve
// indices), its condition (None for Robin or unknown). Cracks (omega = 2 pi) only with
// Dirichlet on both faces (the angular function of a flux face is not single-valued there).
std::vector<SingularCorner> singular_corners(const core::PointCloud& cloud, const std::vector<EdgeCondition>& condition);

// s, s_x, s_y, s_xx, s_xy, s_yy of the corner's function at p (p not at the corner); theta
// in [-(2 pi - omega) / 2, omega + (2 pi - omega) / 2), the branch cut outside the domain.
std::array<double, 6> singular_function(const SingularCorner& corner, const core::Vec2& p);

// The corner's function at p less its Taylor polynomial of the given degree about centre
// (centre not at the corner): near the centre the tail of the binomial series, summed
// directly.
double singular_remainder(const SingularCorner& corner, const core::Vec2& centre, const core::Vec2& p, int degree);

// The weights of wls_weights (quadratic, cubic or quartic basis in xi = M^(1/2) (x - x0),
// the same Gaussian weight of width `width`, the node weights) with the corners' functions
// added to the basis. Returns false (w unchanged) when the enriched fit is rank deficient.
bool enrich_weights(ShapeWeights& w, const std::vector<core::Vec2>& points, const core::Metric2& metric, int basis_size, double width,
                    const std::vector<double>& node_weights, const std::vector<const SingularCorner*>& corners);

// The weights of the value at points[0], the corner's own node, of the fit of the basis plus
// the corner's function (zero at the corner) over the points: the corner node's row
// u_0 = sum_j w_j u_j where a flux condition meets a singular corner (neither the PDE nor a
// normal derivative is defined there). False (w unchanged) when the fit is rank deficient.
bool corner_value_weights(ShapeWeights& w, const std::vector<core::Vec2>& points, const core::Metric2& metric, int basis_size, double width,
                          const SingularCorner& corner);

}  // namespace mfp::solver::detail
