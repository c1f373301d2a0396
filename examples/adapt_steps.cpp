// The adaptive loop written out in its steps, on the public API: Mitchell's peak
// (u = exp(-1000 ((x - 0.5)^2 + (y - 0.5)^2)) on the unit square), from a uniform cloud of
// spacing 0.05, five levels. Each level:
//   1. generate the cloud from the current metric field;
//   2. solve, and estimate the error by defect correction (the defect d = f - L3 uh);
//   3. measure the true error (the exact solution is known here);
//   4. the next metrics from the defect (adapt::next_metrics, the loop's default sizing);
//   5. the next metric field: the metrics at the nodes, interpolated (a background mesh).
// adapt::run_adaptive does the same, with the stop tests, resume and the files of mfp adapt.
#include <mfp/mfp.hpp>

#include <cmath>
#include <cstdio>
#include <memory>

namespace gen = mfp::generator;
namespace sol = mfp::solver;
namespace adp = mfp::adapt;
using mfp::core::Vec2;

int main() {
  gen::Geometry g;
  gen::Curve outer{.id = "outer"};
  const Vec2 corners[5] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  for (int i = 0; i < 4; ++i) outer.pieces.push_back(gen::NurbsCurve::line(corners[i], corners[i + 1]));
  g.curves = {outer};
  g.loops = {{{0, false, {}}}};
  const gen::Domain domain = gen::Domain::build(g);

  auto exact = [](const Vec2& p) { return std::exp(-1000.0 * (p - Vec2(0.5, 0.5)).squaredNorm()); };
  sol::Problem problem;
  problem.exact = exact;
  problem.source = [&](const Vec2& p) {  // -Laplace(u)
    const double r2 = (p - Vec2(0.5, 0.5)).squaredNorm();
    return -(4.0e6 * r2 - 4000.0) * exact(p);
  };
  sol::CurveCondition dirichlet;
  dirichlet.value = [&](const Vec2& p, const Vec2&) { return exact(p); };
  problem.conditions = {dirichlet};

  const adp::AdaptOptions options;     // the defaults of mfp adapt
  sol::SolverOptions solver;           // quadratic basis, 12-node stencils
  sol::SolverOptions higher = solver;  // the estimate's operator L3 (as run_adaptive sets it)
  higher.basis = options.estimate_operator_basis(solver.basis);
  higher.stencil_size = options.estimate_operator_stencil(solver.basis);
  higher.weight_width = 0.3;
  const double h_min = 1e-9 * domain.size(), h_max = 0.1 * domain.size();

  std::shared_ptr<const mfp::core::MetricField> field =
      std::make_shared<mfp::core::UniformMetricField>(mfp::core::Metric2::isotropic(0.05));
  for (int level = 0; level < 5; ++level) {
    // 1. Generate.
    gen::GeneratorOptions gopt;
    gopt.max_points = options.max_points;
    const gen::GeneratedCloud c = gen::generate(domain, *field, gopt);
    // 2. Solve and estimate.
    const sol::EstimatedSolution es = sol::solve_and_estimate(c.cloud, problem, solver, higher);
    if (!es.solution.summary.converged || !es.estimated) {
      std::fprintf(stderr, "level %d failed: %s%s\n", level, es.solution.summary.message.c_str(), es.message.c_str());
      return 3;
    }
    // 3. Measure.
    std::vector<double> u_exact(c.cloud.size()), corrected(c.cloud.size());
    double est_max = 0.0;
    for (std::size_t i = 0; i < c.cloud.size(); ++i) {
      u_exact[i] = exact(c.cloud.uv[i]);
      corrected[i] = es.solution.u[i] + es.error[i];
      est_max = std::max(est_max, std::abs(es.error[i]));
    }
    const sol::ErrorNorms err = sol::error_norms(es.solution.u, u_exact);
    std::printf("level %d: %6zu points, err_max %.3e, est_max %.3e, effectivity %.2f\n", level, c.cloud.size(), err.max_abs, est_max,
                est_max / err.max_abs);
    // 4. The next metrics at the nodes.
    const adp::NextMetrics next = adp::next_metrics(c.cloud, corrected, es.defect, options, domain.area(), h_min, h_max);
    if (next.metrics.empty()) {
      std::fprintf(stderr, "level %d: the metric fit failed: %s\n", level, next.fit.message.c_str());
      return 3;
    }
    // 5. The next metric field.
    field = std::make_shared<mfp::core::SmoothBackgroundMesh>(c.cloud.uv, next.metrics);
  }
  return 0;
}
