// The adaptive loop's test for a broken solve (docs/adapt.md, "Broken levels").
#include "mfp/adapt/loop.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace mfp::adapt {
namespace {

TEST(BrokenSolve, IsAnEstimateAboveTenTimesTheSolutionsRange) {
  const std::vector<double> uh{-1.0, 0.5, 1.0};  // range 2
  EXPECT_FALSE(solve_broke_down(uh, {0.1, -0.2, 0.3}));
  EXPECT_FALSE(solve_broke_down(uh, {0.0, -20.0, 0.0}));  // exactly ten times: not above
  EXPECT_TRUE(solve_broke_down(uh, {0.0, -20.1, 0.0}));
  EXPECT_TRUE(solve_broke_down(uh, {3.4e4, 0.0, 0.0}));
  // A constant solution: any nonzero estimate exceeds ten times its range (zero).
  EXPECT_TRUE(solve_broke_down({2.0, 2.0}, {1e-12, 0.0}));
  EXPECT_FALSE(solve_broke_down({2.0, 2.0}, {0.0, 0.0}));
  EXPECT_FALSE(solve_broke_down({}, {}));
}

}  // namespace
}  // namespace mfp::adapt
