#include "calibration/Calibration.h"
#include "fit/EllipsoidFit.h"
#include "fit/ScalarFit.h"
#include "sim/Simulator.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

using namespace magbench;

namespace {

Recording benchData(int n)
{
    SimulatorConfig c;
    c.noiseNt = 5.0;
    c.lsbNt = 1.0;
    return Simulator(c).run(trajectory::sphere(n, 1));
}

void peakMemory(benchmark::State& state)
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}

} // namespace

/// The scalar fit of the paper's nine parameters to a known field, start and report included.
static void BM_ScalarFitPaper9(benchmark::State& state)
{
    const Recording r = benchData(static_cast<int>(state.range(0)));
    ScalarFitOptions o;
    o.fieldNt = 50000.0;
    for (auto _ : state) {
        ScalarFitReport f = fitScalar(r.output, o);
        if (!f.ok)
            state.SkipWithError("fit failed");
        benchmark::DoNotOptimize(f.residualRms);
    }
    state.SetComplexityN(state.range(0));
    state.SetItemsProcessed(state.iterations() * state.range(0));
    peakMemory(state);
}
BENCHMARK(BM_ScalarFitPaper9)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

/// The algebraic (Li–Griffiths) ellipsoid fit alone: the start of the scalar fit.
static void BM_EllipsoidStart(benchmark::State& state)
{
    const Recording r = benchData(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        auto e = fitEllipsoid(r.output);
        benchmark::DoNotOptimize(e);
    }
    state.SetComplexityN(state.range(0));
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_EllipsoidStart)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

/// A whole bench calibration: four models, each fitted twice (all samples, held-out split),
/// coverage and gates.
static void BM_CalibrateLadder(benchmark::State& state)
{
    const Recording r = benchData(static_cast<int>(state.range(0)));
    CalibrationOptions o;
    o.fit.fieldNt = 50000.0;
    for (auto _ : state) {
        CalibrationResult c = calibrate(r.output, o);
        benchmark::DoNotOptimize(c.passed);
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
    peakMemory(state);
}
BENCHMARK(BM_CalibrateLadder)->Arg(10000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
