// r-connectivity and alpha on lattices with known answers.
#include "mfp/generator/connectivity.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mfp::generator {
namespace {

core::PointCloud lattice(bool hexagonal, double h, int n) {
  core::PointCloud c;
  const core::Metric2 m = core::Metric2::isotropic(h);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + (hexagonal && j % 2 ? 0.5 : 0.0)) * h;
      const double y = j * h * (hexagonal ? std::sqrt(3.0) / 2.0 : 1.0);
      c.add({x, y}, {x, y, 0}, core::NodeKind::Interior, -1, {0, 0}, m);
    }
  return c;
}

TEST(Connectivity, SquareLatticeHasFourPerfectNeighbours) {
  const core::PointCloud c = lattice(false, 0.1, 12);
  const NodeQuality q = measure_quality(c, {}, 1.1);
  const std::size_t centre = 6 * 12 + 6;
  EXPECT_EQ(q.nc[centre], 4);
  EXPECT_NEAR(q.alpha[centre], 1.0, 1e-12);
  EXPECT_EQ(q.nc[0], 2);  // a corner of the lattice
}

TEST(Connectivity, HexagonalLatticeHasSix) {
  const core::PointCloud c = lattice(true, 0.1, 12);
  const NodeQuality q = measure_quality(c, {}, 1.1);
  EXPECT_EQ(q.nc[6 * 12 + 6], 6);
  const QualityStats s = summarize_quality(c, q);
  EXPECT_EQ(s.interior, 144u);
  EXPECT_GT(s.fraction_nc_2_6, 0.99);
}

// Separation: on a square lattice in its own metric every node's nearest neighbour is at 1;
// moving one node 0.3 spacings towards its right neighbour makes that pair the closest, at
// 0.7, and leaves the mean and the 1st percentile of the other nodes as they were.
TEST(Connectivity, SeparationIsThePairDistanceToTheNearestNode) {
  core::PointCloud c = lattice(false, 0.1, 12);
  NodeQuality q = measure_quality(c, {}, 1.1);
  const std::size_t centre = 6 * 12 + 6;
  EXPECT_NEAR(q.nearest[centre], 1.0, 1e-12);
  QualityStats s = summarize_quality(c, q);
  EXPECT_NEAR(s.closest_pair, 1.0, 1e-12);
  EXPECT_NEAR(s.nearest_mean, 1.0, 1e-12);
  EXPECT_NEAR(s.nearest_p01, 1.0, 1e-12);
  c.uv[centre].x() += 0.03;
  q = measure_quality(c, {}, 1.1);
  s = summarize_quality(c, q);
  EXPECT_NEAR(q.nearest[centre], 0.7, 1e-12);
  EXPECT_NEAR(q.nearest[centre + 1], 0.7, 1e-12);
  EXPECT_NEAR(s.closest_pair, 0.7, 1e-12);
  EXPECT_NEAR(s.nearest_mean, (142.0 + 2 * 0.7) / 144.0, 1e-12);
  EXPECT_NEAR(s.nearest_p01, 0.7, 1e-12);  // rank 1 of 144 sorted values: the second 0.7
}

TEST(Connectivity, AlphaIsTheGeometricMeanOfMinLOneOverL) {
  EXPECT_DOUBLE_EQ(alpha_from_lengths({}), 0.01);
  EXPECT_NEAR(alpha_from_lengths({1.0, 0.5, 2.0}), std::cbrt(0.25), 1e-15);
  EXPECT_NEAR(alpha_from_lengths({0.8}), 0.8, 1e-15);
}

TEST(Connectivity, StretchedLatticeIsPerfectInItsOwnMetric) {
  core::PointCloud c;
  const core::Metric2 m = core::Metric2::from_spacing(0.2, 0.01, 0.0);
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) c.add({0.2 * i, 0.01 * j}, {0.2 * i, 0.01 * j, 0}, core::NodeKind::Interior, -1, {0, 0}, m);
  const NodeQuality q = measure_quality(c, {}, 1.1);
  EXPECT_EQ(q.nc[55], 4);
  EXPECT_NEAR(q.alpha[55], 1.0, 1e-12);
}

}  // namespace
}  // namespace mfp::generator
