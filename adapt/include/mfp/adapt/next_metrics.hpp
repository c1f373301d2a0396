// The next level's metrics from a solved level, as one pipeline (docs/adapt.md, "From the
// estimate to the next metrics"):
//   1. recover:   directional errors along every stencil edge, from the recovered Hessians
//                 (metric_order 2) or third and fourth derivatives (metric_order 3) of
//                 `values` (uh + the defect-correction estimate, or the exact solution);
//                 skipped for an isotropic metric sized by the defect;
//   2. scale:     targets of O(1), divided by the median directional error;
//   3. fit:       the least-squares metric of every node (Ceres, metric_fit.hpp);
//   4. size:      with size defect, each metric's shape times the density that
//                 equidistributes the local error |d_i| h_i^2 of the defect d (the default);
//                 with size model, the Lp-optimal scaling of the fitted metrics; both
//                 normalised to growth x the level's points (metric_ops.hpp);
//   5. clip:      spacings within [h_min, h_max], anisotropy within max_anisotropy;
//   6. grade:     growth per unit metric length bounded by `gradation` along the edges;
//                 steps 5-6 repeat with a corrected scale until the count is within 10%.
#pragma once

#include "mfp/adapt/estimate.hpp"
#include "mfp/adapt/metric_fit.hpp"
#include "mfp/adapt/options.hpp"
#include "mfp/core/metric.hpp"
#include "mfp/core/metric_field.hpp"
#include "mfp/core/point_cloud.hpp"

#include <functional>
#include <vector>

namespace mfp::adapt {

struct NextMetrics {
  std::vector<core::Metric2> metrics;   // at the cloud's nodes (on a surface in each node's tangent plane); empty when the fit failed
  std::vector<core::Matrix3> metrics3;  // surface clouds: the same as 3D tensors (StencilBuilder::lifted)
  FitSummary fit;
  std::size_t anisotropic_nodes = 0;                 // metrics with h1/h2 >= 10
  double max_stretch = 1.0;                          // largest h1/h2
  double seconds_recovery = 0.0, seconds_fit = 0.0;  // step 1; steps 2-6
};

// The unnormalised density sqrt(det M) of every node that equidistributes eta_i = |d_i| h_i^2
// (h_i^2 = 1 / sqrt(det) of the node's metric): h_i^-2 eta_i^(2/(p+1)) for a solve of degree
// p (2/3 for the quadratic basis), eta the root mean square over the node and its neighbours
// whose defect is finite (the median where none is).
std::vector<double> defect_densities(const core::PointCloud& cloud, const std::vector<double>& defect,
                                     const std::vector<std::vector<int>>& neighbours, int solve_degree = 2);
// The same with the nodes' metrics given (each node's tangent-plane metric on a surface).
std::vector<double> defect_densities(const std::vector<core::Metric2>& metrics, const std::vector<double>& defect,
                                     const std::vector<std::vector<int>>& neighbours, int solve_degree = 2);

// The stretch of an anisotropic shape (a metric of unit determinant), between 1 and its own,
// along its long axis, whose worst directional error max_phi E(d_phi) (E the third- and
// fourth-order Taylor terms of the solution, d_phi the directions of the shape's unit
// circle scaled to the node's spacing r) is the smallest: the shape that bounds the error of
// quadratic interpolation in every direction for the area it covers. The least-squares fit
// of the metric to the stencil edges' errors can leave one direction far above the others:
// on a curved front u = U(n + kappa t^2 / 2) the mixed term kappa U'' t^2 n / 2 grows with
// the stretch (docs/adapt.md, "Anisotropy on curved features").
core::Metric2 minimax_shape(const CubicForm& form, const core::Metric2& shape, double r);

// defect: f - L3 uh at every node (NaN where the PDE is not collocated).
// domain_area: the area the normalisation spreads the points over (0: the sum of the
// nodes' areas, as on a surface); h_min, h_max: the
// resolved bounds (AdaptOptions' zeros replaced by their defaults); solve_degree: the
// degree of the solve's basis (the defect's order in h). on_phase, when given,
// is called with "fit" as step 2 starts.
NextMetrics next_metrics(const core::PointCloud& cloud, const std::vector<double>& values, const std::vector<double>& defect,
                         const AdaptOptions& o, double domain_area, double h_min, double h_max, int solve_degree = 2,
                         const std::function<void(const char*)>& on_phase = {});

}  // namespace mfp::adapt
