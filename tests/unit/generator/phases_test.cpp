// Each phase of the generator keeps its invariant.
#include "phases.hpp"

#include "mfp/generator/boundary.hpp"
#include "support.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>
#include <string>

namespace mfp::generator {
namespace {

using detail::WorkCloud;
constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Offsetting, TableOneAngles) {
  EXPECT_EQ(detail::offset_angles(90 * kDeg).size(), 1u);
  EXPECT_NEAR(detail::offset_angles(180 * kDeg)[0], 90 * kDeg, 1e-15);
  const auto a = detail::offset_angles(270 * kDeg);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_NEAR(a[0], 90 * kDeg, 1e-15);
  EXPECT_NEAR(a[1], 180 * kDeg, 1e-15);
  const auto t = detail::offset_angles(360 * kDeg);  // a crack tip
  ASSERT_EQ(t.size(), 4u);
  EXPECT_NEAR(t[1], 135 * kDeg, 1e-15);
  EXPECT_NEAR(t[2], 225 * kDeg, 1e-15);
  EXPECT_NEAR(t[3], 270 * kDeg, 1e-15);
}

// The parallel pattern of insertion and deletion: looks in parallel, acts in order, and an
// exception from the looks is the first one in order (the one the sequential order would
// throw), after the acts of the chunks before it and none of its own chunk's.
TEST(LookThenAct, ActsInOrderAndThrowsTheFirstFailureInOrder) {
  constexpr std::size_t n = 3 * detail::kLookChunk + 100;
  std::vector<std::size_t> seen(n, 0), acted;
  detail::look_then_act(
      n, true, [&](std::size_t k, std::size_t slot) { seen[k] = slot + 1; }, [&](std::size_t k, std::size_t) { acted.push_back(k); });
  for (std::size_t k = 0; k < n; ++k) {
    ASSERT_EQ(seen[k], k % detail::kLookChunk + 1) << k;
    ASSERT_EQ(acted[k], k);
  }
  const std::size_t failing[] = {2 * detail::kLookChunk + 50, detail::kLookChunk + 7000, detail::kLookChunk + 123};
  acted.clear();
  try {
    detail::look_then_act(
        n, true,
        [&](std::size_t k, std::size_t) {
          for (std::size_t f : failing)
            if (k == f) throw std::runtime_error(std::to_string(k));
        },
        [&](std::size_t k, std::size_t) { acted.push_back(k); });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), std::to_string(detail::kLookChunk + 123));
  }
  EXPECT_EQ(acted.size(), detail::kLookChunk);
}

struct Fixture {
  Domain domain;
  std::unique_ptr<core::MetricField> field;
  BoundaryNodes boundary;
};

class Graded final : public core::MetricField {
 public:
  core::Metric2 at(const Vec2& p) const override { return core::Metric2::from_spacing(0.06, 0.01 + 0.1 * p.y(), 0.3 * p.x()); }
};

Fixture make_fixture() {
  Geometry g;
  Curve outer;
  outer.id = "outer";
  const std::vector<Vec2> pts{{0, 0}, {1, 0}, {1, 0.6}, {0.4, 1}, {0, 1}, {0, 0}};
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) outer.pieces.push_back(NurbsCurve::line(pts[i], pts[i + 1]));
  Curve hole;
  hole.id = "hole";
  hole.pieces.push_back(NurbsCurve::circle({0.5, 0.45}, 0.15));
  g.curves = {outer, hole};
  g.loops = {{{0, false, {}}}, {{1, false, {}}}};
  Fixture f{Domain::build(g), std::make_unique<Graded>(), {}};
  f.boundary = discretize_boundary(f.domain, *f.field);
  return f;
}

core::PointCloud as_cloud(const WorkCloud& w, const Fixture& f) { return w.extract(f.boundary.cloud); }

TEST(Phases, EachPhaseKeepsItsInvariant) {
  const Fixture f = make_fixture();
  WorkCloud w(f.boundary, *f.field, f.domain.bounds().inflated(0.01), 1'000'000);

  // Offsetting: every new node inside and at metric distance >= 0.5 from the boundary.
  const std::size_t created = detail::offset_boundary(w, f.boundary.loops, 3, 0.75);
  EXPECT_GT(created, 100u);
  core::PointCloud c = as_cloud(w, f);
  EXPECT_EQ(test::count_outside(c, f.domain), 0u);
  const core::SegmentIndex segs(f.boundary.segments);
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c.kind[i] == core::NodeKind::Interior) {
      ASSERT_GE(segs.metric_distance(c.uv[i], c.metric[i], 0.5), 0.5);
    }

  // Node deletion: no visible pair closer than the deletion distance.
  detail::delete_close_nodes(w, 0.5);
  c = as_cloud(w, f);
  EXPECT_EQ(test::count_close_pairs(c, f.boundary.segments, 0.5), 0u);

  // Node insertion adds nodes and keeps the spacing; the result fills the domain.
  std::size_t passes = 0;
  const std::size_t before = w.alive_interior();
  detail::insert_nodes(w, 0.75, 0.01, 100, passes);
  EXPECT_GE(w.alive_interior(), before);
  EXPECT_GE(passes, 1u);
  c = as_cloud(w, f);
  EXPECT_EQ(test::count_close_pairs(c, f.boundary.segments, 0.5), 0u);
  EXPECT_EQ(test::count_outside(c, f.domain), 0u);
  const QualityStats q0 = summarize_quality(c, measure_quality(c, f.boundary.segments, 1.25));

  // Smoothing: moves only improve alpha(1.25, p), keep every node inside and spaced.
  const std::size_t moves = detail::smooth_points(w, 1.25, 4, 0.5);
  EXPECT_GT(moves, 0u);
  c = as_cloud(w, f);
  EXPECT_EQ(test::count_close_pairs(c, f.boundary.segments, 0.5), 0u);
  EXPECT_EQ(test::count_outside(c, f.domain), 0u);
  const QualityStats q1 = summarize_quality(c, measure_quality(c, f.boundary.segments, 1.25));
  EXPECT_GT(q1.alpha_r, q0.alpha_r);
}

