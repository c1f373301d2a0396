// Metric construction for adaptation: the Ceres fit, Lp normalisation, clipping,
// intersection and gradation.
#include "mfp/adapt/metric_ops.hpp"
#include "mfp/adapt/loop.hpp"
#include "mfp/adapt/metric_fit.hpp"
#include "mfp/core/metric_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace mfp::adapt {
namespace {

TEST(MetricFit, RecoversAKnownMetricFromExactDirectionalErrorsOfAQuadratic) {
  // u = 1/2 x^T H x has directional errors e = 1/2 d^T H d along every edge d; with targets
  // t = e / tau the fit must return M = H / (2 tau) at every node (no coupling needed).
  const Metric2 h = Metric2::from_spacing(0.2, 0.01, 0.4);  // an SPD "Hessian"
  const double tau = 3.0;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> x;
  for (int i = 0; i < 60; ++i) x.emplace_back(u(rng), u(rng));
  std::vector<std::vector<std::pair<int, double>>> edges(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j)
      if (i != j && (x[i] - x[j]).norm() < 0.3) edges[i].emplace_back(static_cast<int>(j), 0.5 * h.length_squared(x[j] - x[i]) / tau);
  FitOptions o;
  o.coupling = 0.0;
  FitSummary s;
  const auto m = fit_metrics(x, edges, o, s);
  ASSERT_TRUE(s.usable) << s.message;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (edges[i].size() < 3) continue;
    EXPECT_NEAR(m[i].a(), h.a() / (2 * tau), 1e-6 * h.a() / tau);
    EXPECT_NEAR(m[i].b(), h.b() / (2 * tau), 1e-6 * h.a() / tau);
    EXPECT_NEAR(m[i].c(), h.c() / (2 * tau), 1e-6 * h.c() / tau);
  }
  // With coupling the exact answer is unchanged (all nodes agree).
  o.coupling = 0.1;
  const auto mc = fit_metrics(x, edges, o, s);
  EXPECT_NEAR(mc[0].a(), m[0].a(), 1e-6 * m[0].a());
}

TEST(MetricFit, ANodeWhoseFitRunsAwayRestartsFromItsStartingMetricAndTheFitStaysUsable) {
  // Unit targets along x and y and a vanishing one along the diagonal: the optimum is the
  // singular limit of M (h along the diagonal without bound). The first sweep drives S to
  // the clamp at +-50, where exp(S) rounds to a matrix that is not positive definite, whose
  // lengths have no logarithm: the node must go back to its starting metric (counted), so
  // that the coupled sweep, its own and its neighbours', starts from finite lengths; the
  // fit stays usable (it used to fail the whole level: "1 node fits were not usable") and
  // every metric is positive definite. Without the coupling the node keeps its start.
  const double h = 0.01;
  const std::vector<Vec2> x = {{0, 0}, {h, 0}, {0, h}, {h, h}, {-h, -h}, {-h, 0}, {0, -h}};
  std::vector<std::vector<std::pair<int, double>>> edges(x.size());
  for (int j = 1; j < 7; ++j) edges[0].emplace_back(j, j == 3 || j == 4 ? 1e-300 : 1.0);
  for (int i = 1; i < 7; ++i) edges[i].emplace_back(0, 1.0);
  for (const double coupling : {0.0, 0.05}) {
    FitOptions o;
    o.coupling = coupling;
    FitSummary s;
    const auto m = fit_metrics(x, edges, o, s);
    ASSERT_TRUE(s.usable) << s.message;
    EXPECT_EQ(s.restarted, 1) << s.message;
    EXPECT_TRUE(std::isfinite(s.final_cost));
    for (const Metric2& mi : m) EXPECT_TRUE(std::isfinite(mi.det()) && mi.det() > 0.0 && mi.a() > 0.0);
    const core::Principal p = m[0].principal();
    if (coupling == 0.0) {
      EXPECT_NEAR(p.h1, p.h2, 1e-12 * p.h1);
    }
  }
}

