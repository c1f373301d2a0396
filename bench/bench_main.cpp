// The benchmarks' main: huge pages and the allocator as the mfp command sets them (docs/performance.md,
// "The allocator"), then Google Benchmark's own.
#include "mfp/core/allocator.hpp"

#include <benchmark/benchmark.h>

int main(int argc, char** argv) {
  mfp::core::restart_with_huge_pages(argv);
  mfp::core::tune_allocator_for_large_clouds();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
