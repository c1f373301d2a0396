// The next level's metrics sized by the defect: equidistribution of |d| h^2, the neighbours'
// mean where a node has no defect, and the refinement cap.
#include "mfp/adapt/next_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace mfp::adapt {
namespace {

// An n x n grid of interior nodes with spacing h on [0, 1]^2 (isotropic metrics 1 / h^2).
core::PointCloud grid(int n) {
  core::PointCloud c;
  const double h = 1.0 / (n - 1);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      c.add({i * h, j * h}, {i * h, j * h, 0.0}, core::NodeKind::Interior, -1, {0.0, 0.0}, core::Metric2(1 / (h * h), 0.0, 1 / (h * h)));
  return c;
}

TEST(DefectDensities, EquidistributeTheLocalErrorOfTheDefect) {
  const core::PointCloud c = grid(5);
  const double h = 0.25;
  std::vector<double> d(c.size(), 1.0);
  d[3] = 8.0;                                       // eta 8x larger: h_new 2x finer, density 4x
  d[7] = std::numeric_limits<double>::quiet_NaN();  // a Dirichlet node: its neighbours' mean
  std::vector<std::vector<int>> nb(c.size());
  nb[7] = {6, 8};
  const std::vector<double> rho = defect_densities(c, d, nb);
  const double base = std::pow(h * h, 2.0 / 3.0) / (h * h);  // h^-2 (|d| h^2)^(2/3)
  EXPECT_NEAR(rho[0], base, 1e-12 * base);
  EXPECT_NEAR(rho[3] / rho[0], 4.0, 1e-12);
  EXPECT_NEAR(rho[7], base, 1e-12 * base);
  // The root mean square over the neighbours: sqrt((1 + 64) / 2) for a node next to node 3.
  nb[2] = {3};
  EXPECT_NEAR(defect_densities(c, d, nb)[2] / base, std::pow(std::sqrt(65.0 / 2.0), 2.0 / 3.0), 1e-12);
}

// For a solve of degree p the local error is eta ~ K h^(p+1): density h^-2 eta^(2/(p+1)), so
// a defect 32x larger asks a spacing 2x finer from a quartic solve (eta ~ h^5).
TEST(DefectDensities, FollowTheOrderOfTheSolvesBasis) {
  const core::PointCloud c = grid(5);
  const double h = 0.25;
  std::vector<double> d(c.size(), 1.0);
  d[3] = 32.0;
  const std::vector<std::vector<int>> nb(c.size());
  const std::vector<double> rho = defect_densities(c, d, nb, 4);
  const double base = std::pow(h * h, 2.0 / 5.0) / (h * h);
  EXPECT_NEAR(rho[0], base, 1e-12 * base);
  EXPECT_NEAR(rho[3] / rho[0], 4.0, 1e-12);
  // The quadratic basis's exponent differs: 32^(2/3) = 10.1.
  EXPECT_NEAR(defect_densities(c, d, nb, 2)[3] / defect_densities(c, d, nb, 2)[0], std::pow(32.0, 2.0 / 3.0), 1e-12);
}

// The worst directional error of a shape: max over the directions of its unit circle scaled
// to r (what minimax_shape minimises).
double worst_error(const CubicForm& f, const core::Metric2& shape, double r) {
  const core::Principal p = shape.principal();
  double e = 0.0;
  for (int k = 0; k < 720; ++k) {
    const double phi = M_PI * k / 720;
    e = std::max(e, f(r * (p.h1 * std::cos(phi) * p.e1 + p.h2 * std::sin(phi) * p.e2)));
  }
  return e;
}

TEST(MinimaxShape, KeepsTheStretchOfAStraightFrontAndBoundsACurvedOnes) {
  // u = U(y + kappa x^2 / 2): T3 = U''' y^3 / 6 + kappa U'' x^2 y / 2 (x along the front).
  CubicForm straight, curved;
  straight.a[3] = curved.a[3] = 1.0;                                            // U''' / 6
  curved.a[1] = 0.05;                                                           // kappa U'' / 2
  const core::Metric2 stretched = core::Metric2::from_spacing(10.0, 0.1, 0.0);  // stretch 100 along x, det 1
  const double r = 1.0;
  // Straight: stretching along the front only shortens the edges across it; the fitted
  // stretch stays.
  const core::Principal ps = minimax_shape(straight, stretched, r).principal();
  EXPECT_NEAR(ps.h1 / ps.h2, 100.0, 1e-6);
  // Curved: the mixed term grows with the stretch; the minimax stretch is smaller, and its
  // worst error is below both the fitted shape's and the isotropic one's.
  const core::Metric2 m = minimax_shape(curved, stretched, r);
  const core::Principal pc = m.principal();
  EXPECT_GT(pc.h1 / pc.h2, 4.0);
  EXPECT_LT(pc.h1 / pc.h2, 50.0);
  EXPECT_NEAR(m.det(), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(pc.e1.x()), 1.0, 1e-9);  // along the same axis
  EXPECT_LT(worst_error(curved, m, r), 0.6 * worst_error(curved, stretched, r));
  EXPECT_LT(worst_error(curved, m, r), 0.2 * worst_error(curved, core::Metric2(), r));
  // An isotropic shape stays isotropic.
  EXPECT_NEAR(minimax_shape(curved, core::Metric2(), r).a(), 1.0, 1e-12);
}

TEST(NextMetrics, SizedByTheDefectRefineWhereItIsLargeAndAtMostByMaxRefinement) {
  const core::PointCloud c = grid(21);
  std::vector<double> d(c.size(), 1.0), u(c.size(), 0.0);
  const std::size_t centre = 10 * 21 + 10;
  d[centre] = 1e12;  // a singular row: its spacing wants to fall by 1e4
  AdaptOptions o;    // the defaults: isotropic, sized by the defect, max_refinement 4
  const NextMetrics m = next_metrics(c, u, d, o, 1.0, 1e-9, 0.5);
  ASSERT_TRUE(m.fit.usable) << m.fit.message;
  ASSERT_EQ(m.metrics.size(), c.size());
  double densest = 0.0, away = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double ratio = std::sqrt(m.metrics[i].det()) / std::sqrt(c.metric[i].det());
    densest = std::max(densest, ratio);
    if (i == 0) away = ratio;
    EXPECT_LE(ratio, 16.0 * (1.0 + 1e-12)) << "node " << i;       // spacing at most 4x finer
    EXPECT_NEAR(m.metrics[i].b(), 0.0, 1e-9 * m.metrics[i].a());  // isotropic
  }
  EXPECT_GT(densest, 8.0 * away);  // refined at the singular row
  o.max_refinement = 100.0;
  const NextMetrics free = next_metrics(c, u, d, o, 1.0, 1e-9, 0.5);
  EXPECT_GT(std::sqrt(free.metrics[centre].det()) / std::sqrt(c.metric[centre].det()), 2.0 * 16.0);  // the cap is what held it
}

}  // namespace
}  // namespace mfp::adapt
