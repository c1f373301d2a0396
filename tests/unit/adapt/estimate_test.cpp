// Derivative recovery for the metric: the Hessian of a quadratic and the third-order term of
// a cubic are recovered exactly (up to rounding) at interior nodes of an irregular cloud.
#include "mfp/adapt/estimate.hpp"
#include "mfp/solver/stencil.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mfp::adapt {
namespace {

using core::Vec2;

// A jittered 30 x 30 grid on the unit square, every node interior, metric of the spacing.
core::PointCloud jittered_cloud() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  core::PointCloud c;
  const int n = 30;
  const double h = 1.0 / (n - 1);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec2 p(h * (i + jitter(rng)), h * (j + jitter(rng)));
      c.add(p, core::Vec3(p.x(), p.y(), 0.0), core::NodeKind::Interior, -1, Vec2::Zero(), core::Metric2::from_spacing(h, h, 0.0));
    }
  return c;
}

bool away_from_the_edges(const Vec2& p) { return p.x() > 0.25 && p.x() < 0.75 && p.y() > 0.25 && p.y() < 0.75; }

TEST(Recovery, HessianOfAQuadraticIsExact) {
  const core::PointCloud c = jittered_cloud();
  const solver::StencilBuilder stencils(c);
  std::vector<double> u;
  for (const Vec2& p : c.uv) u.push_back(3.0 * p.x() * p.x() - 2.0 * p.x() * p.y() + 0.5 * p.y() * p.y() + p.x());
  const auto h = recover_hessians(c, stencils, u);
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!away_from_the_edges(c.uv[i])) continue;
    EXPECT_NEAR(h[i](0, 0), 6.0, 1e-6);
    EXPECT_NEAR(h[i](0, 1), -2.0, 1e-6);
    EXPECT_NEAR(h[i](1, 1), 1.0, 1e-6);
  }
}

TEST(Recovery, ThirdOrderTermOfACubicIsExactAndDrivesTheDirectionalErrors) {
  const core::PointCloud c = jittered_cloud();
  const solver::StencilBuilder stencils(c);
  // u = x^3 + 2 x^2 y - y^3 (+ lower-order terms): T3(d) = dx^3 + 2 dx^2 dy - dy^3, T4 = 0.
  auto t3 = [](const Vec2& d) { return d.x() * d.x() * d.x() + 2.0 * d.x() * d.x() * d.y() - d.y() * d.y() * d.y(); };
  std::vector<double> u;
  for (const Vec2& p : c.uv) u.push_back(t3(p) + 0.3 * p.x() * p.y() - p.y());
  const auto forms = recover_cubic_forms(c, stencils, u);
  const auto edges = cubic_directional_errors(c, stencils, forms, true);
  const auto iso = cubic_directional_errors(c, stencils, forms, false);
  int checked = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!away_from_the_edges(c.uv[i])) continue;
    for (double angle : {0.0, 0.7, 1.9, 2.6}) {
      const Vec2 d(std::cos(angle), std::sin(angle));
      EXPECT_NEAR(forms[i](d), std::abs(t3(d)), 1e-5) << i;
    }
    ASSERT_EQ(edges[i].size(), 11u);
    for (std::size_t k = 0; k < edges[i].size(); ++k) {
      const Vec2 d = c.uv[edges[i][k].first] - c.uv[i];
      EXPECT_NEAR(edges[i][k].second, std::pow(std::abs(t3(d)), 2.0 / 3.0), 1e-6) << i;
      // Isotropic: the largest |T3| over the directions (sampled every degree) times |d|^3,
      // never below the edge's own but for the sampling.
      EXPECT_GE(iso[i][k].second, edges[i][k].second * (1.0 - 1e-3));
    }
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

}  // namespace
}  // namespace mfp::adapt