TEST(MetricFit, TheHuberLossKeepsAWildTargetFromPullingTheFitAndTheCostIsItsSum) {
  // Exact targets of a known metric on every edge but one per node, which asks for 1e6
  // times the squared length: its log residual is log(1e6) = 13.8, which the Huber loss
  // (scale 1) counts linearly, a plain least-squares fit (scale 1e9) quadratically. The
  // Huber fit's inlier residuals must stay several times smaller than the plain fit's, and
  // the reported cost is sum_i 1/2 sum_j rho(r_ij^2) at the metrics returned.
  const Metric2 h = Metric2::from_spacing(0.05, 0.02, 0.3);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> x;
  for (int i = 0; i < 60; ++i) x.emplace_back(u(rng), u(rng));
  std::vector<std::vector<std::pair<int, double>>> edges(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j)
      if (i != j && (x[i] - x[j]).norm() < 0.4) {
        const double t = h.length_squared(x[j] - x[i]);
        edges[i].emplace_back(static_cast<int>(j), edges[i].empty() ? 1e6 * t : t);
      }
  FitOptions o;
  o.coupling = 0.0;
  FitSummary s, plain_summary;
  const auto m = fit_metrics(x, edges, o, s);
  ASSERT_TRUE(s.usable) << s.message;
  FitOptions plain = o;
  plain.huber = 1e9;
  const auto mp = fit_metrics(x, edges, plain, plain_summary);
  ASSERT_TRUE(plain_summary.usable) << plain_summary.message;
  double cost = 0.0, inlier_huber = 0.0, inlier_plain = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_GE(edges[i].size(), 10u);
    for (std::size_t k = 0; k < edges[i].size(); ++k) {
      const auto& [j, t] = edges[i][k];
      const double r = std::log(m[i].length_squared(x[j] - x[i]) / t);
      cost += 0.5 * (std::abs(r) <= o.huber ? r * r : 2.0 * o.huber * std::abs(r) - o.huber * o.huber);
      if (k == 0) continue;
      inlier_huber += r * r;
      inlier_plain += std::pow(std::log(mp[i].length_squared(x[j] - x[i]) / t), 2);
    }
  }
  EXPECT_LT(inlier_huber, 0.1 * inlier_plain);
  EXPECT_NEAR(s.final_cost, cost, 1e-9 * cost);
  EXPECT_LT(s.final_cost, s.initial_cost);
  EXPECT_GT(s.iterations, 0);
}

TEST(Reports, FitAndAdaptiveRunsSayWhatHappenedInOneLine) {
  FitSummary f;
  f.usable = true;
  f.initial_cost = 12.5;
  f.final_cost = 0.25;
  f.iterations = 7;
  f.seconds = 0.5;
  EXPECT_EQ(f.brief_report(), "fit: cost 12.5 -> 0.25 in 7 iterations, 0.50 s");
  f.usable = false;
  f.message = "no edges";
  EXPECT_EQ(f.brief_report(), "fit failed: no edges");
  AdaptResult r;
  r.levels = 8;
  r.stop_reason = "maximum levels";
  EXPECT_EQ(r.brief_report(), "8 levels; stopped: maximum levels");
  r.levels = 1;
  r.failed = true;
  r.stop_reason = "level 1 failed: the metric fit failed: no edges";
  EXPECT_EQ(r.brief_report(), "1 level; FAILED: level 1 failed: the metric fit failed: no edges");
}

TEST(MetricFit, ExpSymmetricMatchesTheEigenDecomposition) {
  const double s[3] = {0.3, -0.7, 1.1};
  double m[3];
  exp_symmetric(s, m);
  Eigen::Matrix2d S;
  S << s[0], s[1], s[1], s[2];
  const Metric2 want = core::exp_symmetric(S);
  EXPECT_NEAR(m[0], want.a(), 1e-12);
  EXPECT_NEAR(m[1], want.b(), 1e-12);
  EXPECT_NEAR(m[2], want.c(), 1e-12);
}

