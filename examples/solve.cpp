// A solve on the public API: -Laplace(u) = f on the unit square with u = sin(pi x) sin(pi y)
// (Dirichlet data from u), on uniform clouds of spacing 0.04, 0.02, 0.01; prints the max
// nodal error and its observed order in h (about 2 for the quadratic basis).
#include <mfp/core/metric_field.hpp>
#include <mfp/generator/generator.hpp>
#include <mfp/generator/geometry/geometry.hpp>
#include <mfp/solver/solver.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace gen = mfp::generator;
namespace sol = mfp::solver;
using mfp::core::Vec2;

int main() {
  gen::Geometry g;
  gen::Curve outer{.id = "outer"};
  const Vec2 corners[5] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  for (int i = 0; i < 4; ++i) outer.pieces.push_back(gen::NurbsCurve::line(corners[i], corners[i + 1]));
  g.curves = {outer};
  g.loops = {{{0, false, {}}}};
  const gen::Domain domain = gen::Domain::build(g);

  constexpr double pi = std::numbers::pi;
  auto exact = [](const Vec2& p) { return std::sin(pi * p.x()) * std::sin(pi * p.y()); };
  sol::Problem problem;
  problem.source = [&](const Vec2& p) { return 2 * pi * pi * exact(p); };
  sol::CurveCondition dirichlet;  // u = g on the curve (one condition per curve of the cloud)
  dirichlet.value = [&](const Vec2& p, const Vec2&) { return exact(p); };
  problem.conditions = {dirichlet};

  double last_error = 0.0, last_h = 0.0;
  for (double h : {0.04, 0.02, 0.01}) {
    const gen::GeneratedCloud c =
        gen::generate(domain, mfp::core::UniformMetricField(mfp::core::Metric2::isotropic(h)), gen::GeneratorOptions{});
    const sol::Solution s = sol::solve(c.cloud, problem, sol::SolverOptions{});
    if (!s.summary.converged) {
      std::fprintf(stderr, "solve failed: %s\n", s.summary.message.c_str());
      return 3;
    }
    double error = 0.0;
    for (std::size_t i = 0; i < c.cloud.size(); ++i) error = std::max(error, std::abs(s.u[i] - exact(c.cloud.uv[i])));
    std::printf("h %.3f: %zu nodes, max error %.3e", h, c.cloud.size(), error);
    if (last_h > 0.0) std::printf(", order %.2f", std::log(last_error / error) / std::log(last_h / h));
    std::printf("\n%s\n", s.summary.brief_report().c_str());
    last_error = error;
    last_h = h;
  }
  return 0;
}
