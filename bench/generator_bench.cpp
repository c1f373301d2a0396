// Google Benchmark of the whole generator on the unit square and on a hemisphere.
//   ./build/bench/generator_bench                      all sizes (1e6 takes seconds)
//   ./build/bench/generator_bench --benchmark_filter=Graded/1000000
// Each run reports points, points per second and seconds per phase as counters.
// Cases: isotropic uniform, anisotropic (stretching 10, rotated 30 degrees), and graded
// isotropic h = c (0.5 + x) (the spacing of the Medusa comparison, with c scaled to the
// requested size; c = 0.00109 gives about 1e6 points), and a thin layer along the unit
// circle against its isotropic twin (the cost of offsetting per point at stretch 100); the
// graded case with generator.separation 0.85.
#include "mfp/generator/generator.hpp"
#include "mfp/generator/surface_model.hpp"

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
  bool thread_safe() const override { return true; }

 private:
  double c_;
};

// A layer along the unit circle: normal spacing hn = c min(1, 1e-2 + s) with s = 1 - r the
// distance from the circle; along the circles ht = c in the thin layer (stretch 100 at the
// circle, falling to 1 at s = 0.99), ht = hn in the isotropic twin.
class Ring final : public mfp::core::MetricField {
 public:
  Ring(double c, bool thin) : c_(c), thin_(thin) {}
  Metric2 at(const Vec2& p) const override {
    const double hn = c_ * std::min(1.0, 1e-2 + std::max(0.0, 1.0 - p.norm()));
    return Metric2::from_spacing(thin_ ? c_ : hn, hn, std::atan2(p.y(), p.x()) + 0.5 * std::numbers::pi);
  }
  bool thread_safe() const override { return true; }

 private:
  double c_;
  bool thin_;
};

// Runs make() once per iteration and reports points, rate, quality and seconds per phase.
template <class Make>
void measure(benchmark::State& state, Make make) {
  std::size_t points = 0;
  gen::GeneratorSummary summary;
  for (auto _ : state) {
    auto r = make();
    benchmark::DoNotOptimize(r.cloud.uv.data());
    points = r.cloud.size();
    summary = r.summary;
  }
  const double n = static_cast<double>(points);
  state.counters["points"] = n;
  state.counters["points_per_s"] = benchmark::Counter(n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["alpha_1.1"] = summary.final_pass().quality.alpha_r;
  state.counters["nc_2_6"] = summary.final_pass().quality.fraction_nc_2_6;
  state.counters["closest_pair"] = summary.final_pass().quality.closest_pair;
  for (const auto& [phase, seconds] : summary.final_pass().times.phases) {
    state.counters["s_" + phase] = seconds;
    if (phase == "offsetting") state.counters["us_offsetting_per_point"] = 1e6 * seconds / n;
  }
}

gen::GeneratorOptions bench_options() {
  gen::GeneratorOptions options;
  options.max_points = 10'000'000;
  return options;
}

void run(benchmark::State& state, const mfp::core::MetricField& field, double separation = 0.0) {
  const gen::Domain domain = mfp::bench::unit_square();
  gen::GeneratorOptions options = bench_options();
  options.separation = separation;
  measure(state, [&] { return gen::generate(domain, field, options); });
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

// The same with generator.separation 0.85 (docs/generator.md, step 5b).
void GradedSeparated(benchmark::State& state) {
  const double c = std::sqrt(4.0 / (3.0 * static_cast<double>(state.range(0))));
  run(state, Graded(c), 0.85);
}

// The thin layer and its isotropic twin at about the same number of points: N = int 2 pi r
// dr / (ht hn) = (2 pi / c^2) (1.01 ln 101 - 1) for the layer, (2 pi / c^2) (1.01 (100 -
// 1 / 1.01) - ln 101) for the twin.
void ThinLayer(benchmark::State& state) {
  const double c = std::sqrt(2.0 * std::numbers::pi * (1.01 * std::log(101.0) - 1.0) / static_cast<double>(state.range(0)));
  measure(state, [&] { return gen::generate(mfp::bench::unit_disc(), Ring(c, true), bench_options()); });
}

void ThinLayerIsotropicTwin(benchmark::State& state) {
  const double c =
      std::sqrt(2.0 * std::numbers::pi * (1.01 * (100.0 - 1.0 / 1.01) - std::log(101.0)) / static_cast<double>(state.range(0)));
  measure(state, [&] { return gen::generate(mfp::bench::unit_disc(), Ring(c, false), bench_options()); });
}

// The hemisphere of cases/paper/hemisphere.yaml (a pole through the secondary map and a
// seam used twice) with uniform 3D spacing h: N = 2 pi / h^2.
void Hemisphere(benchmark::State& state) {
  auto sphere = std::make_shared<gen::SphereSurface>(gen::AxisFrame{}, 1.0, 0.0, 2 * std::numbers::pi, 0.0, 0.5 * std::numbers::pi);
  gen::Patch patch;
  patch.id = "cap";
  patch.surface = sphere;
  patch.pole = gen::Side::VMax;
  const gen::PoleMap map(sphere, gen::Side::VMax);
  std::vector<gen::CurveUse> loop;
  for (gen::Side side : {gen::Side::VMin, gen::Side::UMax, gen::Side::UMin}) {
    const auto [a, b] = map.side_in_triangle(side);
    patch.trim.curves.push_back({gen::to_string(side), {gen::NurbsCurve::line(a, b)}, {}});
    patch.curve_edge.push_back(side == gen::Side::VMin ? "" : "seam");
    loop.push_back({static_cast<int>(patch.trim.curves.size()) - 1, false, {}});
  }
  patch.trim.loops.push_back(loop);
  patch.trim.loop_refs.push_back({});
  gen::SurfaceModel model;
  model.patches.push_back(patch);
  const double h = std::sqrt(2 * std::numbers::pi / static_cast<double>(state.range(0)));
  auto metric = std::make_shared<mfp::core::UniformMetricField3>(mfp::core::Matrix3::Identity() / (h * h));
  measure(state, [&] { return gen::generate_model(model, metric, bench_options()); });
}

BENCHMARK(Isotropic)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(Anisotropic)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(GradedIsotropic)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(GradedSeparated)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(ThinLayer)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(ThinLayerIsotropicTwin)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK(Hemisphere)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(1);
