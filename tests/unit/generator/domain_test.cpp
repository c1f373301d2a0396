// Domain validation and orientation.
#include "mfp/generator/geometry/geometry.hpp"

#include <gtest/gtest.h>

#include <numbers>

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
  EXPECT_THROW(Domain::build(square_with({circle("a", {0.5, 0.5}, 0.3), circle("b", {0.5, 0.5}, 0.1)})),
               core::InputError);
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

}  // namespace
}  // namespace mfp::generator
