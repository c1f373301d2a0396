// The least-squares metric fit (Ceres). For every node i with stencil edges d_ij and
// directional targets t_ij (the squared metric length each edge should have), find
// M_i = exp(S_i), S_i symmetric (log-Euclidean: M_i is SPD by construction), minimising
//   sum_ij rho( log(d_ij^T M_i d_ij) - log(t_ij) )^2 + coupling sum_(i,j) ||S_i - S_j||_F^2,
// with rho the Huber loss. Solved node by node in parallel with ceres::TinySolver (3
// unknowns and ~11 residuals each, Levenberg-Marquardt with automatic derivatives; the Huber
// loss enters as the residual sign(r) sqrt(rho(r^2)), the same cost), by block Jacobi on the
// coupling: a first sweep fits every node alone, a second refits it with the coupling to
// its neighbours' first-sweep metrics. (One global problem with SPARSE_NORMAL_CHOLESKY took
// 229 s for 54565 nodes; a ceres::Problem per node 1.3 s for 18991, TinySolver 0.12 s; see
// docs/adapt.md.)
#pragma once

#include "mfp/adapt/metric_ops.hpp"
#include "mfp/adapt/options.hpp"
#include "mfp/core/metric.hpp"

#include <functional>
#include <string>
#include <vector>

namespace mfp::adapt {

struct FitSummary {
  double initial_cost = 0.0, final_cost = 0.0;
  int iterations = 0;
  double seconds = 0.0;
  bool usable = false;
  bool ran = true;    // false: no fit was needed (an isotropic metric sized by the defect)
  int restarted = 0;  // node fits not finite or not positive definite, restarted from their starting metric
  std::string message;

  // One line: "fit: cost 12.3 -> 4.56 in 7 iterations, 0.21 s" (or "fit failed: ...").
  std::string brief_report() const;
};

// x: node positions; edges[i]: (j, target t_ij) pairs of node i (targets > 0).
std::vector<core::Metric2> fit_metrics(const std::vector<core::Vec2>& x, const std::vector<std::vector<std::pair<int, double>>>& edges,
                                       const FitOptions& options, FitSummary& summary);

// The same where every node has a frame of its own (EdgeFrames); each metric comes back in
// its node's frame.
std::vector<core::Metric2> fit_metrics(int n, const EdgeFrames& frames, const std::vector<std::vector<std::pair<int, double>>>& edges,
                                       const FitOptions& options, FitSummary& summary);

// exp(S) of the symmetric matrix S = [[s0, s1], [s1, s2]] in closed form.
template <class T>
void exp_symmetric(const T* s, T* m) {
  using std::cosh;
  using std::exp;
  using std::sinh;
  using std::sqrt;
  const T mean = 0.5 * (s[0] + s[2]);
  const T a = 0.5 * (s[0] - s[2]);
  const T r2 = a * a + s[1] * s[1];
  T ch, sh_over_r;
  if (r2 < T(1e-12)) {
    ch = T(1.0) + 0.5 * r2;
    sh_over_r = T(1.0) + r2 / 6.0;
  } else {
    const T r = sqrt(r2);
    ch = cosh(r);
    sh_over_r = sinh(r) / r;
  }
  const T e = exp(mean);
  m[0] = e * (ch + sh_over_r * a);
  m[1] = e * sh_over_r * s[1];
  m[2] = e * (ch - sh_over_r * a);
}

}  // namespace mfp::adapt
