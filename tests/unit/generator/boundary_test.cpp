// Control points and boundary segments: numbering, metric lengths, crack sides.
#include "mfp/generator/boundary.hpp"

#include "support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mfp::generator {
namespace {

class GradedField final : public core::MetricField {
 public:
  core::Metric2 at(const Vec2& p) const override { return core::Metric2::isotropic(0.01 + 0.1 * p.x() * p.x()); }
};

Domain plate_with_crack() {
  Geometry g;
  Curve outer;
  outer.id = "outer";
  const std::vector<Vec2> pts{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0.5}, {0, 0}};
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) outer.pieces.push_back(NurbsCurve::line(pts[i], pts[i + 1]));
  Curve crack;
  crack.id = "crack";
  crack.pieces.push_back(NurbsCurve::line({0, 0.5}, {0.5, 0.5}));
  Curve hole;
  hole.id = "hole";
  hole.pieces.push_back(NurbsCurve::circle({0.7, 0.25}, 0.1));
  g.curves = {outer, crack, hole};
  g.loops = {{{0, false, {}}}, {{2, false, {}}}};
  g.cracks = {{1, false, {}}};
  return Domain::build(g);
}

// A digitised outline's vertices are geometry, not nodes: a circle given by 20000 vertices
// gets the nodes its metric asks for (its length over h), one control point, and the nodes
// lie on the polyline.
TEST(Boundary, ADigitisedOutlineGetsTheNodesOfItsMetricNotOneNodePerVertex) {
  std::vector<Vec2> pts;
  const int vertices = 20000;
  for (int k = 0; k < vertices; ++k)
    pts.emplace_back(0.5 + 0.4 * std::cos(2 * std::numbers::pi * k / vertices), 0.5 + 0.4 * std::sin(2 * std::numbers::pi * k / vertices));
  pts.push_back(pts.front());
  Geometry g;
  Curve outline;
  outline.id = "outline";
  outline.pieces = polyline_pieces(pts, true);
  g.curves = {outline};
  g.loops = {{{0, false, {}}}};
  const Domain d = Domain::build(g);
  const double h = 0.01;
  const BoundaryNodes b = discretize_boundary(d, core::UniformMetricField(core::Metric2::isotropic(h)));
  const double expected = 2 * std::numbers::pi * 0.4 / h;  // about 251
  EXPECT_NEAR(static_cast<double>(b.cloud.size()), expected, 2.0);
  std::size_t control = 0;
  for (std::size_t i = 0; i < b.cloud.size(); ++i) {
    control += b.cloud.kind[i] == core::NodeKind::Control;
    EXPECT_NEAR((b.cloud.uv[i] - Vec2(0.5, 0.5)).norm(), 0.4, 1e-5);  // on the polygon (sagitta 2e-9)
  }
  EXPECT_EQ(control, 1u);
}

// A spacing refined far below the curve's sampling at one end, h = 0.05 x + 1e-5 on the
// unit segment (as next to an adapted corner: 1e-5 at the end, 0.05 at the other): the cuts
// follow the exact metric length, 20 ln(1 + 0.05 x / 1e-5), both over the whole segment
// (170.3) and over its first 1e-3, which a sampling of the whole segment straddles (35.8).
TEST(Boundary, ASpacingRefinedFarBelowTheSamplingAtACurvesEndGetsItsNodes) {
  class CornerField final : public core::MetricField {
   public:
    core::Metric2 at(const Vec2& p) const override { return core::Metric2::isotropic(0.05 * std::abs(p.x()) + 1e-5); }
  };
  const CornerField field;
  const NurbsCurve line = NurbsCurve::line({0, 0}, {1, 0});
  const std::vector<double> t = cut_by_metric_length(line, field, 1, {}, "line", 100000);
  const auto length_to = [](double x) { return 20.0 * std::log(1.0 + 0.05 * x / 1e-5); };
  EXPECT_NEAR(static_cast<double>(t.size() + 1), length_to(1.0), 1.0);
  const auto near_end = std::count_if(t.begin(), t.end(), [&](double ti) { return line.point(ti).x() < 1e-3; });
  EXPECT_NEAR(static_cast<double>(near_end), length_to(1e-3), 1.5);
  // No segment is much longer than one metric unit (inside a kept sub-interval the nodes are
  // spaced linearly in the parameter: up to 1.31 next to the end, where 1/h doubles over one).
  std::vector<double> cuts{0.0};
  cuts.insert(cuts.end(), t.begin(), t.end());
  cuts.push_back(1.0);
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double length = length_to(line.point(cuts[k + 1]).x()) - length_to(line.point(cuts[k]).x());
    EXPECT_GT(length, 0.7) << "segment " << k;
    EXPECT_LT(length, 1.4) << "segment " << k;
  }
}

