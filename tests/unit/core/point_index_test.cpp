// The dynamic quadtree against brute force on random, graded data (fixed seed).
#include "mfp/core/point_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace mfp::core {
namespace {

Box2 unit_square() {
  Box2 bounds;
  bounds.extend(Vec2(0, 0));
  bounds.extend(Vec2(1, 1));
  return bounds;
}

// n random points graded along one axis (squared coordinate), inserted with ids 0..n-1.
std::vector<Vec2> insert_graded(PointIndex& index, std::mt19937& rng, int n, bool graded_in_x) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> pts;
  for (int k = 0; k < n; ++k) {
    const double a = u(rng), b = u(rng);
    pts.push_back(graded_in_x ? Vec2(std::pow(a, 2.0), b) : Vec2(a, std::pow(b, 2.0)));
    index.insert(k, pts.back());
  }
  return pts;
}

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

// The ellipse query visits exactly the points inside the ellipse, also for anisotropy 1e4
// at any angle, and in the order of the box query over its bounding box.
TEST(PointIndex, EllipseQueriesMatchBruteForceAndTheBoxOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PointIndex index(unit_square(), 12);
  const std::vector<Vec2> pts = insert_graded(index, rng, 20000, false);
  for (int q = 0; q < 200; ++q) {
    const Vec2 c(u(rng), u(rng));
    const double h2 = 1e-4 + 0.01 * u(rng), ratio = std::pow(10.0, 4.0 * u(rng));
    const Metric2 m = Metric2::from_spacing(std::min(ratio * h2, 0.8), h2, 3.14159 * u(rng));
    const double r = 0.5 + 2.0 * u(rng);
    std::vector<int> got, want, boxed;
    index.query_ellipse(c, m, r, [&](int id, const Vec2&) { got.push_back(id); });
    const Vec2 half = m.ellipse_half_widths(r);
    index.query_box(Box2::around(c, half.x(), half.y()), [&](int id, const Vec2& p) {
      if (m.length_squared(p - c) <= r * r) boxed.push_back(id);
    });
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (m.length_squared(pts[i] - c) <= r * r) want.push_back(static_cast<int>(i));
    ASSERT_EQ(got, boxed) << "query " << q;
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, want) << "query " << q;
  }
  // Early stop.
  int seen = 0;
  EXPECT_FALSE(
      index.query_ellipse_until(Vec2(0.5, 0.5), Metric2::from_spacing(0.1, 0.1, 0.0), 1.0, [&](int, const Vec2&) { return ++seen < 3; }));
  EXPECT_EQ(seen, 3);
}

// min_over_box is the exact least value of the form over the box (the ellipse query prunes
// cells with it): never above a sampled point of the box, and within the sampling's error of
// the smallest sample, for centres inside, beside and diagonal to boxes, stretched up to 1e4.
TEST(PointIndex, TheLeastValueOverABoxIsThatOfItsClosestPoint) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int q = 0; q < 300; ++q) {
    const Metric2 m = Metric2::from_spacing(std::pow(10.0, 2.0 * u(rng)), std::pow(10.0, -2.0 * u(rng)), 3.14159 * u(rng));
    const Vec2 lo(u(rng) - 0.5, u(rng) - 0.5);
    Box2 box;
    box.extend(lo);
    box.extend(lo + Vec2(0.05 + u(rng), 0.05 + u(rng)));
    const Vec2 c(3.0 * u(rng) - 1.5, 3.0 * u(rng) - 1.5);
    const double v = PointIndex::min_over_box(m, c, box);
    const int n = 400;
    double sampled = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        const Vec2 p(box.lo.x() + box.size().x() * i / n, box.lo.y() + box.size().y() * j / n);
        sampled = std::min(sampled, m.length_squared(p - c));
      }
    }
    ASSERT_LE(v, sampled * (1.0 + 1e-12)) << "query " << q;
    // The grid misses the minimiser by at most half a cell in each direction.
    const Vec2 cell(box.size().x() / n, box.size().y() / n);
    const double slack = 2.0 * std::sqrt(std::max(sampled, 0.0)) * m.length(cell) + m.length_squared(cell);
    ASSERT_GE(v, sampled - slack) << "query " << q;
    if (box.contains(c)) {
      EXPECT_EQ(v, 0.0);
    }
  }
}