TEST(LpNormalize, HitsTheTargetCount) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.1, 10.0);
  std::vector<Metric2> m;
  std::vector<double> area;
  for (int i = 0; i < 500; ++i) {
    m.push_back(Metric2::from_spacing(u(rng), u(rng), u(rng)));
    area.push_back(0.002 * u(rng));
  }
  for (double p : {1.0, 2.0, 4.0, std::numeric_limits<double>::infinity()})
    for (int order : {2, 3}) {
      const auto out = lp_normalize(m, area, 12345.0, p, order);
      double count = 0.0;
      for (std::size_t i = 0; i < out.size(); ++i) count += std::sqrt(out[i].det()) * area[i];
      EXPECT_NEAR(count, 12345.0, 1e-9 * 12345.0);
      // Independent of the input's scale.
      std::vector<Metric2> scaled;
      for (const auto& x : m) scaled.push_back(x.scaled(7.0));
      EXPECT_NEAR(lp_normalize(scaled, area, 12345.0, p, order)[3].a(), out[3].a(), 1e-9 * out[3].a());
    }
  // Order 3 weights the local determinant less (exponent -1/(3p+2) against -1/(2p+2)): the
  // ratio of the largest to the smallest metric's determinant shrinks less.
  const auto o2 = lp_normalize(m, area, 12345.0, 2.0, 2), o3 = lp_normalize(m, area, 12345.0, 2.0, 3);
  EXPECT_NEAR(o3[0].det() / o3[1].det(), std::pow(m[0].det() / m[1].det(), 1.0 - 2.0 / 8.0), 1e-9 * o3[0].det() / o3[1].det());
  EXPECT_NEAR(o2[0].det() / o2[1].det(), std::pow(m[0].det() / m[1].det(), 1.0 - 2.0 / 6.0), 1e-9 * o2[0].det() / o2[1].det());
  // p = inf keeps the shape and the relative size of every metric (one common factor), and
  // is the limit of large p.
  const double inf = std::numeric_limits<double>::infinity();
  const auto l_inf = lp_normalize(m, area, 12345.0, inf), l_big = lp_normalize(m, area, 12345.0, 1e9);
  const double factor = l_inf[0].a() / m[0].a();
  for (std::size_t i = 0; i < m.size(); ++i) {
    EXPECT_NEAR(l_inf[i].a(), factor * m[i].a(), 1e-9 * l_inf[i].a());
    EXPECT_NEAR(l_inf[i].c(), factor * m[i].c(), 1e-9 * l_inf[i].c());
    EXPECT_NEAR(l_big[i].a(), l_inf[i].a(), 1e-6 * l_inf[i].a());
  }
}

TEST(Clip, BoundsSpacingsAndAnisotropy) {
  const Metric2 c = clip(Metric2::from_spacing(10.0, 1e-6, 0.3), 1e-3, 1.0, 50.0);
  const core::Principal p = c.principal();
  EXPECT_NEAR(p.h2, 1e-3, 1e-12);
  EXPECT_NEAR(p.h1, 50.0 * 1e-3, 1e-9);
}

TEST(Intersect, IsSmallerThanBothAndTheLargestSuch) {
  const Metric2 a = Metric2::from_spacing(1.0, 0.1, 0.0), b = Metric2::from_spacing(1.0, 0.1, 1.2);
  const Metric2 m = intersect(a, b);
  for (int k = 0; k < 360; ++k) {
    const Vec2 d(std::cos(k * M_PI / 180), std::sin(k * M_PI / 180));
    EXPECT_GE(m.length(d), a.length(d) * (1 - 1e-9));
    EXPECT_GE(m.length(d), b.length(d) * (1 - 1e-9));
  }
  EXPECT_NEAR(intersect(a, a).a(), a.a(), 1e-9 * a.a());
}

TEST(Gradate, BoundsTheGrowthAlongEveryEdge) {
  // A line of nodes with a spacing jump of 100 in the middle.
  std::vector<Vec2> x;
  std::vector<Metric2> m;
  std::vector<std::pair<int, int>> edges;
  for (int i = 0; i < 100; ++i) {
    x.emplace_back(0.01 * i, 0.0);
    m.push_back(Metric2::isotropic(i < 50 ? 0.001 : 0.1));
    if (i > 0) edges.emplace_back(i - 1, i);
  }
  const double beta = 1.3;
  gradate(x, m, edges, beta);
  for (const auto& [i, j] : edges) {
    for (int dir = 0; dir < 2; ++dir) {
      const int a = dir ? j : i, b = dir ? i : j;
      const double l = m[a].distance(x[a], x[b]);
      const double eta = 1.0 / (1.0 + (beta - 1.0) * l);
      // M_b >= eta^2 M_a: spacings grow by at most 1 + (beta - 1) l along the edge.
      for (int k = 0; k < 8; ++k) {
        const Vec2 d(std::cos(k * 0.4), std::sin(k * 0.4));
        EXPECT_GE(m[b].length(d), eta * m[a].length(d) * (1 - 1e-5));
      }
    }
  }
  EXPECT_LT(1.0 / std::sqrt(m[50].a()), 0.05);  // the coarse side was refined next to the jump
}

}  // namespace
}  // namespace mfp::adapt
