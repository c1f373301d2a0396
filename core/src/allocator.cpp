#include "mfp/core/allocator.hpp"

#include <cstdlib>  // defines __GLIBC__ with glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if defined(__GLIBC__) && defined(__linux__)
#include <unistd.h>

#include <fstream>
#include <string>
#include <string_view>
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

void restart_with_huge_pages(char** argv) {
#if defined(__GLIBC__) && defined(__linux__)
  if (kSanitizerAllocator) return;
  const char* opt_out = std::getenv("MFP_HUGE_PAGES");
  if (opt_out != nullptr && std::string_view(opt_out) == "0") return;
  const char* given = std::getenv("GLIBC_TUNABLES");
  std::string tunables = given != nullptr ? given : "";
  if (tunables.find("glibc.malloc.hugetlb") != std::string::npos) return;
  // "always [madvise] never": only the bracketed mode needs the allocator to ask.
  std::ifstream mode_file("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode;
  std::getline(mode_file, mode);
  if (mode.find("[madvise]") == std::string::npos) return;
  tunables += std::string(tunables.empty() ? "" : ":") + "glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Not run again: go on without huge pages (the variable left set is only read at a start).
#else
  (void)argv;
#endif
}

bool huge_pages_requested() {
#if defined(__GLIBC__) && defined(__linux__)
  if (kSanitizerAllocator) return false;
  const char* given = std::getenv("GLIBC_TUNABLES");
  if (given == nullptr) return false;
  const std::string_view t = given, key = "glibc.malloc.hugetlb=";
  // The last setting of the key counts, as glibc reads them in order.
  const std::size_t at = t.rfind(key);
  if (at == std::string_view::npos || at + key.size() >= t.size()) return false;
  const char v = t[at + key.size()];
  return v == '1' || v == '2';
#else
  return false;
#endif
}

}  // namespace mfp::core
