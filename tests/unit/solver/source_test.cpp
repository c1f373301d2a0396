// The source at the nodes (solver/src/source.cpp): the hat-weighted mean over each interior
// node's metric disc, exact for cubic sources; discs inside the domain; sources the cloud does
// not resolve found and integrated adaptively.
#include "source.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace mfp::solver {
namespace {

using core::Metric2;
using core::NodeKind;
using core::Vec2;

// A lattice of spacing h on the unit square: boundary nodes on its sides (with the square's
// segments), interior nodes inside, every node with the isotropic metric of spacing h.
core::PointCloud lattice(int n) {
  core::PointCloud c;
  const double h = 1.0 / n;
  const Metric2 m = Metric2::isotropic(h);
  std::vector<std::vector<int>> id(n + 1, std::vector<int>(n + 1, -1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool boundary = i == 0 || j == 0 || i == n || j == n;
      id[i][j] = c.add(Vec2(i * h, j * h), core::Vec3(i * h, j * h, 0.0), boundary ? NodeKind::Boundary : NodeKind::Interior,
                       boundary ? 0 : -1, Vec2::Zero(), m);
    }
  c.curve_names = {"square"};
  for (int i = 0; i < n; ++i) {
    c.segments.push_back({id[i][0], id[i + 1][0]});
    c.segments.push_back({id[n][i], id[n][i + 1]});
    c.segments.push_back({id[i + 1][n], id[i][n]});
    c.segments.push_back({id[0][i + 1], id[0][i]});
  }
  return c;
}

// The point values of f on the cloud, and the sources node_sources makes of them.
struct Sampled {
  std::vector<double> point;
  detail::NodeSources s;
};
Sampled sample(const core::PointCloud& c, const ScalarFunction& f, SourceRule rule) {
  Sampled out;
  for (const Vec2& p : c.uv) out.point.push_back(f(p));
  const StencilBuilder stencils(c);
  out.s = detail::node_sources(c, stencils, f, out.point, rule);
  return out;
}

// The hat-weighted mean over a disc of radius R of a cubic: mean of d^2 is 0.15 R^2 per
// coordinate (E[r^2] = 0.3 for the weight (1 - r) r, E[cos^2] = 1/2), odd moments vanish.
double cubic(const Vec2& p) {
  const double x = p.x(), y = p.y();
  return 1.0 + 2.0 * x - y + 3.0 * x * x - x * y + 0.5 * y * y + x * x * x - 2.0 * x * x * y + y * y * y;
}
double cubic_mean(const Vec2& p, double R) {
  const double s = 0.15 * R * R, x = p.x(), y = p.y();
  return cubic(p) + 3.0 * s + 0.5 * s + 3.0 * x * s - 2.0 * y * s + 3.0 * y * s;
}

TEST(NodeSources, ACubicSourceIsMeanedExactlyAndNoDiscLeavesTheDomain) {
  const core::PointCloud c = lattice(16);
  // NaN outside the unit square: a sample there would make the node unresolved.
  const ScalarFunction f = [](const Vec2& p) {
    return p.x() < 0.0 || p.x() > 1.0 || p.y() < 0.0 || p.y() > 1.0 ? std::numeric_limits<double>::quiet_NaN() : cubic(p);
  };
  const auto [point, s] = sample(c, f, SourceRule::Mean);
  EXPECT_EQ(s.unresolved, 0u);
  const double h = 1.0 / 16;
  int far = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(s.defect[i], point[i]) << i;  // a resolved source: the defect keeps the point value
    if (c.kind[i] != NodeKind::Interior) {
      EXPECT_EQ(s.load[i], point[i]) << i;
      continue;
    }
    const Vec2& p = c.uv[i];
    const double wall = std::min({p.x(), p.y(), 1.0 - p.x(), 1.0 - p.y()});
    // A disc of one spacing, or 0.95 of the distance to the boundary next to it.
    const double R = std::min(h, 0.95 * wall);
    EXPECT_NEAR(s.load[i], cubic_mean(p, R), 1e-12) << i;
    far += wall > 1.5 * h;
  }
  EXPECT_GT(far, 100);
}

TEST(NodeSources, PointRuleKeepsResolvedPointValues) {
  const auto [point, s] = sample(lattice(8), cubic, SourceRule::Point);
  EXPECT_EQ(s.unresolved, 0u);
  EXPECT_EQ(s.load, point);
}

// A ridge of width 1e-3 across a cloud of spacing 1/20: the point values at nodes next to it
// are no values of the data at the cloud's scale. The nodes within a quarter spacing of it
// are found, and their load and defect are the disc means (against a dense midpoint rule); the
// far nodes keep theirs.
TEST(NodeSources, AnUnresolvedRidgeIsFoundAndIntegrated) {
  const core::PointCloud c = lattice(20);
  const double w = 1e-3;
  const ScalarFunction f = [w](const Vec2& p) { return std::exp(-std::pow((p.x() - 0.512) / w, 2)); };
  const auto [point, s] = sample(c, f, SourceRule::Mean);
  EXPECT_GT(s.unresolved, 0u);
  const double h = 1.0 / 20;
  int checked = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c.kind[i] != NodeKind::Interior) continue;
    const Vec2& p = c.uv[i];
    if (std::abs(p.x() - 0.512) > 1.2 * h) {
      EXPECT_NEAR(s.load[i], 0.0, 1e-12) << i;
      continue;
    }
    // Farther than a quarter spacing, the rings' twelve samples can all miss a ridge this thin
    // (docs/solver.md says so); nearer, they cannot.
    if (std::abs(p.x() - 0.512) > 0.25 * h) continue;
    const double R = std::min(h, 0.95 * std::min({p.x(), p.y(), 1.0 - p.x(), 1.0 - p.y()}));
    double sum = 0.0, weight = 0.0;
    constexpr int kR = 400, kT = 1440;
    for (int a = 0; a < kR; ++a)
      for (int b = 0; b < kT; ++b) {
        const double r = (a + 0.5) / kR, t = (b + 0.5) * 2.0 * std::numbers::pi / kT;
        const double wgt = (1.0 - r) * r;
        sum += wgt * f(p + R * r * Vec2(std::cos(t), std::sin(t)));
        weight += wgt;
      }
    const double reference = sum / weight;
    // The mean of a ridge of area about 1.8e-3 per unit length over a disc of radius 0.025.
    ASSERT_GT(reference, 1e-3) << i;
    EXPECT_NEAR(s.load[i], reference, 0.03 * reference) << i;
    EXPECT_EQ(s.defect[i], s.load[i]) << i;
    ++checked;
  }
  EXPECT_GE(checked, 19);
}

}  // namespace
}  // namespace mfp::solver
