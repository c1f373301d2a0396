// The corners' singular functions and the fits enriched with them
// (solver/src/corner_singularities.cpp; docs/solver.md, "Corner singularities").
#include "corner_singularities.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace mfp::solver::detail {
namespace {

constexpr double kPi = std::numbers::pi;

// A closed polygon as a cloud: its vertices are control nodes, `per_edge` boundary nodes
// between them, segments with the domain on the left; curve k is edge k.
core::PointCloud polygon(const std::vector<core::Vec2>& v, int per_edge) {
  core::PointCloud c;
  const int n = static_cast<int>(v.size());
  std::vector<int> ids;
  for (int e = 0; e < n; ++e) {
    c.curve_names.push_back("e" + std::to_string(e));
    for (int k = 0; k <= per_edge; ++k) {
      const core::Vec2 p = v[e] + (v[(e + 1) % n] - v[e]) * (static_cast<double>(k) / (per_edge + 1));
      const int id = c.add(p, core::Vec3(p.x(), p.y(), 0.0), k == 0 ? core::NodeKind::Control : core::NodeKind::Boundary, e,
                           core::Vec2::Zero(), core::Metric2());
      c.curve_prev[id] = k == 0 ? (e + n - 1) % n : e;
      ids.push_back(id);
    }
  }
  for (std::size_t k = 0; k < ids.size(); ++k) c.segments.push_back({ids[k], ids[(k + 1) % ids.size()]});
  return c;
}

TEST(CornerSingularities, TheLShapesReentrantCornerIsTheOnlySingularOne) {
  // The L-shape (-1,1)^2 minus [0,1]x[-1,0], counter-clockwise; the corner at the origin.
  const auto l = polygon({{-1, -1}, {0, -1}, {0, 0}, {1, 0}, {1, 1}, {-1, 1}}, 3);
  const std::vector<EdgeCondition> dirichlet(l.curve_names.size(), EdgeCondition::Dirichlet);
  const auto corners = singular_corners(l, dirichlet);
  ASSERT_EQ(corners.size(), 1u);  // the five convex corners (lambda = 2) are not singular
  EXPECT_NEAR(corners[0].at.norm(), 0.0, 1e-15);
  EXPECT_NEAR(corners[0].omega, 1.5 * kPi, 1e-12);
  EXPECT_NEAR(corners[0].lambda, 2.0 / 3.0, 1e-12);
  EXPECT_TRUE(corners[0].sine);
  EXPECT_NEAR(corners[0].radius, 1.0, 1e-12);  // the distance to the next control node
  // Flux on both edges: the same exponent, the cosine; one of each: pi / (2 omega), and the
  // convex corners between a Dirichlet and a flux edge (lambda = 1) stay regular.
  std::vector<EdgeCondition> mixed = dirichlet;
  mixed[2] = EdgeCondition::Flux;  // the edge leaving the corner, (0,0) -> (1,0)
  const auto one = singular_corners(l, mixed);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0].lambda, 1.0 / 3.0, 1e-12);
  EXPECT_FALSE(one[0].sine);  // flux at theta = 0
  std::vector<EdgeCondition> robin = dirichlet;
  robin[1] = EdgeCondition::None;
  EXPECT_TRUE(singular_corners(l, robin).empty());
}

