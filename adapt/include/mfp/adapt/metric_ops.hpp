// Metric construction for adaptation: absolute values, Lp normalisation (Loseille &
// Alauzet, "Continuous mesh framework", SINUM 49, 2011), clipping of spacings and
// anisotropy, intersection, and gradation along stencil edges.
#pragma once

#include "mfp/core/metric.hpp"
#include "mfp/core/point_cloud.hpp"

#include <functional>
#include <vector>

namespace mfp::adapt {

using core::Metric2;
using core::Vec2;

// Where every node has a frame of its own (the tangent planes of a surface cloud): the edge
// from node i to node j in i's frame, and the matrix taking vectors of j's frame to i's
// (empty: one frame for all, as on a flat domain). Metrics are then each in its node's frame.
struct EdgeFrames {
  std::function<Vec2(int i, int j)> edge;
  std::function<Eigen::Matrix2d(int i, int j)> to_frame_of;
  // Node j's metric in node i's frame: R M R^T, R = to_frame_of(i, j) (R is orthogonal to the
  // order of the tangent planes' turn between neighbours).
  Metric2 in_frame_of(int i, int j, const Metric2& m) const {
    if (!to_frame_of) return m;
    const Eigen::Matrix2d R = to_frame_of(i, j);
    return Metric2::from_matrix(R * m.matrix() * R.transpose());
  }
};

// |H| = R |Lambda| R^T of a symmetric 2x2 matrix, with eigenvalues floored at `floor`.
Metric2 absolute(const Eigen::Matrix2d& h, double floor);

// The Lp-optimal metric for a target point count N in 2D:
//   M_i = N (int det(M)^(p/(2p+2)))^(-1) det(M_i)^(-1/(2p+2)) M_i,
// with the integral as sum_i det(M_i)^(p/(2p+2)) area_i. The result is independent of the
// scale of the input and its integral of sqrt(det M) equals N. p = infinity gives the limit
// M_i = N (int det(M)^(1/2))^(-1) M_i (the L-infinity-optimal metric).
//
// order m: the metrics describe an error of order m along an edge, e ~ (d^T M d)^(m/2)
// (2: M ~ |H|; 3: fitted to third derivatives). The exponents are then
// -1/(m p + 2) locally and m p / (2 (m p + 2)) in the integral (m = 2 gives the above).
std::vector<Metric2> lp_normalize(const std::vector<Metric2>& m, const std::vector<double>& area, double target_points, double p,
                                  int order = 2);

// Clamps the spacings of a metric into [h_min, h_max] and its anisotropy h1/h2 to at most
// max_anisotropy (by shrinking the larger spacing).
Metric2 clip(const Metric2& m, double h_min, double h_max, double max_anisotropy);

// The largest metric smaller than both (the intersection of their unit ellipses' bounds):
// simultaneous reduction, then the larger eigenvalue in each common direction.
Metric2 intersect(const Metric2& a, const Metric2& b);

// Gradation with growth factor beta >= 1 along the edges (i, j): repeatedly replaces M_j
// by intersect(M_j, eta^2 M_i), eta = 1 / (1 + (beta - 1) l_{M_i}(x_i, x_j)), until no
// metric changes by more than 1e-6 (at most `max_passes`). Returns the passes made.
int gradate(const std::vector<Vec2>& x, std::vector<Metric2>& m, const std::vector<std::pair<int, int>>& edges, double beta,
            int max_passes = 20);
// The same with each node's metric in its own frame.
int gradate(const EdgeFrames& frames, std::vector<Metric2>& m, const std::vector<std::pair<int, int>>& edges, double beta,
            int max_passes = 20);

}  // namespace mfp::adapt
