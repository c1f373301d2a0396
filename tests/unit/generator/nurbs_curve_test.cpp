// NURBS curves against exact circles and finite-difference derivatives.
#include "mfp/generator/geometry/nurbs_curve.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace mfp::generator {
namespace {

TEST(NurbsCurve, CircleIsExact) {
  const Vec2 c(0.3, -0.2);
  const double r = 1.7;
  const NurbsCurve circle = NurbsCurve::circle(c, r);
  for (int k = 0; k <= 1000; ++k) {
    const double t = circle.t_min() + (circle.t_max() - circle.t_min()) * k / 1000.0;
    EXPECT_NEAR((circle.point(t) - c).norm(), r, 1e-14 * r);
  }
  EXPECT_EQ(circle.start(), circle.end());
}

TEST(NurbsCurve, ArcEndsAtItsAngles) {
  const double a0 = 0.3, a1 = 2.9;
  const NurbsCurve arc = NurbsCurve::arc(Vec2(1, 1), 0.5, a0, a1);
  EXPECT_NEAR((arc.start() - Vec2(1 + 0.5 * std::cos(a0), 1 + 0.5 * std::sin(a0))).norm(), 0.0, 1e-15);
  EXPECT_NEAR((arc.end() - Vec2(1 + 0.5 * std::cos(a1), 1 + 0.5 * std::sin(a1))).norm(), 0.0, 1e-15);
  for (int k = 0; k <= 100; ++k) EXPECT_NEAR((arc.point(k / 100.0) - Vec2(1, 1)).norm(), 0.5, 1e-15);
  // Quadrants are swept counter-clockwise: the midpoint is at the mean angle.
  const Vec2 mid = arc.point(0.5) - Vec2(1, 1);
  EXPECT_GT(mid.y(), 0.0);
}

TEST(NurbsCurve, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int degree = 1; degree <= 4; ++degree) {
    const int n = degree + 4;
    std::vector<Vec2> pts;
    std::vector<double> w;
    for (int i = 0; i < n; ++i) {
      pts.emplace_back(u(rng), u(rng));
      w.push_back(0.5 + u(rng));
    }
    std::vector<double> knots(degree + 1, 0.0);
    for (int i = 1; i < n - degree; ++i) knots.push_back(static_cast<double>(i) / (n - degree) + 0.05 * (u(rng) - 0.5));
    for (int i = 0; i <= degree; ++i) knots.push_back(1.0);
    const NurbsCurve curve(degree, pts, w, knots);
    for (int k = 1; k < 20; ++k) {
      const double t = k / 20.0 + 0.013;
      Vec2 c, d1, d2;
      curve.evaluate(t, c, d1, &d2);
      const double h = 1e-6;
      const Vec2 fd1 = (curve.point(t + h) - curve.point(t - h)) / (2 * h);
      Vec2 cp, d1p, cm, d1m;
      curve.evaluate(t + h, cp, d1p);
      curve.evaluate(t - h, cm, d1m);
      const Vec2 fd2 = (d1p - d1m) / (2 * h);
      EXPECT_NEAR((d1 - fd1).norm(), 0.0, 1e-6 * (1 + d1.norm())) << "degree " << degree << " t " << t;
      if (degree >= 2) {
        EXPECT_NEAR((d2 - fd2).norm(), 0.0, 1e-4 * (1 + d2.norm())) << "degree " << degree;
      }
    }
  }
}

TEST(NurbsCurve, CircleTangentIsPerpendicularToRadius) {
  const NurbsCurve circle = NurbsCurve::circle(Vec2(0, 0), 2.0);
  for (int k = 0; k < 50; ++k) {
    Vec2 c, d1;
    circle.evaluate(k / 50.0, c, d1);
    EXPECT_NEAR(c.dot(d1) / (c.norm() * d1.norm()), 0.0, 1e-13);
    EXPECT_GT(core::cross(c, d1), 0.0);  // counter-clockwise
  }
}

