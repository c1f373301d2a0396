// The C library's allocator set for large clouds (docs/performance.md, "The allocator").
#pragma once

namespace mfp::core {

// With glibc: blocks of up to 32 MB come from the heap instead of a mapping of their own,
// and the heap's freed top is kept. The generator's phases each build and drop arrays of
// the cloud's size; by default each such array is a fresh mapping whose pages are faulted
// in one by one (dear on a virtual machine) and returned when freed, so the next phase
// faults them in again. Kept, they are reused. The results are the same bytes; only time
// and, between phases, resident memory change. Elsewhere it does nothing. The mfp command
// and the benchmarks call it first; a program using the library may.
// Returns whether the allocator took the settings.
bool tune_allocator_for_large_clouds();

}  // namespace mfp::core
