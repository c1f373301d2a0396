// Every benchmark's source (cases/benchmarks, and the problems outside the suite in
// bench/problems) is the operator applied to its exact solution: at random points of
// the domain, -div(k grad u) + a . grad u + c u of the `exact` expression, by fourth-order
// central differences at two steps, matches `source` wherever the differences have converged
// (near a front or a singular line they have not, and the point is skipped).
#include "mfp/io/case.hpp"

#include "support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace mfp {
namespace {

// The case files, as paths relative to the source tree.
std::vector<std::string> benchmark_cases() {
  std::vector<std::string> out;
  for (const char* folder : {"cases/benchmarks", "bench/problems"})
    for (const auto& e : std::filesystem::directory_iterator(test::source_path(folder)))
      if (e.path().extension() == ".yaml") out.push_back(std::string(folder) + "/" + e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

class BenchmarkSource : public ::testing::TestWithParam<std::string> {};

TEST_P(BenchmarkSource, IsTheOperatorAppliedToTheExactSolution) {
  const io::Case c = io::read_case(test::source_path(GetParam()));
  ASSERT_TRUE(c.problem && c.problem->exact) << "a benchmark needs problem.exact";
  const io::ProblemSpec& p = *c.problem;
  auto value = [](const std::shared_ptr<io::Expression>& e, double x, double y, double otherwise) { return e ? (*e)(x, y) : otherwise; };
  // The operator at (x, y) by fourth-order central differences with step h.
  auto op = [&](double x, double y, double h) {
    auto d1 = [&](const std::shared_ptr<io::Expression>& e, double dx, double dy, double otherwise) {
      auto f = [&](double t) { return value(e, x + t * dx, y + t * dy, otherwise); };
      return (-f(2 * h) + 8 * f(h) - 8 * f(-h) + f(-2 * h)) / (12 * h);
    };
    auto d2 = [&](const std::shared_ptr<io::Expression>& e, double dx, double dy) {
      auto f = [&](double t) { return (*e)(x + t * dx, y + t * dy); };
      return (-f(2 * h) + 16 * f(h) - 30 * f(0) + 16 * f(-h) - f(-2 * h)) / (12 * h * h);
    };
    const double k = value(p.diffusion, x, y, 1.0);
    const double ux = d1(p.exact, 1, 0, 0), uy = d1(p.exact, 0, 1, 0);
    const double lap = d2(p.exact, 1, 0) + d2(p.exact, 0, 1);
    const double kx = p.diffusion ? d1(p.diffusion, 1, 0, 1.0) : 0.0, ky = p.diffusion ? d1(p.diffusion, 0, 1, 1.0) : 0.0;
    return -(k * lap + kx * ux + ky * uy) + value(p.velocity_x, x, y, 0) * ux + value(p.velocity_y, x, y, 0) * uy +
           value(p.reaction, x, y, 0) * (*p.exact)(x, y);
  };
  const generator::Domain& domain = c.flat().domain;
  const core::Box2 box = domain.bounds();
  const double h = 1e-3 * domain.size();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(box.lo.x(), box.hi.x()), uy(box.lo.y(), box.hi.y());
  int verified = 0, sampled = 0;
  while (sampled < 400) {
    const double x = ux(rng), y = uy(rng);
    if (!domain.contains({x, y})) continue;
    ++sampled;
    double f = 0, coarse = 0, fine = 0;
    try {
      f = value(p.source, x, y, 0.0);
      coarse = op(x, y, 2 * h);
      fine = op(x, y, h);
    } catch (const core::InputError&) {
      continue;  // a difference point on a singularity or outside the expression's domain
    }
    const double scale = 1.0 + std::abs(f);
    if (std::abs(coarse - fine) > 1e-5 * scale) continue;  // not converged here
    ++verified;
    EXPECT_NEAR(fine, f, 1e-4 * scale) << GetParam() << " at (" << x << ", " << y << ")";
  }
  EXPECT_GE(verified, 100) << GetParam() << ": too few points where the differences converged";
}

INSTANTIATE_TEST_SUITE_P(Cases, BenchmarkSource, ::testing::ValuesIn(benchmark_cases()),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           // cases/benchmarks/lshape.yaml -> benchmarks_lshape
                           std::string n = i.param.substr(i.param.find('/') + 1);
                           n = n.substr(0, n.rfind('.'));
                           for (char& ch : n)
                             if (ch == '-' || ch == '/') ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace mfp
