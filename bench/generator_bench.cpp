// Google Benchmark of the whole generator on the unit square.
//   ./build/bench/generator_bench                      all sizes (1e6 takes seconds)
//   ./build/bench/generator_bench --benchmark_filter=Graded/1000000
// Each run reports points, points per second and seconds per phase as counters.
// Cases: isotropic uniform, anisotropic (stretching 10, rotated 30 degrees), and graded
// isotropic h = c (0.5 + x) (the spacing of the Medusa comparison, with c scaled to the
// requested size; c = 0.00109 gives about 1e6 points).
#include "mfp/generator/generator.hpp"

#include "bench_support.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

namespace {

using mfp::core::Metric2;
using mfp::core::Vec2;
namespace gen = mfp::generator;

class Graded final : public mfp::core::MetricField {
 public:
  explicit Graded(double c) : c_(c) {}
  Metric2 at(const Vec2& p) const override { return Metric2::isotropic(c_ * (0.5 + p.x())); }

 private:
  double c_;
};

void run(benchmark::State& state, const mfp::core::MetricField& field) {
  const gen::Domain domain = mfp::bench::unit_square();
  gen::GeneratorOptions options;
  options.max_points = 10'000'000;
  gen::GeneratedCloud r;
  for (auto _ : state) {
    r = gen::generate(domain, field, options);
    benchmark::DoNotOptimize(r.cloud.uv.data());
  }
  const double n = static_cast<double>(r.cloud.size());
  state.counters["points"] = n;
  state.counters["points_per_s"] = benchmark::Counter(n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["alpha_1.1"] = r.summary.final_pass().quality.alpha_r;
  for (const auto& [phase, seconds] : r.summary.final_pass().times.phases) state.counters["s_" + phase] = seconds;
}

void Isotropic(benchmark::State& state) {
  const double h = 1.0 / std::sqrt(static_cast<double>(state.range(0)));
  run(state, mfp::core::UniformMetricField(Metric2::isotropic(h)));
}

void Anisotropic(benchmark::State& state) {
  // h1 = 10 h2 and h1 h2 = 1 / N.
  const double h2 = 1.0 / std::sqrt(10.0 * static_cast<double>(state.range(0)));
  run(state, mfp::core::UniformMetricField(Metric2::from_spacing(10.0 * h2, h2, std::numbers::pi / 6)));
}

void GradedIsotropic(benchmark::State& state) {
  // N = int 1 / (c (0.5 + x))^2 = (1/c^2) (1/0.5 - 1/1.5) = 4 / (3 c^2).
  const double c = std::sqrt(4.0 / (3.0 * static_cast<double>(state.range(0))));
  run(state, Graded(c));
}

BENCHMARK(Isotropic)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(Anisotropic)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(GradedIsotropic)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