// A metric whose length is not finite on part of a curve is refused at once (the bisection
// of the length table does not chase it).
TEST(Boundary, AMetricLengthThatIsNotFiniteIsRefusedWithoutBisectingForever) {
  class HalfInfinite final : public core::MetricField {
   public:
    core::Metric2 at(const Vec2& p) const override {
      const double h = p.x() < 0.5 ? 0.0 : 0.01;  // an infinite length along x
      return core::Metric2(1.0 / (h * h), 0.0, 1e4);
    }
  };
  const HalfInfinite field;
  EXPECT_THROW(cut_by_metric_length(NurbsCurve::line({0, 0}, {1, 0}), field, 1, {}, "line", 100000), core::InputError);
}

TEST(Boundary, ControlPointsComeFirstAndSegmentsHaveEqualMetricLength) {
  const Domain d = plate_with_crack();
  const GradedField field;
  const BoundaryNodes b = discretize_boundary(d, field);
  bool seen_boundary = false;
  for (auto k : b.cloud.kind) {
    if (k == core::NodeKind::Boundary) seen_boundary = true;
    if (seen_boundary) {
      EXPECT_NE(k, core::NodeKind::Control);
    }
  }
  // 5 polyline corners + crack tip + circle start.
  EXPECT_EQ(b.cloud.count(core::NodeKind::Control), 7u);
  EXPECT_LT(test::worst_segment_deviation(d, field), 0.02);
  // Segment metric lengths are ~1: the node count of each piece is its rounded length.
  for (const auto& cut : b.cuts) {
    const auto& curve = d.geometry().curves[cut.curve].pieces[cut.piece];
    const double total = metric_length(curve, field, curve.t_min(), curve.t_max(), 2000);
    const double segments = static_cast<double>(cut.t.size() - 1);
    EXPECT_LE(std::abs(total - segments), std::max(0.5 + 1e-6, 0.02 * total)) << d.geometry().curves[cut.curve].id;
  }
}

TEST(Boundary, CrackIsSeenFromBothSides) {
  const Domain d = plate_with_crack();
  const core::UniformMetricField field(core::Metric2::isotropic(0.05));
  const BoundaryNodes b = discretize_boundary(d, field);
  int above = 0, below = 0, on = 0;
  const int crack_curve = 1;
  for (std::size_t i = 0; i < b.cloud.size(); ++i) {
    if (b.cloud.curve[i] != crack_curve) continue;
    const double y = b.cloud.uv[i].y();
    if (y > 0.5) ++above;
    else if (y < 0.5) ++below;
    else ++on;
    if (b.cloud.kind[i] == core::NodeKind::Boundary) {
      EXPECT_NEAR(std::abs(y - 0.5), 1e-4 * 0.05, 1e-12);
      // The normal points out of the domain, into the crack.
      EXPECT_NEAR(b.cloud.normal[i].y(), y > 0.5 ? -1.0 : 1.0, 1e-12);
    }
  }
  EXPECT_EQ(above, below);
  EXPECT_EQ(above, 9);  // 10 segments on each side
  EXPECT_EQ(on, 1);     // the tip (the mouth belongs to the outer curve)
  // The crack is part of the outer loop: one loop for the outer boundary, one for the hole.
  EXPECT_EQ(b.loops.size(), 2u);
  // Boundary segments form closed loops: every node has one successor.
  EXPECT_EQ(b.segments.size(), b.loops[0].size() + b.loops[1].size());
}

TEST(Boundary, NormalsAreOutwardUnitVectors) {
  const Domain d = plate_with_crack();
  const core::UniformMetricField field(core::Metric2::isotropic(0.05));
  const BoundaryNodes b = discretize_boundary(d, field);
  for (std::size_t i = 0; i < b.cloud.size(); ++i) {
    EXPECT_NEAR(b.cloud.normal[i].norm(), 1.0, 1e-12);
    // A small step along the normal leaves the domain, one against it enters.
    const Vec2 p = b.cloud.uv[i];
    const Vec2 n = b.cloud.normal[i];
    if (b.cloud.curve[i] == 1) continue;  // crack faces: both sides are inside
    EXPECT_FALSE(d.contains(p + 1e-3 * n)) << i;
    EXPECT_TRUE(d.contains(p - 1e-3 * n)) << i;
  }
}

}  // namespace
}  // namespace mfp::generator
