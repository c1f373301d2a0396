// A parallel loop whose exceptions come out as its sequential version's would.
#pragma once

#include <cstddef>
#include <exception>

namespace mfp::core {

// body(k) for every k in [begin, end): in parallel when `parallel` (OpenMP, dynamic chunks of
// 64; in order without OpenMP or when not `parallel`). An exception may not leave a parallel
// region: the one of the smallest k is kept and rethrown after the loop, the one the
// sequential loop would have thrown, provided body(k) throws or not whatever the other items
// do (its work depends on item k alone). The other items still run.
template <class Body>
void parallel_for(std::size_t begin, std::size_t end, bool parallel, Body&& body) {
#if !defined(_OPENMP)
  (void)parallel;
#endif
  const long b = static_cast<long>(begin), e = static_cast<long>(end);
  std::exception_ptr error;
  long error_at = e;
#if defined(_OPENMP)
#pragma omp parallel for schedule(dynamic, 64) if (parallel)
#endif
  for (long k = b; k < e; ++k) {
    try {
      body(static_cast<std::size_t>(k));
    } catch (...) {
#if defined(_OPENMP)
#pragma omp critical(mfp_parallel_for_error)
#endif
      if (k < error_at) {
        error_at = k;
        error = std::current_exception();
      }
    }
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace mfp::core
