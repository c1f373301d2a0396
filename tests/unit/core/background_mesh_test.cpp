// The nearest-node background field (Eq. 6) against brute force.
#include "mfp/core/metric_field.hpp"

#include <gtest/gtest.h>

#include <random>

namespace mfp::core {
namespace {

TEST(BackgroundMesh, NearestNodeMatchesBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> pts;
  std::vector<Metric2> ms;
  for (int k = 0; k < 2000; ++k) {
    pts.emplace_back(u(rng) * u(rng), u(rng));
    ms.push_back(Metric2::isotropic(0.01 + u(rng)));
  }
  const BackgroundMesh mesh(pts, ms);
  for (int q = 0; q < 5000; ++q) {
    const Vec2 p(1.2 * u(rng) - 0.1, 1.2 * u(rng) - 0.1);
    double best = INFINITY;
    for (const auto& x : pts) best = std::min(best, (x - p).squaredNorm());
    const std::size_t got = mesh.nearest(p);
    ASSERT_DOUBLE_EQ((pts[got] - p).squaredNorm(), best);
    ASSERT_EQ(mesh.at(p), ms[got]);
  }
}

// The 3D field of a surface level's next metrics: at a node its own tensor (the nearest
// weighs 16 times the others at equal distance, and the rest are far), halfway between two
// nodes the log-Euclidean mean, which for commuting tensors is their geometric mean.
TEST(SmoothBackgroundMesh3, ReproducesItsNodesAndInterpolatesLogarithmically) {
  std::vector<Vec3> pts{Vec3(0, 0, 0), Vec3(1, 0, 0)};
  std::vector<Matrix3> ms{Matrix3(Eigen::Vector3d(100.0, 1.0, 4.0).asDiagonal()), Matrix3(Eigen::Vector3d(1.0, 100.0, 4.0).asDiagonal())};
  const SmoothBackgroundMesh3 field(pts, ms, 2);
  const Matrix3 mid = field.at(Vec3(0.5, 0, 0));
  EXPECT_NEAR(mid(0, 0), 10.0, 1e-9);
  EXPECT_NEAR(mid(1, 1), 10.0, 1e-9);
  EXPECT_NEAR(mid(2, 2), 4.0, 1e-9);
  EXPECT_NEAR(mid(0, 1), 0.0, 1e-12);
  // Near node 0: dominated by its tensor (weights 1 / (d^2 + d1^2 / 16)).
  const Matrix3 near = field.at(Vec3(1e-4, 0, 0));
  EXPECT_NEAR(near(0, 0), 100.0, 1e-3);
  EXPECT_NEAR(near(1, 1), 1.0, 1e-4);
  // Rotated tensors: the result stays symmetric positive definite.
  ms[1] << 50.5, 49.5, 0, 49.5, 50.5, 0, 0, 0, 4;
  const SmoothBackgroundMesh3 turned(pts, ms, 2);
  const Matrix3 m = turned.at(Vec3(0.3, 0.2, 0.1));
  EXPECT_TRUE(why_not_spd3(m).empty()) << m;
}

}  // namespace
}  // namespace mfp::core
