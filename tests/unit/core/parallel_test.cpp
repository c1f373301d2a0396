// core::parallel_for: every item runs, and the exception that comes out is the one of the
// smallest item that threw, as in order.
#include "mfp/core/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

namespace mfp::core {
namespace {

TEST(ParallelFor, RethrowsTheSmallestItemsExceptionAfterRunningEveryItem) {
  for (const bool parallel : {false, true}) {
    std::vector<char> ran(10000, 0);
    try {
      // Items 9001, 4000 and 7777 throw; in parallel the later ones may throw first.
      parallel_for(0, ran.size(), parallel, [&](std::size_t k) {
        ran[k] = 1;
        if (k == 9001 || k == 4000 || k == 7777) throw std::runtime_error("item " + std::to_string(k));
      });
      ADD_FAILURE() << "no exception, parallel " << parallel;
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "item 4000") << "parallel " << parallel;
    }
    std::size_t count = 0;
    for (const char r : ran) count += static_cast<std::size_t>(r);
    EXPECT_EQ(count, ran.size()) << "parallel " << parallel;
  }
}

TEST(ParallelFor, RunsAnEmptyRangeAndASubrange) {
  std::atomic<int> sum{0};
  parallel_for(5, 5, true, [&](std::size_t) { ++sum; });
  EXPECT_EQ(sum.load(), 0);
  parallel_for(10, 110, true, [&](std::size_t k) { sum += static_cast<int>(k); });
  EXPECT_EQ(sum.load(), (10 + 109) * 100 / 2);
}

}  // namespace
}  // namespace mfp::core
