#include "mfp/adapt/metric_fit.hpp"

#include "mfp/core/timer.hpp"

#include <ceres/tiny_solver.h>
#include <ceres/tiny_solver_autodiff_function.h>

#include <cstdio>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace mfp::adapt {

namespace {

// One edge of a node's fit: its vector in the node's frame and log of its target.
struct FitEdge {
  double dx, dy, log_target;
};

// All residuals of one node's fit, for ceres::TinySolver: per edge the Huber-weighted log
// length residual, then (second sweep) sqrt(coupling) (S_i - S_j) against the neighbours'
// fixed first-sweep metrics. DIM 3 fits S = [[s0, s1], [s1, s2]], DIM 1 an isotropic log
// scale. The Huber loss enters as the residual sign(r) sqrt(rho(r^2)), whose square is
// Ceres' HuberLoss rho(r^2) = r^2 (|r| <= a), 2 a |r| - a^2 (otherwise): the same cost and
// minimiser, continuously differentiable at |r| = a.
template <int DIM>
struct NodeFit {
  const std::vector<FitEdge>* edges;
  const std::vector<std::array<double, 3>>* others;  // empty in the first sweep
  double w, huber;

  int NumResiduals() const { return static_cast<int>(edges->size() + others->size() * DIM); }

  template <class T>
  T robust(const T& r) const {
    using std::abs;
    using std::sqrt;
    const T a = abs(r);
    if (a <= T(huber)) return r;
    const T s = sqrt(2.0 * huber * a - huber * huber);
    return r < T(0.0) ? -s : s;
  }

