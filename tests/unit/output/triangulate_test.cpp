// The triangulation of a cloud (VTU cells, Medit .mesh): the domain covered, holes empty,
// a crack's faces kept apart, every triangle counter-clockwise.
#include "mfp/io/triangulate.hpp"

#include "mfp/core/metric_field.hpp"
#include "mfp/generator/generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace mfp::io {
namespace {

using core::Vec2;

TEST(Triangulate, CoversTheDomainLeavesHolesEmptyAndKeepsACracksFacesApart) {
  generator::Geometry g;
  generator::Curve outer, hole, crack;
  outer.id = "outer";
  hole.id = "hole";
  crack.id = "crack";
  const std::vector<Vec2> p{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0.5}, {0, 0}};
  for (std::size_t i = 0; i + 1 < p.size(); ++i) outer.pieces.push_back(generator::NurbsCurve::line(p[i], p[i + 1]));
  hole.pieces.push_back(generator::NurbsCurve::circle({0.7, 0.3}, 0.15));
  crack.pieces.push_back(generator::NurbsCurve::line({0, 0.5}, {0.5, 0.5}));
  g.curves = {outer, hole, crack};
  g.loops = {{{0, false, {}}}, {{1, false, {}}}};
  g.cracks = {{2, false, {}}};
  const generator::GeneratedCloud c =
      generator::generate(generator::Domain::build(g), core::UniformMetricField(core::Metric2::isotropic(0.04)), {});
  const auto triangles = triangulate_cloud(c.cloud, c.boundary);
  ASSERT_GT(triangles.size(), c.cloud.size());
  double area = 0.0, polygon_hole = 0.0;
  int crossing_the_crack = 0;
  for (const auto& t : triangles) {
    const Vec2 &a = c.cloud.uv[t[0]], &b = c.cloud.uv[t[1]], &d = c.cloud.uv[t[2]];
    const double ta = 0.5 * ((b - a).x() * (d - a).y() - (b - a).y() * (d - a).x());
    EXPECT_GT(ta, 0.0);
    area += ta;
    const Vec2 centre = (a + b + d) / 3.0;
    EXPECT_GT((centre - Vec2(0.7, 0.3)).norm(), 0.14) << "a triangle inside the hole";
    // Below and above the crack line, within the crack's length.
    const bool below = std::min({a.y(), b.y(), d.y()})<0.5, above = std::max({a.y(), b.y(), d.y()})> 0.5;
    if (below && above && std::max({a.x(), b.x(), d.x()}) < 0.45) ++crossing_the_crack;
  }
  // The hole's discretised polygon: its nodes in order around the circle.
  std::vector<Vec2> ring;
  for (std::size_t i = 0; i < c.cloud.size(); ++i)
    if (c.cloud.kind[i] != core::NodeKind::Interior && std::abs((c.cloud.uv[i] - Vec2(0.7, 0.3)).norm() - 0.15) < 1e-9)
      ring.push_back(c.cloud.uv[i]);
  std::sort(ring.begin(), ring.end(),
            [](const Vec2& u, const Vec2& v) { return std::atan2(u.y() - 0.3, u.x() - 0.7) < std::atan2(v.y() - 0.3, v.x() - 0.7); });
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 &u = ring[i], &v = ring[(i + 1) % ring.size()];
    polygon_hole += 0.5 * (u.x() * v.y() - u.y() * v.x());
  }
  EXPECT_NEAR(area, 1.0 - polygon_hole, 1e-4);  // the crack's faces are 1e-4 metric units apart
  EXPECT_EQ(crossing_the_crack, 0);
}

// A square lattice of spacing h with metric h^-2: every point is within h / sqrt(2) of a
// node, 1 / sqrt(2) in metric units; without one interior node the gap is its neighbours'
// distance, 1; a lattice stretched by the metric measures the same.
TEST(Triangulate, TheCoveringRadiusIsTheLargestGapInMetricUnits) {
  auto lattice = [](double hx, double hy, int skip) {
    core::PointCloud c;
    std::vector<core::BoundarySegment> boundary;
    const int n = 10;
    auto id = [&](int i, int j) { return j * (n + 1) + i; };
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        if (id(i, j) == skip) continue;
        const bool edge = i == 0 || j == 0 || i == n || j == n;
        c.add(Vec2(i * hx, j * hy), core::Vec3(i * hx, j * hy, 0.0), edge ? core::NodeKind::Boundary : core::NodeKind::Interior,
              edge ? 0 : -1, Vec2::Zero(), core::Metric2::from_spacing(hx, hy, 0.0));
      }
    // The boundary loop (node ids shift by one after the skipped node, which is interior).
    auto node = [&](int i, int j) { return id(i, j) > skip && skip >= 0 ? id(i, j) - 1 : id(i, j); };
    std::vector<std::pair<int, int>> ring;
    for (int i = 0; i < n; ++i) ring.push_back({node(i, 0), node(i + 1, 0)});
    for (int j = 0; j < n; ++j) ring.push_back({node(n, j), node(n, j + 1)});
    for (int i = n; i > 0; --i) ring.push_back({node(i, n), node(i - 1, n)});
    for (int j = n; j > 0; --j) ring.push_back({node(0, j), node(0, j - 1)});
    for (const auto& [a, b] : ring) boundary.push_back({a, b, c.uv[a], c.uv[b]});
    return std::pair{c, boundary};
  };
  {
    const auto [c, b] = lattice(0.1, 0.1, -1);
    EXPECT_NEAR(covering_radius(c, b, triangulate_cloud(c, b)), std::sqrt(0.5), 1e-9);
  }
  {
    const auto [c, b] = lattice(0.1, 0.1, 5 * 11 + 5);
    EXPECT_NEAR(covering_radius(c, b, triangulate_cloud(c, b)), 1.0, 1e-9);
  }
  {
    const auto [c, b] = lattice(0.1, 0.001, -1);
    EXPECT_NEAR(covering_radius(c, b, triangulate_cloud(c, b)), std::sqrt(0.5), 1e-9);
  }
  EXPECT_TRUE(std::isnan(covering_radius(core::PointCloud{}, {}, {})));
}

}  // namespace
}  // namespace mfp::io
