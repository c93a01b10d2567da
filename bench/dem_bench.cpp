// Google Benchmark: time per DEM substep for settled beds of 5, 50, 500 and 5000 disks (O(N)).
#include <benchmark/benchmark.h>

#include "engine/perf/dem_benchmark.hpp"

namespace {

using pf::perf::settled_bed;

void BM_DemStep(benchmark::State& state) {
  pf::dem::DemSystem system = settled_bed(static_cast<int>(state.range(0)));
  const double dt_s = system.stable_time_step_s();
  for (auto _ : state) {
    system.step(dt_s);
    benchmark::ClobberMemory();
  }
  state.counters["contacts"] = static_cast<double>(system.contacts().size());
  state.counters["ns_per_disk"] = benchmark::Counter(
      static_cast<double>(state.range(0)),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_DemStep)->Arg(5)->Arg(50)->Arg(500)->Arg(5000)->Complexity(benchmark::oN);

// One LBM step's worth of subcycles (dt_LBM = 1e-5 s) for the study's five 12 mm disks.
void BM_DemAdvanceOneLbmStep(benchmark::State& state) {
  pf::dem::DemSystem system = settled_bed(5);
  int substeps = 0;
  for (auto _ : state) substeps = system.advance(1e-5);
  state.counters["substeps"] = substeps;
}
BENCHMARK(BM_DemAdvanceOneLbmStep);

}  // namespace

BENCHMARK_MAIN();
