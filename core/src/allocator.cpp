#include "mfp/core/allocator.hpp"

#include <cstdlib>  // defines __GLIBC__ with glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace mfp::core {

bool tune_allocator_for_large_clouds() {
#if defined(__GLIBC__)
  // 32 MB is the largest mmap threshold glibc accepts on 64-bit systems (half its heap
  // size); setting it also turns off the dynamic threshold. The trim threshold keeps up to
  // 1 GB of freed heap top; malloc_trim (called before the large solver set-ups) still
  // returns it.
  constexpr int kMmapThreshold = 32 * 1024 * 1024;
  constexpr int kTrimThreshold = 1024 * 1024 * 1024;
  return mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1 && mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
#else
  return false;
#endif
}

}  // namespace mfp::core
