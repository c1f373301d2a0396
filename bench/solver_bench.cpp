// Google Benchmark of the FPM solver: -Laplace(u) = f on the unit square with
// u = sin(pi x) sin(pi y), Dirichlet data from u, on uniform clouds of about 1e4, 1e5 and
// 1e6 nodes (12-node stencils, quadratic basis; Poisson: the default solver, UMFPACK up to
// 250000 unknowns and PETSc's BiCGSTAB + BoomerAMG above; PoissonPetsc: PETSc at every
// size, whose iteration count should not grow). Counters: nodes, max nodal error,
// iterations, seconds per phase (generation included as s_generate), peak resident memory
// of the process so far (MB).
//   ./build/bench/solver_bench --benchmark_filter=Poisson/1000000
//   ./build/bench/solver_bench --benchmark_filter=PoissonPetsc
#include "mfp/generator/generator.hpp"
#include "mfp/solver/solver.hpp"

#include "bench_support.hpp"

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <numbers>

namespace {

using mfp::core::Vec2;
namespace gen = mfp::generator;
namespace sol = mfp::solver;

void run_poisson(benchmark::State& state, const sol::SolverOptions& options) {
  const gen::Domain domain = mfp::bench::unit_square();
  const double h = 1.0 / std::sqrt(static_cast<double>(state.range(0)));
  gen::GeneratorOptions gopt;
  gopt.max_points = 10'000'000;
  const double pi = std::numbers::pi;
  sol::Problem problem;
  problem.source = [pi](const Vec2& x) { return 2 * pi * pi * std::sin(pi * x.x()) * std::sin(pi * x.y()); };
  sol::CurveCondition dirichlet;
  dirichlet.value = [pi](const Vec2& x, const Vec2&) { return std::sin(pi * x.x()) * std::sin(pi * x.y()); };
  problem.conditions = {dirichlet};
  problem.thread_safe = true;  // pure functions
  double max_error = 0.0, t_generate = 0.0;
  sol::Solution s;
  std::size_t nodes = 0;
  for (auto _ : state) {
    const gen::GeneratedCloud cloud = gen::generate(domain, mfp::core::UniformMetricField(mfp::core::Metric2::isotropic(h)), gopt);
    t_generate = cloud.summary.seconds;
    s = sol::solve(cloud.cloud, problem, options);
    nodes = cloud.cloud.size();
    max_error = 0.0;
    for (std::size_t i = 0; i < nodes; ++i)
      max_error = std::max(max_error, std::abs(s.u[i] - std::sin(pi * cloud.cloud.uv[i].x()) * std::sin(pi * cloud.cloud.uv[i].y())));
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["max_error"] = max_error;
  state.counters["iterations"] = s.summary.iterations;
  state.counters["peak_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  state.counters["s_generate"] = t_generate;
  for (const auto& [phase, seconds] : s.summary.times.phases) state.counters["s_" + phase] = seconds;
}

void Poisson(benchmark::State& state) { run_poisson(state, sol::SolverOptions{}); }

void PoissonPetsc(benchmark::State& state) {
  if (!sol::kPetscBuilt) {
    state.SkipWithError("built without PETSc");
    return;
  }
  sol::SolverOptions options;
  options.linear_solver = sol::LinearSolverKind::Petsc;
  run_poisson(state, options);
}

BENCHMARK(Poisson)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(PoissonPetsc)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