  template <class T>
  bool operator()(const T* s, T* r) const {
    using std::log;
    std::size_t k = 0;
    if constexpr (DIM == 3) {
      T m[3];
      exp_symmetric(s, m);
      for (const FitEdge& e : *edges)
        r[k++] = robust(T(log(m[0] * e.dx * e.dx + 2.0 * m[1] * e.dx * e.dy + m[2] * e.dy * e.dy)) - e.log_target);
    } else {
      for (const FitEdge& e : *edges) r[k++] = robust(s[0] + e.dx - e.log_target);  // dx holds log |d|^2
    }
    for (const auto& o : *others)
      for (int c = 0; c < DIM; ++c)
        r[k++] = (c == 1 ? w * std::sqrt(2.0) : w) * (s[c] - o[static_cast<std::size_t>(c)]);  // the off-diagonal counts twice in ||.||_F
    return true;
  }
};

struct NodeResult {
  double initial_cost = 0.0, final_cost = 0.0;
  int iterations = 0;
};

template <int DIM>
NodeResult solve_node(const std::vector<FitEdge>& edges, const std::vector<std::array<double, 3>>& others, const FitOptions& options,
                      double* si) {
  const NodeFit<DIM> functor{&edges, &others, std::sqrt(options.coupling), options.huber};
  using Function = ceres::TinySolverAutoDiffFunction<NodeFit<DIM>, Eigen::Dynamic, DIM>;
  const Function f(functor);
  ceres::TinySolver<Function> solver;
  solver.options.max_num_iterations = options.max_iterations;
  solver.options.function_tolerance = 1e-14;
  solver.options.gradient_tolerance = 1e-14;
  solver.options.parameter_tolerance = 1e-12;
  typename ceres::TinySolver<Function>::Parameters x;
  for (int k = 0; k < DIM; ++k) x[k] = si[k];
  const auto& s = solver.Solve(f, &x);
  for (int k = 0; k < DIM; ++k) si[k] = x[k];
  return {s.initial_cost, s.final_cost, s.iterations};
}

// The clamp that keeps exp(S) within e^-50 .. e^50 whatever the targets ask for (TinySolver
// rejects a step whose residuals are not finite, but targets that ask for an unbounded
// stretch drive S far out). Returns whether S is finite and exp(S), as computed, positive
// definite: past a log stretch of about 18 it rounds to a singular or indefinite matrix
// (the clamp can leave S = [[-50, 50], [50, -50]]), whose lengths have no logarithm.
bool clamp_usable(double* si, int dim) {
  for (int k = 0; k < dim; ++k) {
    if (!std::isfinite(si[k])) return false;
    si[k] = std::clamp(si[k], -50.0, 50.0);
  }
  if (dim == 1) return true;
  double m[3];
  exp_symmetric(si, m);
  const double det = m[0] * m[2] - m[1] * m[1];
  return m[0] > 0.0 && m[2] > 0.0 && std::isfinite(det) && det > 0.0;
}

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
  // Per-node costs, summed in node order after the sweep: an OpenMP reduction would add them
  // in an order that depends on the threads, and the reported cost would change in its last
  // bits with the thread count.
  std::vector<double> initial(static_cast<std::size_t>(n), 0.0), final_cost(static_cast<std::size_t>(n), 0.0);
  // A node whose fit comes back not finite, or not positive definite as computed, goes back
  // to this starting metric (counted, reported);
  // the fit is unusable only when a start is not finite (targets that are not).
  const std::vector<double> start = params;
  int iterations = 0, unusable = 0, restarted = 0;
  for (int i = 0; i < n; ++i)
    if (!edges[i].empty() && !std::isfinite(params[static_cast<std::size_t>(i) * dim])) ++unusable;
  std::string message;
  // Block Jacobi on the coupled problem: sweep 0 fits each node alone; sweep 1 refits each
  // node with the coupling to its neighbours' sweep-0 metrics held fixed.
  const int sweeps = options.coupling > 0.0 ? 2 : 1;
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    const std::vector<double> previous = params;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : iterations, restarted)
    for (int i = 0; i < n; ++i) {
      if (edges[i].empty()) continue;
      double* si = &params[static_cast<std::size_t>(i) * dim];
      std::vector<FitEdge> fe;
      std::vector<std::array<double, 3>> others;
      fe.reserve(edges[i].size());
      for (const auto& [j, t] : edges[i]) {
        const core::Vec2 d = frames.edge(i, j);
        if (dim == 3) fe.push_back({d.x(), d.y(), std::log(t)});
        else fe.push_back({std::log(d.squaredNorm()), 0.0, std::log(t)});
        if (sweep > 0) {
          const double* sj = &previous[static_cast<std::size_t>(j) * dim];
          if (dim == 3 && frames.to_frame_of) {
            // The neighbour's log-metric in this node's frame: R S R^T.
            const Eigen::Matrix2d R = frames.to_frame_of(i, j);
            Eigen::Matrix2d S;
            S << sj[0], sj[1], sj[1], sj[2];
            const Eigen::Matrix2d Si = R * S * R.transpose();
            others.push_back({Si(0, 0), 0.5 * (Si(0, 1) + Si(1, 0)), Si(1, 1)});
          } else if (dim == 3) others.push_back({sj[0], sj[1], sj[2]});
          else others.push_back({sj[0], 0.0, 0.0});
        }
      }
      const NodeResult s = dim == 3 ? solve_node<3>(fe, others, options, si) : solve_node<1>(fe, others, options, si);
      const bool finite = clamp_usable(si, dim) && std::isfinite(s.final_cost);
      if (!finite) {
        for (int k = 0; k < dim; ++k) si[k] = start[static_cast<std::size_t>(i) * dim + static_cast<std::size_t>(k)];
        ++restarted;
      }
      if (sweep + 1 == sweeps) {
        initial[static_cast<std::size_t>(i)] = finite ? s.initial_cost : 0.0;
        final_cost[static_cast<std::size_t>(i)] = finite ? s.final_cost : 0.0;
        iterations += s.iterations;
      }
    }
  }
  summary.initial_cost = std::accumulate(initial.begin(), initial.end(), 0.0);
  summary.final_cost = std::accumulate(final_cost.begin(), final_cost.end(), 0.0);
  summary.iterations = iterations;
  summary.usable = unusable == 0;
  summary.restarted = restarted;
  summary.message = unusable > 0    ? std::to_string(unusable) + " nodes have targets that are not finite"
                    : restarted > 0 ? "converged; " + std::to_string(restarted) + " node fits not finite, kept at their start"
                                    : "converged";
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
