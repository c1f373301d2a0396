// The benchmarks' main: the allocator as the mfp command sets it (docs/performance.md,
// "The allocator"), then Google Benchmark's own.
#include "mfp/core/allocator.hpp"

#include <benchmark/benchmark.h>

int main(int argc, char** argv) {
  mfp::core::tune_allocator_for_large_clouds();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
