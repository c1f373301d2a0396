// The C library's allocator set for large clouds (docs/performance.md, "The allocator").
#pragma once

namespace mfp::core {

// Whether the build's allocator is AddressSanitizer's, which brings its own and takes none
// of glibc's settings (then the functions below do nothing).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitizerAllocator = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitizerAllocator = true;
#else
inline constexpr bool kSanitizerAllocator = false;
#endif
#else
inline constexpr bool kSanitizerAllocator = false;
#endif

// With glibc: blocks of up to 32 MB come from the heap instead of a mapping of their own,
// and the heap's freed top is kept. The generator's phases each build and drop arrays of
// the cloud's size; by default each such array is a fresh mapping whose pages are faulted
// in one by one (dear on a virtual machine) and returned when freed, so the next phase
// faults them in again. Kept, they are reused. The results are the same bytes; only time
// and, between phases, resident memory change. Elsewhere it does nothing. The mfp command
// and the benchmarks call it first; a program using the library may.
// Returns whether the allocator took the settings.
bool tune_allocator_for_large_clouds();

// With glibc on Linux, where transparent huge pages are given on request (the kernel's
// mode "madvise"): runs the program again from its start, the same arguments and
// environment, with glibc.malloc.hugetlb=1 added to GLIBC_TUNABLES, so that the allocator
// asks for huge pages for its heap and mappings (a tunable glibc reads only at start-up).
// Fewer page faults and TLB misses on cloud-sized arrays: the graded 1e6-point generation
// 1.1-1.2x as fast, the 1e6-node Poisson benchmark 1.16x, the same bytes and no more peak
// memory (docs/performance.md, "Huge pages"). Returns (without running again) when
// GLIBC_TUNABLES names the tunable already (so the second start goes on, and a user's own
// choice stands), when MFP_HUGE_PAGES=0, under AddressSanitizer, when the kernel gives huge
// pages always or never, or when the program cannot be run again (then it goes on as it
// is). Call it first in main, before threads or MPI start.
void restart_with_huge_pages(char** argv);

// Whether this process's allocator was started with huge pages asked for
// (GLIBC_TUNABLES sets glibc.malloc.hugetlb to 1 or 2): summary.json's `huge_pages`.
bool huge_pages_requested();

}  // namespace mfp::core
