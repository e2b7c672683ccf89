#include "fit/ReferenceFit.h"
#include "sim/Simulator.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

using namespace magbench;

/// The reference-vector fit of all nine parameters on a noisy full-sphere recording.
static void BM_ReferenceFit(benchmark::State& state)
{
    SimulatorConfig c;
    c.noiseNt = 5.0;
    c.lsbNt = 1.0;
    const Recording r = Simulator(c).run(trajectory::sphere(static_cast<int>(state.range(0)), 1));
    for (auto _ : state) {
        ReferenceFitReport f = fitReference(r.output, r.reference);
        if (!f.ok)
            state.SkipWithError("fit failed");
        benchmark::DoNotOptimize(f.params);
    }
    state.SetComplexityN(state.range(0));
    state.SetItemsProcessed(state.iterations() * state.range(0));
    // Peak resident memory of the process so far; sizes run in ascending order, so each row's
    // figure is the peak of the largest fit up to it.
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}
BENCHMARK(BM_ReferenceFit)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

BENCHMARK_MAIN();