TEST(Phases, InsertionFillsAnEmptyDomainFromOneSeed) {
  const Fixture f = make_fixture();
  WorkCloud w(f.boundary, *f.field, f.domain.bounds().inflated(0.01), 1'000'000);
  w.add({0.2, 0.2}, f.field->at({0.2, 0.2}));
  std::size_t passes = 0;
  detail::insert_nodes(w, 0.75, 1e-9, 1000, passes);
  const core::PointCloud c = as_cloud(w, f);
  EXPECT_EQ(test::count_outside(c, f.domain), 0u);
  // Filled: the count is within 40% of the metric's ideal count.
  const double ideal = estimate_ideal_count(f.domain, *f.field);
  EXPECT_GT(static_cast<double>(w.alive_interior()), 0.6 * ideal);
  EXPECT_LT(static_cast<double>(w.alive_interior()), 1.4 * ideal);
}

// Separation: after the paper's insertion at 0.75, deletion at 0.85 and gap filling leave
// no visible pair closer than 0.85, smoothing with that limit keeps it, and a node taken
// out of the middle of the cloud is put back by gap filling where it stood.
TEST(Phases, SeparationDeletesClosePairsAndGapFillingRefillsTheHoles) {
  const Fixture f = make_fixture();
  WorkCloud w(f.boundary, *f.field, f.domain.bounds().inflated(0.01), 1'000'000);
  detail::offset_boundary(w, f.boundary.loops, 3, 0.75);
  detail::delete_close_nodes(w, 0.5);
  std::size_t passes = 0;
  detail::insert_nodes(w, 0.75, 0.0, 1000, passes);
  core::PointCloud c = as_cloud(w, f);
  ASSERT_GT(test::count_close_pairs(c, f.boundary.segments, 0.85), 0u);  // what separation is for
  const std::size_t deleted = detail::delete_close_nodes(w, 0.85);
  EXPECT_GT(deleted, 0u);
  const std::size_t filled = detail::fill_gaps(w, 0.85, 1000);
  EXPECT_GT(filled, 0u);
  c = as_cloud(w, f);
  EXPECT_EQ(test::count_close_pairs(c, f.boundary.segments, 0.85), 0u);
  EXPECT_EQ(test::count_outside(c, f.domain), 0u);
  detail::smooth_points(w, 1.25, 4, 0.85);
  c = as_cloud(w, f);
  EXPECT_EQ(test::count_close_pairs(c, f.boundary.segments, 0.85), 0u);
  EXPECT_EQ(test::count_outside(c, f.domain), 0u);

  // The gaps smoothing opened are filled (as generate() does); then a hole: the interior
  // node nearest to (0.85, 0.2), taken out, comes back within a third of a spacing of
  // where it stood, and nothing else is added.
  detail::fill_gaps(w, 0.85, 1000);
  ASSERT_EQ(detail::fill_gaps(w, 0.85, 1000), 0u);
  int victim = -1;
  double best = 1e9;
  for (int id = static_cast<int>(w.boundary_count()); id < static_cast<int>(w.size()); ++id)
    if (w.alive(id) && (w.pos(id) - Vec2(0.85, 0.2)).norm() < best) {
      best = (w.pos(id) - Vec2(0.85, 0.2)).norm();
      victim = id;
    }
  ASSERT_GE(victim, 0);
  const Vec2 where = w.pos(victim);
  const core::Metric2 m = w.metric(victim);
  w.remove(victim);
  EXPECT_EQ(detail::fill_gaps(w, 0.85, 1000), 1u);
  double back = 1e9;
  for (int id = static_cast<int>(w.boundary_count()); id < static_cast<int>(w.size()); ++id)
    if (w.alive(id)) back = std::min(back, m.distance(where, w.pos(id)));
  EXPECT_LT(back, 0.34);
}

// The whole generator: separation 0.85 keeps every pair with an interior node at >= 0.85
// (closest_pair); separation 0, the paper's steps and the default, leaves pairs closer.
TEST(Phases, TheSeparationHoldsInTheFinishedCloud) {
  const Fixture f = make_fixture();
  GeneratorOptions o;
  o.separation = 0.85;
  const GeneratedCloud with = generate(f.domain, *f.field, o);
  EXPECT_GE(with.summary.final_pass().quality.closest_pair, 0.85);
  EXPECT_GT(with.summary.final_pass().gap_filled, 0u);
  const GeneratedCloud without = generate(f.domain, *f.field, GeneratorOptions{});
  EXPECT_LT(without.summary.final_pass().quality.closest_pair, 0.85);
  EXPECT_EQ(without.summary.final_pass().gap_filled, 0u);
  o.separation = 0.7;
  EXPECT_NE(o.validate().find("separation"), std::string::npos);
}

}  // namespace
}  // namespace mfp::generator