TEST(NurbsCurve, CheckRejectsInconsistentData) {
  const std::vector<Vec2> p3{{0, 0}, {1, 1}, {2, 0}};
  EXPECT_EQ(NurbsCurve::check(2, p3, {1, 1, 1}, {0, 0, 0, 1, 1, 1}), "");
  EXPECT_NE(NurbsCurve::check(2, p3, {1, 1, 1}, {0, 0, 1, 1, 1}).find("knots"), std::string::npos);
  EXPECT_NE(NurbsCurve::check(2, p3, {1, 1}, {0, 0, 0, 1, 1, 1}).find("weight"), std::string::npos);
  EXPECT_NE(NurbsCurve::check(2, p3, {1, -1, 1}, {0, 0, 0, 1, 1, 1}).find("weight 1"), std::string::npos);
  EXPECT_NE(NurbsCurve::check(2, p3, {1, 1, 1}, {0, 0, 1, 0, 1, 1}).find("non-decreasing"), std::string::npos);
  EXPECT_NE(NurbsCurve::check(3, p3, {1, 1, 1}, {0, 0, 0, 0, 1, 1, 1}).find("at least 4 points"), std::string::npos);
  EXPECT_NE(NurbsCurve::check(2, p3, {1, 1, 1}, {0, 0, 0, 0, 0, 0}).find("empty"), std::string::npos);
  EXPECT_NE(NurbsCurve::check(0, p3, {1, 1, 1}, {0, 0, 1, 1}).find("degree"), std::string::npos);
  EXPECT_THROW(NurbsCurve(2, p3, {1, 1}, {0, 0, 0, 1, 1, 1}), std::invalid_argument);
}

// A polyline is cut only at its corners (a turn above 30 degrees) and its ends; between
// them one degree-1 piece runs through the vertices, with the parameter along its length.
TEST(Polyline, PiecesEndOnlyAtCornersAndEnds) {
  // Open: a 10-degree bend (smooth), a 90-degree corner.
  const double a = 10.0 * std::numbers::pi / 180.0;
  const std::vector<Vec2> open{{0, 0}, {1, 0}, {1 + std::cos(a), std::sin(a)}, {1 + std::cos(a), 3}};
  const std::vector<NurbsCurve> pieces = polyline_pieces(open, false);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0].points().size(), 3u);
  EXPECT_EQ(pieces[0].start(), open[0]);
  EXPECT_EQ(pieces[0].end(), open[2]);
  EXPECT_EQ(pieces[1].points(), (std::vector<Vec2>{open[2], open[3]}));
  // Chord-length parameter: the first vertex's knot is at 1 / (1 + 1).
  EXPECT_NEAR((pieces[0].point(0.5) - open[1]).norm(), 0.0, 1e-15);
  // A square keeps its four corners, each side a line as before.
  const std::vector<NurbsCurve> square = polyline_pieces({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}, true);
  ASSERT_EQ(square.size(), 4u);
  for (const NurbsCurve& side : square) EXPECT_EQ(side.points().size(), 2u);
  EXPECT_EQ(square[0].start(), Vec2(0, 0));
}

TEST(Polyline, ADigitisedCircleIsOnePieceAndAClosedOneStartsAtACorner) {
  std::vector<Vec2> circle;
  for (int k = 0; k < 2000; ++k) circle.emplace_back(std::cos(k * 2 * std::numbers::pi / 2000), std::sin(k * 2 * std::numbers::pi / 2000));
  circle.push_back(circle.front());
  const std::vector<NurbsCurve> round = polyline_pieces(circle, true);
  ASSERT_EQ(round.size(), 1u);
  EXPECT_EQ(round[0].points().size(), 2001u);
  // A D shape given from the middle of its arc: the pieces start at the first corner.
  std::vector<Vec2> d;
  for (int k = -10; k <= 10; ++k) d.emplace_back(std::cos(k * std::numbers::pi / 20), std::sin(k * std::numbers::pi / 20));
  std::rotate(d.begin(), d.begin() + 10, d.end());  // starts at (1, 0), mid-arc
  d.push_back(d.front());
  const std::vector<NurbsCurve> shape = polyline_pieces(d, true);
  ASSERT_EQ(shape.size(), 2u);  // the straight side from the first corner (0, 1), then the arc
  EXPECT_NEAR((shape[0].start() - Vec2(0, 1)).norm(), 0.0, 1e-15);
  EXPECT_EQ(shape[0].points().size(), 2u);
  EXPECT_EQ(shape[1].points().size(), 21u);
  EXPECT_EQ(shape[0].end(), shape[1].start());
  EXPECT_EQ(shape[1].end(), shape[0].start());
}

}  // namespace
}  // namespace mfp::generator
