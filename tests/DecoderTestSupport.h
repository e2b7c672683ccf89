#pragma once

#include "device/Protocol.h"

#include <QByteArray>

#include <random>
#include <vector>

/// What the decoder suites share: feeding a stream in pieces and comparing the results.
namespace decodertest {

struct Decoded
{
    std::vector<magbench::DecodedSample> samples;
    std::vector<magbench::DeviceEvent> events;
    magbench::RejectCounts rejects;
};

/// Feeds `bytes` in pieces ending at each of `cuts` (then the rest).
inline Decoded feedInPieces(magbench::Decoder& decoder, QByteArrayView bytes,
                            const std::vector<qsizetype>& cuts = {})
{
    Decoded d;
    qsizetype from = 0;
    for (const qsizetype cut : cuts) {
        decoder.feed(bytes.sliced(from, cut - from), d.samples, d.events);
        from = cut;
    }
    decoder.feed(bytes.sliced(from), d.samples, d.events);
    d.rejects = decoder.rejects();
    return d;
}

/// The same samples, events and rejects.
inline bool same(const Decoded& a, const Decoded& b)
{
    if (a.samples.size() != b.samples.size() || a.events.size() != b.events.size())
        return false;
    for (std::size_t i = 0; i < a.samples.size(); ++i) {
        if (a.samples[i].raw != b.samples[i].raw || a.samples[i].nt != b.samples[i].nt)
            return false;
    }
    for (std::size_t i = 0; i < a.events.size(); ++i) {
        if (a.events[i].kind != b.events[i].kind || a.events[i].values != b.events[i].values ||
            a.events[i].text != b.events[i].text)
            return false;
    }
    return a.rejects.byReason == b.rejects.byReason && a.rejects.bytes == b.rejects.bytes;
}

/// Random bytes from a seed; without line ends on request (noise that cannot end a frame).
inline QByteArray randomBytes(std::size_t n, unsigned seed, bool withLineEnds = true)
{
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> byte(0, 255);
    QByteArray b;
    b.reserve(static_cast<qsizetype>(n));
    while (b.size() < static_cast<qsizetype>(n)) {
        const char c = static_cast<char>(byte(rng));
        if (withLineEnds || (c != '\r' && c != '\n'))
            b.append(c);
    }
    return b;
}

} // namespace decodertest
