#include "mfp/core/allocator.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

// After tune_allocator_for_large_clouds, an array of 20 MB (a 1e6-node cloud's metrics) comes
// from the heap, not from a mapping of its own: the bytes held in mappings do not grow.
TEST(Allocator, ACloudSizedArrayComesFromTheHeapOnceTuned) {
  if (mfp::core::kSanitizerAllocator) GTEST_SKIP() << "AddressSanitizer replaces the C library's allocator";
#if defined(__GLIBC__)
  ASSERT_TRUE(mfp::core::tune_allocator_for_large_clouds());
  const std::size_t mapped_before = mallinfo2().hblkhd;
  constexpr std::size_t kBytes = 20u << 20;
  auto* block = static_cast<char*>(std::malloc(kBytes));
  ASSERT_NE(block, nullptr);
  std::memset(block, 1, kBytes);
  const std::size_t mapped_after = mallinfo2().hblkhd;
  EXPECT_EQ(block[kBytes - 1], 1);  // the block is used after the count: it was allocated
  std::free(block);
  EXPECT_LT(mapped_after, mapped_before + kBytes);
#else
  GTEST_SKIP() << "the allocator settings are glibc's";
#endif
}

// summary.json's huge_pages reads GLIBC_TUNABLES as glibc does: the last setting of
// glibc.malloc.hugetlb counts, 1 and 2 ask for huge pages, 0 does not.
TEST(Allocator, HugePagesAreRequestedAsGlibcReadsTheTunable) {
  if (mfp::core::kSanitizerAllocator) GTEST_SKIP() << "AddressSanitizer replaces the C library's allocator";
#if defined(__GLIBC__) && defined(__linux__)
  const char* before = std::getenv("GLIBC_TUNABLES");
  const std::string saved = before != nullptr ? before : "";
  const std::pair<const char*, bool> cases[] = {{"glibc.malloc.hugetlb=1", true},
                                                {"glibc.malloc.hugetlb=0", false},
                                                {"glibc.malloc.trim_threshold=4096:glibc.malloc.hugetlb=2", true},
                                                {"glibc.malloc.hugetlb=1:glibc.malloc.hugetlb=0", false},
                                                {"glibc.malloc.trim_threshold=4096", false},
                                                {"glibc.malloc.hugetlb=", false}};
  for (const auto& [value, expected] : cases) {
    ASSERT_EQ(setenv("GLIBC_TUNABLES", value, 1), 0);
    EXPECT_EQ(mfp::core::huge_pages_requested(), expected) << value;
  }
  ASSERT_EQ(unsetenv("GLIBC_TUNABLES"), 0);
  EXPECT_FALSE(mfp::core::huge_pages_requested());
  if (before != nullptr) setenv("GLIBC_TUNABLES", saved.c_str(), 1);
#else
  GTEST_SKIP() << "the tunable is glibc's";
#endif
}
