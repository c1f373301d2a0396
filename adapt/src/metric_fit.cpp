#include "mfp/adapt/metric_fit.hpp"

#include "mfp/core/timer.hpp"

#include <ceres/ceres.h>

#include <cstdio>

#include <cmath>
#include <numeric>

namespace mfp::adapt {

namespace {

struct EdgeResidual {
  double dx, dy, log_target;
  template <class T>
  bool operator()(const T* s, T* r) const {
    T m[3];
    exp_symmetric(s, m);
    const T l2 = m[0] * dx * dx + 2.0 * m[1] * dx * dy + m[2] * dy * dy;
    r[0] = log(l2) - log_target;
    return true;
  }
};

struct IsotropicEdgeResidual {
  double d2, log_target;
  template <class T>
  bool operator()(const T* s, T* r) const {
    r[0] = s[0] + std::log(d2) - log_target;
    return true;
  }
};

// sqrt(coupling) (S_i - S_j) with S_j held fixed.
template <int N>
struct FixedCoupling {
  double w;
  double other[3];
  template <class T>
  bool operator()(const T* a, T* r) const {
    for (int k = 0; k < N; ++k) r[k] = w * (a[k] - other[k]);
    if constexpr (N == 3) r[1] *= std::sqrt(2.0);  // the off-diagonal counts twice in ||.||_F
    return true;
  }
};

}  // namespace

std::string FitSummary::brief_report() const {
  if (!usable) return "fit failed: " + message;
  char buf[160];
  std::snprintf(buf, sizeof buf, "fit: cost %.4g -> %.4g in %d iterations, %.2f s", initial_cost, final_cost, iterations, seconds);
  return buf;
}

std::vector<core::Metric2> fit_metrics(const std::vector<core::Vec2>& x, const std::vector<std::vector<std::pair<int, double>>>& edges,
                                       const FitOptions& options, FitSummary& summary) {
  return fit_metrics(static_cast<int>(x.size()), EdgeFrames{[&x](int i, int j) { return core::Vec2(x[j] - x[i]); }, {}}, edges, options,
                     summary);
}

std::vector<core::Metric2> fit_metrics(int n, const EdgeFrames& frames, const std::vector<std::vector<std::pair<int, double>>>& edges,
                                       const FitOptions& options, FitSummary& summary) {
  core::Stopwatch clock;
  const int dim = options.anisotropic ? 3 : 1;
  // Start from the isotropic metric that fits the targets on average.
  std::vector<double> params(static_cast<std::size_t>(n) * dim, 0.0);
  for (int i = 0; i < n; ++i) {
    double sum = 0.0;
    int count = 0;
    for (const auto& [j, t] : edges[i]) {
      sum += std::log(t / frames.edge(i, j).squaredNorm());
      ++count;
    }
    const double s0 = count > 0 ? sum / count : 0.0;
    params[static_cast<std::size_t>(i) * dim] = s0;
    if (dim == 3) params[3 * static_cast<std::size_t>(i) + 2] = s0;
  }
  const double w = std::sqrt(options.coupling);
  // Per-node costs, summed in node order after the sweep: an OpenMP reduction would add them
  // in an order that depends on the threads, and the reported cost would change in its last
  // bits with the thread count.
  std::vector<double> initial(static_cast<std::size_t>(n), 0.0), final_cost(static_cast<std::size_t>(n), 0.0);
  int iterations = 0, unusable = 0;
  std::string message;
  // Block Jacobi on the coupled problem: sweep 0 fits each node alone; sweep 1 refits each
  // node with the coupling to its neighbours' sweep-0 metrics held fixed.
  const int sweeps = options.coupling > 0.0 ? 2 : 1;
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    const std::vector<double> previous = params;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : iterations, unusable)
    for (int i = 0; i < n; ++i) {
      if (edges[i].empty()) continue;
      double* si = &params[static_cast<std::size_t>(i) * dim];
      ceres::Problem problem;
      for (const auto& [j, t] : edges[i]) {
        const core::Vec2 d = frames.edge(i, j);
        ceres::LossFunction* loss = new ceres::HuberLoss(options.huber);
        if (dim == 3)
          problem.AddResidualBlock(new ceres::AutoDiffCostFunction<EdgeResidual, 1, 3>(new EdgeResidual{d.x(), d.y(), std::log(t)}), loss,
                                   si);
        else
          problem.AddResidualBlock(
              new ceres::AutoDiffCostFunction<IsotropicEdgeResidual, 1, 1>(new IsotropicEdgeResidual{d.squaredNorm(), std::log(t)}), loss,
              si);
        if (sweep > 0) {
          const double* sj = &previous[static_cast<std::size_t>(j) * dim];
          if (dim == 3 && frames.to_frame_of) {
            // The neighbour's log-metric in this node's frame: R S R^T.
            const Eigen::Matrix2d R = frames.to_frame_of(i, j);
            Eigen::Matrix2d S;
            S << sj[0], sj[1], sj[1], sj[2];
            const Eigen::Matrix2d Si = R * S * R.transpose();
            problem.AddResidualBlock(new ceres::AutoDiffCostFunction<FixedCoupling<3>, 3, 3>(
                                         new FixedCoupling<3>{w, {Si(0, 0), 0.5 * (Si(0, 1) + Si(1, 0)), Si(1, 1)}}),
                                     nullptr, si);
          } else if (dim == 3)
            problem.AddResidualBlock(
                new ceres::AutoDiffCostFunction<FixedCoupling<3>, 3, 3>(new FixedCoupling<3>{w, {sj[0], sj[1], sj[2]}}), nullptr, si);
          else
            problem.AddResidualBlock(new ceres::AutoDiffCostFunction<FixedCoupling<1>, 1, 1>(new FixedCoupling<1>{w, {sj[0], 0, 0}}),
                                     nullptr, si);
        }
      }
      // Bounds keep exp(S) finite (eigenvalues within e^-50 .. e^50): without them a step
      // of Levenberg-Marquardt can overflow and make the residuals non-finite.
      for (int k = 0; k < dim; ++k) {
        problem.SetParameterLowerBound(si, k, -50.0);
        problem.SetParameterUpperBound(si, k, 50.0);
      }
      ceres::Solver::Options sopt;
      sopt.linear_solver_type = ceres::DENSE_QR;
      sopt.max_num_iterations = options.max_iterations;
      sopt.function_tolerance = 1e-12;
      sopt.gradient_tolerance = 1e-14;
      sopt.parameter_tolerance = 1e-12;
      sopt.logging_type = ceres::SILENT;
      sopt.num_threads = 1;
      ceres::Solver::Summary s;
      ceres::Solve(sopt, &problem, &s);
      if (sweep + 1 == sweeps) {
        initial[static_cast<std::size_t>(i)] = s.initial_cost;
        final_cost[static_cast<std::size_t>(i)] = s.final_cost;
        iterations += static_cast<int>(s.iterations.size());
      }
      if (!s.IsSolutionUsable() || !std::isfinite(si[0])) ++unusable;
    }
  }
  summary.initial_cost = std::accumulate(initial.begin(), initial.end(), 0.0);
  summary.final_cost = std::accumulate(final_cost.begin(), final_cost.end(), 0.0);
  summary.iterations = iterations;
  summary.usable = unusable == 0;
  summary.message = unusable == 0 ? "converged" : std::to_string(unusable) + " node fits were not usable";
  std::vector<core::Metric2> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double* si = &params[static_cast<std::size_t>(i) * dim];
    if (dim == 3) {
      double m[3];
      exp_symmetric(si, m);
      out[i] = core::Metric2(m[0], m[1], m[2]);
    } else {
      const double e = std::exp(si[0]);
      out[i] = core::Metric2(e, 0.0, e);
    }
  }
  summary.seconds = clock.seconds();
  return out;
}

}  // namespace mfp::adapt