TEST(CornerSingularities, TheFunctionsVanishOrAreFluxFreeOnTheirEdgesAndAreHarmonic) {
  SingularCorner c;
  c.at = core::Vec2(0.3, -0.2);
  c.first = core::Vec2(std::cos(0.4), std::sin(0.4));
  c.omega = 1.6 * kPi;
  for (bool sine : {true, false}) {
    c.sine = sine;
    c.lambda = kPi / c.omega;
    for (double r : {1e-3, 0.1, 0.7}) {
      const core::Vec2 e0 = c.at + r * c.first;
      const core::Vec2 e1 = c.at + r * core::Vec2(std::cos(0.4 + c.omega), std::sin(0.4 + c.omega));
      const auto s0 = singular_function(c, e0), s1 = singular_function(c, e1);
      // The normal derivative on an edge: the gradient across it.
      const core::Vec2 n0(-c.first.y(), c.first.x());
      const core::Vec2 n1(-std::sin(0.4 + c.omega), std::cos(0.4 + c.omega));
      const double scale = std::pow(r, c.lambda);
      if (sine) {
        EXPECT_NEAR(s0[0], 0.0, 1e-12 * scale);
        EXPECT_NEAR(s1[0], 0.0, 1e-12 * scale);
      } else {
        EXPECT_NEAR(s0[1] * n0.x() + s0[2] * n0.y(), 0.0, 1e-12 * scale / r);
        EXPECT_NEAR(s1[1] * n1.x() + s1[2] * n1.y(), 0.0, 1e-12 * scale / r);
      }
      // Inside: harmonic, and the derivatives those of the values (central differences).
      const core::Vec2 p = c.at + r * core::Vec2(std::cos(0.4 + 0.3 * c.omega), std::sin(0.4 + 0.3 * c.omega));
      const auto s = singular_function(c, p);
      EXPECT_NEAR(s[3] + s[5], 0.0, 1e-12 * std::abs(s[3]) + 1e-300);
      const double h = 1e-5 * r;
      const auto sx = singular_function(c, p + core::Vec2(h, 0)), sxm = singular_function(c, p - core::Vec2(h, 0));
      const auto sy = singular_function(c, p + core::Vec2(0, h)), sym = singular_function(c, p - core::Vec2(0, h));
      EXPECT_NEAR(s[1], (sx[0] - sxm[0]) / (2 * h), 1e-6 * scale / r);
      EXPECT_NEAR(s[2], (sy[0] - sym[0]) / (2 * h), 1e-6 * scale / r);
      EXPECT_NEAR(s[3], (sx[1] - sxm[1]) / (2 * h), 1e-5 * scale / (r * r));
      EXPECT_NEAR(s[4], (sy[1] - sym[1]) / (2 * h), 1e-5 * scale / (r * r));
    }
  }
}

// The tip of a slit along the positive x axis, Dirichlet on both faces.
SingularCorner slit_tip() {
  SingularCorner c;
  c.at = core::Vec2(0, 0);
  c.first = core::Vec2(1, 0);
  c.omega = 2 * kPi;
  c.lambda = 0.5;
  c.radius = 1.0;
  return c;
}

// A fit enriched with the slit's function reproduces the derivatives of smooth + c s at a
// node next to the tip, where the polynomial fit alone is off by O(1).
TEST(CornerSingularities, TheEnrichedFitIsExactForTheSingularFunctionPlusAQuadratic) {
  const SingularCorner c = slit_tip();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const core::Vec2 x0(-0.02, 0.015);
  std::vector<core::Vec2> pts{x0};
  while (pts.size() < 16) {
    const core::Vec2 p = x0 + 0.02 * core::Vec2(u(rng), u(rng));
    if (!(std::abs(p.y()) < 1e-9 && p.x() > 0)) pts.push_back(p);
  }
  const auto field = [&](const core::Vec2& p) {
    return 1.0 + 2.0 * p.x() - p.y() + 3.0 * p.x() * p.y() + 2.5 * singular_function(c, p)[0];
  };
  for (int m : {6, 15}) {
    if (m == 15)
      while (pts.size() < 40) pts.push_back(x0 + 0.02 * core::Vec2(u(rng), u(rng)));
    ShapeWeights w = wls_weights(pts, core::Metric2::isotropic(0.01), m, 0.3);
    ASSERT_TRUE(w.full_rank);
    ShapeWeights plain = w;
    ASSERT_TRUE(enrich_weights(w, pts, core::Metric2::isotropic(0.01), m, 0.3, {}, {&c}));
    double lap = 0.0, lap_plain = 0.0, dx = 0.0;
    for (std::size_t j = 0; j < pts.size(); ++j) {
      const double v = field(pts[j]);
      lap += (w.weights(kDxx, static_cast<int>(j)) + w.weights(kDyy, static_cast<int>(j))) * v;
      lap_plain += (plain.weights(kDxx, static_cast<int>(j)) + plain.weights(kDyy, static_cast<int>(j))) * v;
      dx += w.weights(kDx, static_cast<int>(j)) * v;
    }
    const auto s = singular_function(c, x0);
    EXPECT_NEAR(lap, 0.0, 1e-6) << m;  // Laplace(1 + 2x - y + 3xy + 2.5 s) = 0
    EXPECT_GT(std::abs(lap_plain), 1e-2) << m;
    EXPECT_NEAR(dx, 2.0 + 3.0 * x0.y() + 2.5 * s[1], 1e-7 * std::abs(s[1])) << m;
  }
}

