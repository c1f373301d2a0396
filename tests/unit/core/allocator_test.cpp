#include "mfp/core/allocator.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

// AddressSanitizer brings its own allocator, which takes no glibc settings.
#if defined(__SANITIZE_ADDRESS__)
#define MFP_OWN_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MFP_OWN_ALLOCATOR 1
#endif
#endif

// After tune_allocator_for_large_clouds, an array of 20 MB (a 1e6-node cloud's metrics) comes
// from the heap, not from a mapping of its own: the bytes held in mappings do not grow.
TEST(Allocator, ACloudSizedArrayComesFromTheHeapOnceTuned) {
#if defined(MFP_OWN_ALLOCATOR)
  GTEST_SKIP() << "AddressSanitizer replaces the C library's allocator";
#elif defined(__GLIBC__)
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