// changed_since is what lets smoothing skip a node's test: a box it calls unchanged since a
// version returns the same points in the same order as then; a box holding a point that
// moved since is changed; and most small boxes away from the moves stay unchanged.
TEST(PointIndex, ABoxUnchangedSinceAVersionQueriesAsItDidThen) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PointIndex index(unit_square(), 8);
  std::vector<Vec2> pts = insert_graded(index, rng, 20000, true);
  auto ordered = [&](const Box2& box) {
    std::vector<int> ids;
    index.query_box(box, [&](int id, const Vec2&) { ids.push_back(id); });
    return ids;
  };
  std::vector<Box2> boxes;
  std::vector<std::vector<int>> before;
  for (int q = 0; q < 400; ++q) {
    boxes.push_back(Box2::around(Vec2(u(rng), u(rng)), 0.02 * u(rng), 0.02 * u(rng)));
    before.push_back(ordered(boxes.back()));
  }
  const std::uint64_t v = index.version();
  EXPECT_FALSE(index.changed_since(boxes[0], v));
  // Moves of a few points by a small step: some leave their leaf, some split a leaf.
  std::vector<Vec2> touched;
  for (int k = 0; k < 60; ++k) {
    const int id = static_cast<int>(u(rng) * 20000.0) % 20000;
    touched.push_back(pts[id]);
    index.remove(id, pts[id]);
    pts[id] += Vec2(0.01 * (u(rng) - 0.5), 0.01 * (u(rng) - 0.5));
    index.insert(id, pts[id]);
    touched.push_back(pts[id]);
  }
  EXPECT_GT(index.version(), v);
  int unchanged = 0;
  for (std::size_t q = 0; q < boxes.size(); ++q) {
    const bool holds_a_move = std::any_of(touched.begin(), touched.end(), [&](const Vec2& p) { return boxes[q].contains(p); });
    if (holds_a_move) {
      EXPECT_TRUE(index.changed_since(boxes[q], v)) << "box " << q;
    }
    if (!index.changed_since(boxes[q], v)) {
      ++unchanged;
      EXPECT_EQ(ordered(boxes[q]), before[q]) << "box " << q;
    }
  }
  EXPECT_GT(unchanged, 200);
}

// The bulk build is the index that insertions in id order make: every box query visits the
// same ids in the same order, and changed_since answers alike for every version, also after
// the same removals and insertions on both (graded points with duplicates, which push
// leaves to the depth limit, on any thread count: the test runs with the suite's threads).
TEST(PointIndex, ABulkBuildIsTheIndexThatInsertionsInIdOrderMake) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PointIndex one_by_one(unit_square(), 8);
  std::vector<Vec2> pts = insert_graded(one_by_one, rng, 30000, true);
  for (int k = 0; k < 40; ++k) {  // a cluster of one point repeated past the bucket size
    pts.push_back(Vec2(0.25, 0.75));
    one_by_one.insert(static_cast<int>(pts.size()) - 1, pts.back());
  }
  PointIndex bulk(unit_square(), pts, 8);
  ASSERT_EQ(bulk.size(), one_by_one.size());
  ASSERT_EQ(bulk.version(), one_by_one.version());
  auto ordered = [](const PointIndex& index, const Box2& box) {
    std::vector<int> ids;
    index.query_box(box, [&](int id, const Vec2&) { ids.push_back(id); });
    return ids;
  };
  auto compare = [&](const char* when) {
    for (int q = 0; q < 300; ++q) {
      const Box2 box = Box2::around(Vec2(u(rng), u(rng)), 0.05 * u(rng), 0.05 * u(rng));
      ASSERT_EQ(ordered(bulk, box), ordered(one_by_one, box)) << when << ", box " << q;
      const auto v = static_cast<std::uint64_t>(u(rng) * static_cast<double>(bulk.version()));
      ASSERT_EQ(bulk.changed_since(box, v), one_by_one.changed_since(box, v)) << when << ", box " << q << ", version " << v;
    }
    const Box2 cluster = Box2::around(Vec2(0.25, 0.75), 1e-12, 1e-12);
    ASSERT_EQ(ordered(bulk, cluster), ordered(one_by_one, cluster)) << when;
  };
  compare("built");
  for (int k = 0; k < 200; ++k) {
    const int id = static_cast<int>(u(rng) * 30000.0) % 30000;
    bulk.remove(id, pts[id]);
    one_by_one.remove(id, pts[id]);
    pts[id] += Vec2(0.01 * (u(rng) - 0.5), 0.01 * (u(rng) - 0.5));
    bulk.insert(id, pts[id]);
    one_by_one.insert(id, pts[id]);
  }
  compare("after moves");
  PointIndex empty(unit_square(), std::vector<Vec2>{}, 8);
  EXPECT_EQ(empty.size(), 0u);
  EXPECT_TRUE(ordered(empty, unit_square()).empty());
}

}  // namespace
}  // namespace mfp::core
