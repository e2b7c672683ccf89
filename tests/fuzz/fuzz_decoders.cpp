// libFuzzer target: every decoder (CSV/text with its column and unit options, MotionCal Raw: with
// its Cal1/Cal2 echoes, Adafruit Uni:, HMR2300 ASCII and binary, MAVLink) gets every input, and the
// protocol detection too. Fed whole, cut at three points the fuzzer chooses anywhere in the
// input, and byte by byte, a decoder gives the same samples (raw and nT), the same events (kind,
// values, text) and the same reject counts (reasons and bytes); every sample is finite. The
// detection answers the same twice, with a confidence from 0 to 1 and a reason.
//
//   ./run.sh fuzz 600            (every harness for 600 s), or by hand:
//   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DMAGBENCH_FUZZ=ON
//   cmake --build build-fuzz --target fuzz_decoders
//   build-fuzz/bin/fuzz_decoders tests/fuzz/corpus/decoders -max_total_time=60

#include "FuzzSupport.h"

#include "device/Protocol.h"

#include <cmath>

using namespace magbench;
using fuzzsupport::require;

namespace {

struct Output
{
    std::vector<DecodedSample> samples;
    std::vector<DeviceEvent> events;
    RejectCounts rejects;
};

Output decode(Protocol p, const TextFormat& format, const std::vector<QByteArrayView>& pieces)
{
    Output out;
    auto decoder = makeDecoder(p, format);
    for (const QByteArrayView piece : pieces)
        decoder->feed(piece, out.samples, out.events);
    out.rejects = decoder->rejects();
    return out;
}

bool same(const std::vector<double>& a, const std::vector<double>& b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i]))))
            return false;
    }
    return true;
}

void requireSame(const Output& a, const Output& b, const char* how)
{
    require(a.samples.size() == b.samples.size(), how);
    for (std::size_t i = 0; i < a.samples.size(); ++i)
        require(a.samples[i].raw == b.samples[i].raw && a.samples[i].nt == b.samples[i].nt, how);
    require(a.events.size() == b.events.size(), how);
    for (std::size_t i = 0; i < a.events.size(); ++i)
        require(a.events[i].kind == b.events[i].kind && a.events[i].text == b.events[i].text &&
                    same(a.events[i].values, b.events[i].values),
                how);
    require(a.rejects.byReason == b.rejects.byReason && a.rejects.bytes == b.rejects.bytes, how);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    // Choices: [0] the text decoder's options, [1..6] three cut points.
    const fuzzsupport::Input in(data, size, 7);
    TextFormat text;
    if (in.choice(0) & 1)
        text.columns =
            std::array<int, 3>{in.choice(0) >> 1 & 3, in.choice(0) >> 3 & 3, in.choice(0) >> 5 & 3};
    text.ntPerUnit = (in.choice(0) & 0x80) ? 1e5 : 1.0;
    const auto whole = std::vector<QByteArrayView>{in.payload};
    const auto cut = in.pieces(in.cuts(1, 3));
    const auto bytes = in.bytes();
    for (const Protocol p : protocol::all()) {
        const Output a = decode(p, text, whole);
        requireSame(a, decode(p, text, cut), "whole vs cut");
        requireSame(a, decode(p, text, bytes), "whole vs byte by byte");
        for (const auto& s : a.samples)
            require(s.raw.allFinite() && s.nt.allFinite(), "a sample is not finite");
        require(a.rejects.bytes >= 0 && a.rejects.bytes <= in.payload.size(),
                "more bytes rejected than received");
    }
    const Detection d = detectProtocol(in.payload);
    const Detection again = detectProtocol(in.payload);
    require(d.protocol == again.protocol && d.confidence == again.confidence &&
                d.reason == again.reason,
            "the detection is not deterministic");
    require(d.confidence >= 0.0 && d.confidence <= 1.0, "a confidence outside 0…1");
    require(!d.reason.isEmpty(), "a detection without a reason");
    return 0;
}
