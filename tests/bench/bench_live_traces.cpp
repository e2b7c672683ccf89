// What an hour on screen costs the window: appending a session's samples to the plot traces,
// decimating them to a plot's width on every 30 Hz refresh, and correcting them all again when
// a refit lands. Against a plain scan (decimateMinMax over vectors), which is what the block
// extremes save.
//
//   bench_live_traces [--benchmark_filter=…]

#include "analysis/Decimation.h"
#include "analysis/LiveTraces.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <random>

using namespace magbench;

namespace {

constexpr double kRate = 1000.0; ///< samples per second, the issue's figure
constexpr int kColumns = 400;    ///< what a 1 200 px plot decimates to (a pair every 3 px)

/// A tumbling sensor's field (nT) at 1 000 samples/s for this many seconds.
LiveTraces session(double seconds, std::vector<Eigen::Vector3d>* nt = nullptr)
{
    const auto n = static_cast<std::size_t>(seconds * kRate);
    std::mt19937_64 rng(3);
    std::normal_distribution<double> noise(0.0, 5.0);
    LiveTraces traces;
    for (std::size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / kRate, a = 0.7 * t, b = 0.31 * t;
        const Eigen::Vector3d v(50000.0 * std::cos(a) * std::cos(b) + noise(rng),
                                50000.0 * std::sin(a) * std::cos(b) + noise(rng),
                                50000.0 * std::sin(b) + noise(rng));
        traces.append(t, v);
        if (nt)
            nt->push_back(v);
    }
    return traces;
}

AffineModel correction(double k)
{
    return AffineModel(Eigen::Matrix3d::Identity() * k, Eigen::Vector3d(120.0, -40.0, 300.0));
}

} // namespace

/// Appending one sample to all five traces (|B|, corrected |B|, x, y, z).
static void BM_AppendCorrected(benchmark::State& state)
{
    const std::vector<Eigen::Vector3d> v{{30000, 20000, 30000}, {-20000, 40000, 10000}};
    LiveTraces traces;
    traces.setCorrection(correction(1.01));
    double t = 0.0;
    for (auto _ : state) {
        if (traces.size() == 3'600'000) {
            state.PauseTiming();
            traces.clear();
            state.ResumeTiming();
        }
        traces.append(t, v[traces.size() % 2]);
        t += 1e-3;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AppendCorrected);

/// One refresh of the field plot: its two traces over the whole session.
static void BM_RefreshEverything(benchmark::State& state)
{
    LiveTraces traces = session(static_cast<double>(state.range(0)));
    traces.setCorrection(correction(1.01));
    const double t0 = traces.firstTime(), t1 = traces.lastTime();
    for (auto _ : state) {
        for (auto trace : {LiveTraces::Raw, LiveTraces::Corrected})
            benchmark::DoNotOptimize(traces.decimate(trace, t0, t1, kColumns));
    }
    state.counters["samples"] = static_cast<double>(traces.size());
}
BENCHMARK(BM_RefreshEverything)->Arg(30)->Arg(300)->Arg(3600)->Unit(benchmark::kMillisecond);

/// The same refresh as a plain scan over vectors (what the window did before the traces).
static void BM_RefreshEverythingPlainScan(benchmark::State& state)
{
    std::vector<Eigen::Vector3d> nt;
    const LiveTraces traces = session(static_cast<double>(state.range(0)), &nt);
    std::vector<double> t, b;
    for (std::size_t i = 0; i < nt.size(); ++i) {
        t.push_back(static_cast<double>(i) / kRate);
        b.push_back(nt[i].norm());
    }
    for (auto _ : state) {
        for (int k = 0; k < 2; ++k)
            benchmark::DoNotOptimize(decimateMinMax(t, b, t.front(), t.back(), kColumns));
    }
    state.counters["samples"] = static_cast<double>(t.size());
}
BENCHMARK(BM_RefreshEverythingPlainScan)
    ->Arg(30)
    ->Arg(300)
    ->Arg(3600)
    ->Unit(benchmark::kMillisecond);

/// The last 30 s of an hour: what the default span costs once an hour is kept.
static void BM_RefreshLast30s(benchmark::State& state)
{
    LiveTraces traces = session(3600.0);
    traces.setCorrection(correction(1.01));
    const double t1 = traces.lastTime(), t0 = t1 - 30.0;
    for (auto _ : state) {
        for (auto trace : {LiveTraces::Raw, LiveTraces::Corrected})
            benchmark::DoNotOptimize(traces.decimate(trace, t0, t1, kColumns));
    }
}
BENCHMARK(BM_RefreshLast30s)->Unit(benchmark::kMillisecond);

/// A refit lands: the corrected |B| is computed again over the whole session,
/// in steps of LiveTraces::kStep samples, one per refresh.
static void BM_NewCorrection(benchmark::State& state)
{
    LiveTraces traces = session(static_cast<double>(state.range(0)));
    int k = 0;
    for (auto _ : state) {
        traces.setCorrection(correction(1.0 + 0.001 * (++k % 2)));
        while (traces.advance()) {
        }
    }
    const auto steps = (traces.size() + LiveTraces::kStep - 1) / LiveTraces::kStep;
    state.counters["samples"] = static_cast<double>(traces.size());
    state.counters["refreshes"] = static_cast<double>(steps); // a step each: time / refreshes
}
BENCHMARK(BM_NewCorrection)->Arg(300)->Arg(3600)->Unit(benchmark::kMillisecond);

/// The size of a TimedSample: arrival time, raw and nT vectors, steady-clock stamp.
struct SampleLike
{
    double t = 0.0;
    double v[6] = {};
    long long ns = 0;
};

/// An hour of samples into a container, one at a time: the longest single append is what the
/// GUI thread feels. A vector copies everything when it grows; a deque or ChunkedArray never.
template <typename Container> static void BM_LongestAppendInAnHour(benchmark::State& state)
{
    double longest = 0.0;
    for (auto _ : state) {
        Container c;
        for (std::size_t i = 0; i < 3'600'000; ++i) {
            const auto start = std::chrono::steady_clock::now();
            c.push_back(SampleLike{static_cast<double>(i), {}, 0});
            const std::chrono::duration<double, std::milli> d =
                std::chrono::steady_clock::now() - start;
            longest = std::max(longest, d.count());
        }
        benchmark::DoNotOptimize(c.size());
    }
    state.counters["longest_append_ms"] = longest;
}
BENCHMARK_TEMPLATE(BM_LongestAppendInAnHour, std::vector<SampleLike>)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_LongestAppendInAnHour, std::deque<SampleLike>)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_LongestAppendInAnHour, ChunkedArray<SampleLike>)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
