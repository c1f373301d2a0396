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

}  // namespace
}  // namespace mfp::core
