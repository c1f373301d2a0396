// The dynamic quadtree against brute force on random, graded data (fixed seed).
#include "mfp/core/point_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace mfp::core {
namespace {

TEST(PointIndex, BoxQueriesMatchBruteForceUnderInsertAndRemove) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Box2 bounds;
  bounds.extend(Vec2(0, 0));
  bounds.extend(Vec2(1, 1));
  PointIndex index(bounds, 8);
  std::vector<Vec2> pts;
  std::vector<bool> alive;
  for (int round = 0; round < 20; ++round) {
    for (int k = 0; k < 500; ++k) {
      // Graded: clustered towards the origin.
      const Vec2 p(std::pow(u(rng), 3.0), std::pow(u(rng), 2.0));
      index.insert(static_cast<int>(pts.size()), p);
      pts.push_back(p);
      alive.push_back(true);
    }
    for (int k = 0; k < 150; ++k) {
      const int id = static_cast<int>(u(rng) * pts.size()) % static_cast<int>(pts.size());
      if (alive[id]) {
        index.remove(id, pts[id]);
        alive[id] = false;
      }
    }
    for (int q = 0; q < 50; ++q) {
      const Vec2 c(u(rng), u(rng));
      const Box2 box = Box2::around(c, 0.2 * u(rng), 0.01 * u(rng));
      std::vector<int> got, want;
      index.query_box(box, [&](int id, const Vec2&) { got.push_back(id); });
      for (std::size_t i = 0; i < pts.size(); ++i)
        if (alive[i] && box.contains(pts[i])) want.push_back(static_cast<int>(i));
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, want);
    }
  }
  EXPECT_EQ(index.size(), static_cast<std::size_t>(std::count(alive.begin(), alive.end(), true)));
}

}  // namespace
}  // namespace mfp::core
