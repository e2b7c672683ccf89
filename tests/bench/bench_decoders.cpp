#include "device/Protocol.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

using namespace magbench;

namespace {

/// About `bytes` of one protocol's output for a turning sensor in a 50 µT field, with noise.
QByteArray encodedStream(Protocol p, qsizetype bytes)
{
    std::mt19937 rng(1);
    std::normal_distribution<double> noise(0.0, 30.0);
    QByteArray s;
    s.reserve(bytes + 64);
    for (int i = 0; s.size() < bytes; ++i) {
        const double a = 0.01 * i, b = 0.0037 * i;
        const Eigen::Vector3d nt(50000.0 * std::cos(a) * std::cos(b) + noise(rng),
                                 50000.0 * std::sin(a) * std::cos(b) + noise(rng),
                                 50000.0 * std::sin(b) + noise(rng));
        s += encodeSample(p, rawFromNt(p, nt));
    }
    return s;
}

} // namespace

/// Decoder throughput per format: 4 MB fed in chunks of range(1) bytes (256: MotionCal's read
/// size; 65536: a busy port drained at once). Bytes per second is the figure of merit.
static void BM_Decode(benchmark::State& state)
{
    const auto p = static_cast<Protocol>(state.range(0));
    const qsizetype chunk = state.range(1);
    const QByteArray bytes = encodedStream(p, 4 << 20);
    std::vector<DecodedSample> samples;
    std::vector<DeviceEvent> events;
    samples.reserve(static_cast<std::size_t>(bytes.size() / 7 + 1));
    std::size_t decoded = 0;
    for (auto _ : state) {
        samples.clear();
        const auto decoder = makeDecoder(p);
        for (qsizetype at = 0; at < bytes.size(); at += chunk)
            decoder->feed(QByteArrayView(bytes).sliced(at, std::min(chunk, bytes.size() - at)),
                          samples, events);
        decoded = samples.size();
        if (decoder->rejects().total() != 0)
            state.SkipWithError("clean data was rejected");
        benchmark::DoNotOptimize(samples.data());
    }
    state.SetLabel(protocol::name(p).toStdString());
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * bytes.size());
    state.counters["samples_per_s"] =
        benchmark::Counter(static_cast<double>(decoded) * static_cast<double>(state.iterations()),
                           benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Decode)
    ->ArgsProduct({{int(Protocol::Csv), int(Protocol::MotionCal), int(Protocol::Uni),
                    int(Protocol::Hmr2300Ascii), int(Protocol::Hmr2300Binary)},
                   {256, 65536}})
    ->Unit(benchmark::kMillisecond);

/// The worst input: random bytes, everything rejected, nothing decoded.
static void BM_DecodeNoise(benchmark::State& state)
{
    const auto p = static_cast<Protocol>(state.range(0));
    std::mt19937 rng(2);
    std::uniform_int_distribution<int> byte(0, 255);
    QByteArray bytes(1 << 20, '\0');
    for (char& c : bytes)
        c = static_cast<char>(byte(rng));
    std::vector<DecodedSample> samples;
    std::vector<DeviceEvent> events;
    for (auto _ : state) {
        const auto decoder = makeDecoder(p);
        decoder->feed(bytes, samples, events);
        benchmark::DoNotOptimize(decoder->rejects().total());
    }
    state.SetLabel(protocol::name(p).toStdString());
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * bytes.size());
}
BENCHMARK(BM_DecodeNoise)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

/// Format detection on the first 512 bytes, as a session does once per connection.
static void BM_Detect(benchmark::State& state)
{
    const auto p = static_cast<Protocol>(state.range(0));
    const QByteArray bytes = encodedStream(p, 512).left(512);
    for (auto _ : state)
        benchmark::DoNotOptimize(detectProtocol(bytes).confidence);
    state.SetLabel(protocol::name(p).toStdString());
}
BENCHMARK(BM_Detect)->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
