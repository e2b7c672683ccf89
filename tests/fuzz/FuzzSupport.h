#pragma once

// What the libFuzzer harnesses share: the input split into the fuzzer's choices and a payload,
// the payload cut where the fuzzer says, and a check that aborts with a reason.

#include <QByteArrayView>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace fuzzsupport {

/// Aborts (a finding) with what broke, when `ok` is false.
inline void require(bool ok, const char* what)
{
    if (!ok) {
        std::fprintf(stderr, "invariant broken: %s\n", what);
        std::abort();
    }
}

/// The first `choiceBytes` bytes are the fuzzer's choices (a format, cut points); the rest is
/// the payload. Cut points are chosen over the whole payload, not only its start.
struct Input
{
    std::vector<std::uint8_t> choices;
    QByteArrayView payload;

    Input(const std::uint8_t* data, std::size_t size, std::size_t choiceBytes)
    {
        const std::size_t n = std::min(size, choiceBytes);
        choices.assign(data, data + n);
        choices.resize(choiceBytes, 0);
        payload = QByteArrayView(reinterpret_cast<const char*>(data + n),
                                 static_cast<qsizetype>(size - n));
    }

    std::uint8_t choice(std::size_t i) const { return choices[i]; }

    /// Cut points, sorted, from the 16-bit choices starting at `from`: each scaled to the
    /// payload's length, so that any point of it can be chosen.
    std::vector<qsizetype> cuts(std::size_t from, int count) const
    {
        std::vector<qsizetype> c;
        for (int i = 0; i < count; ++i) {
            const std::size_t at = from + 2 * static_cast<std::size_t>(i);
            const unsigned v = at + 1 < choices.size() ? (choices[at] << 8 | choices[at + 1]) : 0;
            c.push_back(
                static_cast<qsizetype>((static_cast<unsigned long long>(v) *
                                        static_cast<unsigned long long>(payload.size() + 1)) >>
                                       16));
        }
        std::sort(c.begin(), c.end());
        return c;
    }

    /// The payload as pieces ending at the given cut points.
    std::vector<QByteArrayView> pieces(const std::vector<qsizetype>& cut) const
    {
        std::vector<QByteArrayView> out;
        qsizetype start = 0;
        for (const qsizetype c : cut) {
            out.push_back(payload.sliced(start, c - start));
            start = c;
        }
        out.push_back(payload.sliced(start));
        return out;
    }

    /// The payload one byte at a time.
    std::vector<QByteArrayView> bytes() const
    {
        std::vector<QByteArrayView> out;
        for (qsizetype i = 0; i < payload.size(); ++i)
            out.push_back(payload.sliced(i, 1));
        return out;
    }
};

} // namespace fuzzsupport