// The remainder after the Taylor polynomial of degree p at a centre: f less the terms built
// from singular_function's derivatives (p = 2, away from the centre, where the difference is
// accurate), O(|x - c|^(p+1)) towards the centre, continuous where the series takes over
// (|t| = 1/2), and on the slit's other face taken on that face's sheet.
TEST(CornerSingularities, TheRemainderIsTheFunctionLessItsTaylorPolynomial) {
  const SingularCorner c = slit_tip();
  const core::Vec2 x0(-0.3, 0.2);
  const auto s0 = singular_function(c, x0);
  const auto taylor2 = [&](const core::Vec2& p) {
    const double dx = p.x() - x0.x(), dy = p.y() - x0.y();
    return s0[0] + s0[1] * dx + s0[2] * dy + 0.5 * s0[3] * dx * dx + s0[4] * dx * dy + 0.5 * s0[5] * dy * dy;
  };
  const double r0 = x0.norm();
  for (double a : {0.0, 1.0, 2.0, 4.0}) {
    const core::Vec2 dir(std::cos(a), std::sin(a));
    // Far (|t| = 0.6 and 0.3): the direct difference.
    for (double t : {0.6, 0.3}) {
      const core::Vec2 p = x0 + t * r0 * dir;
      if (p.y() * x0.y() < 0 && p.x() > 0) continue;  // across the slit
      EXPECT_NEAR(singular_remainder(c, x0, p, 2), singular_function(c, p)[0] - taylor2(p), 1e-12) << a << " " << t;
    }
    // Either side of |t| = 1/2, where the series takes over: continuous.
    const double below = singular_remainder(c, x0, x0 + 0.5 * (1 - 1e-12) * r0 * dir, 4);
    const double above = singular_remainder(c, x0, x0 + 0.5 * (1 + 1e-12) * r0 * dir, 4);
    EXPECT_NEAR(below, above, 1e-9 * std::abs(below)) << a;
    // Towards the centre the remainder of degree p falls as the distance^(p+1).
    for (int p : {2, 4}) {
      const double e1 = std::abs(singular_remainder(c, x0, x0 + 1e-2 * dir, p));
      const double e2 = std::abs(singular_remainder(c, x0, x0 + 1e-3 * dir, p));
      EXPECT_NEAR(std::log10(e1 / e2), p + 1.0, 0.05) << a << " " << p;
      EXPECT_GT(e2, 0.0);
    }
  }
  // Just below the slit's face x > 0, from a centre just above it: the function's own value
  // there (theta near 2 pi), not the continuation across the face.
  const core::Vec2 above_face(0.2, 1e-3), below_face(0.2, -1e-3);
  EXPECT_NEAR(
      singular_remainder(c, above_face, below_face, 2) + 0.0,
      singular_function(c, below_face)[0] -
          [&] {
            const auto d = singular_function(c, above_face);
            const double dy = below_face.y() - above_face.y();
            return d[0] + d[2] * dy + 0.5 * d[5] * dy * dy;
          }(),
      1e-12);
}

}  // namespace
}  // namespace mfp::solver::detail
