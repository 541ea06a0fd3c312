// hrt_bench: Google Benchmark main, with benchmarks registered at run time from what is on disk.
#include <benchmark/benchmark.h>

#include "bench_common.hpp"

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  hrt::bench::registerLoadBenchmarks();
  hrt::bench::registerEvalBenchmarks();
  hrt::bench::registerRenderBenchmarks();
  hrt::bench::registerLooseSpriteBenchmarks();
  hrt::bench::registerNewInstanceBenchmarks();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
