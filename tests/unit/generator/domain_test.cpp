// Domain validation and orientation.
#include "mfp/generator/geometry/geometry.hpp"

#include "mfp/core/metric_field.hpp"
#include "mfp/generator/generator.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>
#include <string>

namespace mfp::generator {
namespace {

Curve polyline(const std::string& id, std::vector<Vec2> pts, bool closed) {
  Curve c;
  c.id = id;
  if (closed) pts.push_back(pts.front());
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) c.pieces.push_back(NurbsCurve::line(pts[i], pts[i + 1]));
  return c;
}

Curve circle(const std::string& id, Vec2 c, double r) {
  Curve out;
  out.id = id;
  out.pieces.push_back(NurbsCurve::circle(c, r));
  return out;
}

Geometry square_with(std::vector<Curve> holes) {
  Geometry g;
  g.curves.push_back(polyline("outer", {{0, 0}, {0, 1}, {1, 1}, {1, 0}}, true));  // clockwise on purpose
  g.loops.push_back({{0, false, {}}});
  for (auto& h : holes) {
    g.curves.push_back(std::move(h));
    g.loops.push_back({{static_cast<int>(g.curves.size()) - 1, false, {}}});
  }
  return g;
}

TEST(Domain, OrientsOuterCounterClockwiseAndHolesClockwise) {
  const Domain d = Domain::build(square_with({circle("hole", {0.5, 0.5}, 0.2)}));
  EXPECT_NEAR(d.area(), 1.0 - std::numbers::pi * 0.04, 2e-3);
  // The outer loop was given clockwise: it is reversed.
  EXPECT_TRUE(d.loops()[0].pieces.front().reversed);
  // The circle is counter-clockwise as built: reversed to make it a clockwise hole.
  EXPECT_TRUE(d.loops()[1].pieces.front().reversed);
  EXPECT_TRUE(d.contains({0.1, 0.1}));
  EXPECT_FALSE(d.contains({0.5, 0.5}));
  EXPECT_FALSE(d.contains({1.5, 0.5}));
}

TEST(Domain, RejectsOpenLoop) {
  Geometry g;
  g.curves.push_back(polyline("outer", {{0, 0}, {1, 0}, {1, 1}}, false));
  g.loops.push_back({{0, false, {}}});
  try {
    Domain::build(g);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
  }
}

TEST(Domain, RejectsSelfIntersectingLoop) {
  Geometry g;
  g.curves.push_back(polyline("bowtie", {{0, 0}, {1, 1}, {1, 0}, {0, 1}}, true));
  g.loops.push_back({{0, false, {}}});
  EXPECT_THROW(Domain::build(g), core::InputError);
}

TEST(Domain, RejectsHoleOutsideCrossingOrNested) {
  EXPECT_THROW(Domain::build(square_with({circle("away", {3, 3}, 0.2)})), core::InputError);
  EXPECT_THROW(Domain::build(square_with({circle("crossing", {1.0, 0.5}, 0.2)})), core::InputError);
  EXPECT_THROW(Domain::build(square_with({circle("a", {0.5, 0.5}, 0.3), circle("b", {0.5, 0.5}, 0.1)})), core::InputError);
}

TEST(Domain, AttachesAnEdgeCrackToTheLoopCorner) {
  Geometry g;
  g.curves.push_back(polyline("outer", {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0.5}}, true));
  Curve crack;
  crack.id = "crack";
  crack.pieces.push_back(NurbsCurve::line({0.5, 0.5}, {0, 0.5}));  // given tip first
  g.curves.push_back(crack);
  g.loops.push_back({{0, false, {}}});
  g.cracks.push_back({1, false, {}});
  const Domain d = Domain::build(g);
  ASSERT_EQ(d.cracks().size(), 1u);
  EXPECT_EQ(d.cracks()[0].attach_loop, 0);
  EXPECT_EQ(d.start_of(d.cracks()[0].pieces.front()), Vec2(0, 0.5));  // reoriented from the mouth
}

TEST(Domain, RejectsCrackOutsideTheDomain) {
  Geometry g = square_with({});
  Curve crack;
  crack.id = "crack";
  crack.pieces.push_back(NurbsCurve::line({1.5, 0.5}, {2, 0.5}));
  g.curves.push_back(crack);
  g.cracks.push_back({1, false, {}});
  EXPECT_THROW(Domain::build(g), core::InputError);
}

// The ideal point count (integral of sqrt(det M)) against closed forms.
struct GradedInX final : core::MetricField {
  core::Metric2 at(const Vec2& p) const override {
    const double h = 0.01 * (1.0 + 4.0 * p.x());
    return core::Metric2::from_spacing(h, h, 0.0);
  }
};

TEST(IdealCount, MatchesClosedFormsWithAHoleAndAGradedMetric) {
  const Domain holed = Domain::build(square_with({circle("hole", {0.5, 0.5}, 0.2)}));
  const core::UniformMetricField uniform(core::Metric2::from_spacing(0.02, 0.02, 0.0));
  // (1 - pi 0.2^2) / 0.02^2; the hole is the sampled polygon, within 0.1% of the circle.
  EXPECT_NEAR(estimate_ideal_count(holed, uniform), (1.0 - std::numbers::pi * 0.04) / 4e-4, 0.005 * 2185.8);
  // h = 0.01 (1 + 4x) on the unit square: 1e4 * int_0^1 (1 + 4x)^-2 dx = 2000.
  const Domain square = Domain::build(square_with({}));
  EXPECT_NEAR(estimate_ideal_count(square, GradedInX()), 2000.0, 0.005 * 2000.0);
}

// The generator fuzz target's finding: a domain of size 1e-3 with a hole of radius 1e-6
// spent the whole budget of 400000 evaluations refining every boundary cell to the depth
// limit (60 s under ASan). It now needs a few thousand and still hits the closed form.
TEST(IdealCount, ATinyHoleDoesNotExhaustTheBudget) {
  Geometry g;
  g.curves.push_back(polyline("outer", {{0, 0}, {1e-3, 0}, {1.1e-3, 0.6e-3}, {0.2e-3, 1e-3}}, true));
  g.loops.push_back({{0, false, {}}});
  g.curves.push_back(circle("hole", {0.5e-3, 0.5e-3}, 1e-6));
  g.loops.push_back({{1, false, {}}});
  const Domain d = Domain::build(g);
  const core::UniformMetricField uniform(core::Metric2::from_spacing(3e-5, 3e-5, 0.0));
  long evaluations = 0;
  const double ideal = estimate_ideal_count(d, uniform, &evaluations);
  EXPECT_LT(evaluations, 100'000);
  EXPECT_NEAR(ideal, d.area() / 9e-10, 0.005 * d.area() / 9e-10);
}

// A metric whose integral is not finite is refused by name, not reported as a huge count.
TEST(PointBudget, ANonFiniteIntegralIsRefusedAsANonFiniteMetric) {
  EXPECT_NO_THROW(check_point_budget(100.0, 1000, "the domain"));
  try {
    check_point_budget(std::numeric_limits<double>::quiet_NaN(), 1000, "the domain");
    FAIL() << "a NaN integral was accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_point_budget(2000.0, 1000, "the domain"), core::InputError);
}

}  // namespace
}  // namespace mfp::generator
