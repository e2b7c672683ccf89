#include "device/Hmr2300Decoder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>

namespace magbench {

namespace {

constexpr qsizetype kMaxLine = 1024;
constexpr int kReadingLength = 27;
constexpr int kFrameLength = 7;
constexpr int kLockFrames = 4;
// Bytes needed to judge every phase over 4 frames, each at one of its next two starts.
constexpr qsizetype kLockWindow = 2 * kFrameLength - 1 + kLockFrames * kFrameLength;
constexpr int kWatchFrames = 8;     // frames of evidence before a locked phase is moved
constexpr qsizetype kMaxReply = 96; // the *ddQ setup line is 62–72 bytes
constexpr double kNtPerCount = 1000.0 / 150.0;

// How the replies of the datasheet (p.7) begin; the setup line begins "ASCII," or "BINARY,".
constexpr std::array<const char*, 16> kReplyPrefixes = {
    "OK",  "ASCII", "BINARY", "RE-ENTER", "WE_OFF", "WE OFF", "S/R", "SET", // notr
    "RST", "ZERO",  "AVG",    "BAUD",     "ID=",    "SER#",   "S/W", "H/W"};

char upper(char c)
{
    return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
}

/// One 7-character field: spaces, an optional '-', spaces, then digits with an optional
/// thousands comma, the last digit in the last column. 0 ok, 1 malformed, 2 beyond int16.
int parseField(const char* f, int& value)
{
    int i = 0;
    while (i < 7 && f[i] == ' ')
        ++i;
    bool negative = false;
    if (i < 7 && f[i] == '-') {
        negative = true;
        ++i;
        while (i < 7 && f[i] == ' ')
            ++i;
    }
    if (i == 7 || f[6] < '0' || f[6] > '9')
        return 1;
    long v = 0;
    int digits = 0;
    for (; i < 7; ++i) {
        const char c = f[i];
        if (c >= '0' && c <= '9') {
            v = v * 10 + (c - '0');
            ++digits;
        } else if (c == ',' && digits > 0 && i == 3) {
            continue; // the thousands comma sits in column 3: "-32,000", "  2,139"
        } else {
            return 1;
        }
    }
    if (negative)
        v = -v;
    if (v < -32768 || v > 32767)
        return 2;
    value = static_cast<int>(v);
    return 0;
}

} // namespace

Hmr2300Decoder::Hmr2300Decoder(Protocol protocol)
    : m_protocol(protocol == Protocol::Hmr2300Binary ? protocol : Protocol::Hmr2300Ascii),
      m_lines(kMaxLine)
{
    m_pending.reserve(2 * kMaxReply);
}

bool Hmr2300Decoder::parseAsciiReading(QByteArrayView line, Eigen::Vector3d& counts,
                                       QString* reason)
{
    auto fail = [&](const char* why) {
        if (reason)
            *reason = QString::fromLatin1(why);
        return false;
    };
    if (line.size() != kReadingLength)
        return fail(QT_TRANSLATE_NOOP("rejects", "wrong line length"));
    const char* d = line.data();
    for (const int gap : {7, 8, 16, 17, 25, 26}) {
        if (d[gap] != ' ')
            return fail(QT_TRANSLATE_NOOP("rejects", "bad field"));
    }
    for (int axis = 0; axis < 3; ++axis) {
        int v = 0;
        const int r = parseField(d + 9 * axis, v);
        if (r != 0)
            return fail(r == 2 ? QT_TRANSLATE_NOOP("rejects", "out of range")
                               : QT_TRANSLATE_NOOP("rejects", "bad field"));
        counts[axis] = v;
    }
    return true;
}

void Hmr2300Decoder::feed(QByteArrayView bytes, std::vector<DecodedSample>& samples,
                          std::vector<DeviceEvent>& events)
{
    if (m_protocol == Protocol::Hmr2300Binary) {
        if (m_pending.empty()) {
            const qsizetype used = decodeFrames(bytes, samples, events);
            m_pending.assign(bytes.data() + used, static_cast<std::size_t>(bytes.size() - used));
        } else {
            m_pending.append(bytes.data(), static_cast<std::size_t>(bytes.size()));
            const qsizetype used = decodeFrames(
                QByteArrayView(m_pending.data(), static_cast<qsizetype>(m_pending.size())), samples,
                events);
            m_pending.erase(0, static_cast<std::size_t>(used));
        }
        return;
    }
    m_lines.forEachLine(bytes, m_rejects,
                        [&](QByteArrayView line) { decodeLine(line, samples, events); });
}

void Hmr2300Decoder::decodeLine(QByteArrayView line, std::vector<DecodedSample>& samples,
                                std::vector<DeviceEvent>& events)
{
    if (line.isEmpty())
        return;
    DecodedSample s;
    QString why;
    if (parseAsciiReading(line, s.raw, &why)) {
        s.nt = s.raw * kNtPerCount;
        samples.push_back(s);
        return;
    }
    // Noise without a CR in front of a good reading: keep the reading, count the noise.
    if (line.size() > kReadingLength &&
        parseAsciiReading(line.last(kReadingLength), s.raw, nullptr)) {
        const QByteArrayView noise = line.first(line.size() - kReadingLength);
        m_rejects.add(LineSplitter::isPrintable(noise)
                          ? QStringLiteral(QT_TRANSLATE_NOOP("rejects", "wrong line length"))
                          : QStringLiteral(QT_TRANSLATE_NOOP("rejects", "not text")),
                      noise.size());
        s.nt = s.raw * kNtPerCount;
        samples.push_back(s);
        return;
    }
    if (!LineSplitter::isPrintable(line)) {
        m_rejects.add(QStringLiteral(QT_TRANSLATE_NOOP("rejects", "not text")), line.size());
        return;
    }
    const bool hasLetter = std::any_of(line.begin(), line.end(), [](char c) {
        return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
    });
    if (hasLetter) {
        DeviceEvent e;
        e.kind = DeviceEvent::Kind::Response;
        e.text = QString::fromLatin1(line);
        events.push_back(std::move(e));
        return;
    }
    m_rejects.add(why, line.size()); // a reading gone wrong: short, long or garbled
}

Hmr2300Decoder::Reply Hmr2300Decoder::replyAt(QByteArrayView data, qsizetype& length)
{
    if (data.isEmpty())
        return Reply::NeedMore;
    // Every reply starts with a capital, so a frame can look like one only if x ≥ 16640
    // counts (1.1 G): never in the Earth's field, and a miss then costs one frame.
    if (data[0] < 'A' || data[0] > 'Z')
        return Reply::No;
    bool partial = false;
    qsizetype matched = 0;
    for (const char* prefix : kReplyPrefixes) {
        const auto n = static_cast<qsizetype>(std::strlen(prefix));
        const qsizetype k = std::min(n, data.size());
        bool same = true;
        for (qsizetype i = 0; i < k && same; ++i)
            same = upper(data[i]) == prefix[i];
        if (!same)
            continue;
        if (k < n)
            partial = true;
        else
            matched = n;
        if (matched)
            break;
    }
    if (!matched)
        return partial ? Reply::NeedMore : Reply::No;
    for (qsizetype i = matched; i < data.size() && i < kMaxReply; ++i) {
        const char c = data[i];
        if (c == '\r') {
            length = i + 1;
            return Reply::Yes;
        }
        if (c < 0x20 || c > 0x7e)
            return Reply::No;
    }
    return data.size() >= kMaxReply ? Reply::No : Reply::NeedMore;
}

int Hmr2300Decoder::watchPhase(const unsigned char* frame)
{
    ColumnWatch& w = m_columns;
    for (int c = 0; c < kFrameLength; ++c) {
        if (w.frames > 0)
            w.changes[c] = 0.9 * w.changes[c] + (frame[c] != w.last[c] ? 1.0 : 0.0);
        w.endRun[c] = frame[c] == '\r' ? w.endRun[c] + 1 : 0;
        w.last[c] = frame[c];
    }
    if (++w.frames < kWatchFrames)
        return 0;
    // High bytes sit in columns 0, 2, 4 and change rarely; low bytes change with every bit of
    // noise. Another column that has ended every recent frame with 0x0D and whose phase puts
    // quieter columns in the high places is the real frame end.
    const auto highChanges = [&](int end) {
        return w.changes[(end + 1) % kFrameLength] + w.changes[(end + 3) % kFrameLength] +
               w.changes[(end + 5) % kFrameLength];
    };
    const double mine = highChanges(kFrameLength - 1);
    for (int c = 0; c < kFrameLength - 1; ++c) {
        if (w.endRun[c] >= kWatchFrames && highChanges(c) + 1.0 < mine) {
            w = {};
            return c + 1;
        }
    }
    return 0;
}

qsizetype Hmr2300Decoder::decodeFrames(QByteArrayView data, std::vector<DecodedSample>& samples,
                                       std::vector<DeviceEvent>& events)
{
    const auto* d = reinterpret_cast<const unsigned char*>(data.data());
    const qsizetype n = data.size();
    auto endsFrame = [&](qsizetype at) { return d[at + kFrameLength - 1] == '\r'; };
    auto be16 = [&](qsizetype at) {
        return static_cast<double>(static_cast<qint16>((d[at] << 8) | d[at + 1]));
    };
    qsizetype p = 0;
    // Every decision below depends only on bytes already present; where it would need more,
    // the loop stops, so the result is the same however the stream is cut into chunks.
    while (p < n) {
        qsizetype length = 0;
        const Reply reply = replyAt(data.sliced(p), length);
        if (reply == Reply::NeedMore)
            break;
        if (reply == Reply::Yes) {
            DeviceEvent e;
            e.kind = DeviceEvent::Kind::Response;
            e.text = QString::fromLatin1(data.sliced(p, length - 1));
            events.push_back(std::move(e));
            p += length;
            m_locked = false;
            m_atBoundary = true;
            m_inGarbage = false;
            continue;
        }
        if (m_locked || m_atBoundary) {
            if (n - p < kFrameLength)
                break;
            m_atBoundary = false;
            if (endsFrame(p)) {
                if (!m_locked)
                    m_columns = {};
                m_locked = true;
                m_inGarbage = false;
                if (const int shift = watchPhase(d + p); shift > 0) {
                    // Locked on a fake phase (noise whose length was not a multiple of 7 ended
                    // right before a steady 0x0D high byte): move to the real one.
                    m_rejects.add(QStringLiteral(QT_TRANSLATE_NOOP("rejects", "bad frame")), shift);
                    p += shift;
                    continue;
                }
                DecodedSample s;
                s.raw = Eigen::Vector3d(be16(p), be16(p + 2), be16(p + 4));
                s.nt = s.raw * kNtPerCount;
                samples.push_back(s);
                p += kFrameLength;
                continue;
            }
            m_locked = false;
        }
        // Unlocked: a frame start is a phase where four frames in a row end in 0x0D. A steady
        // axis whose high byte is 0x0D (3328–3583 counts, about 0.23 G) fakes a second such
        // phase for as long as it stays there. A phase off by some bytes puts noisy low bytes
        // where high bytes belong, so p is taken only if no other phase beats it on: fewer
        // high-byte changes, then smoother readings, then smaller ones. Each other phase is
        // judged at its next start, or the one after if a 0x0D in noise breaks that one.
        if (n - p < kLockWindow)
            break;
        const auto cost = [&](qsizetype q) -> std::optional<std::array<double, 3>> {
            for (int f = 0; f < kLockFrames; ++f) {
                if (!endsFrame(q + f * kFrameLength))
                    return std::nullopt;
            }
            std::array<double, 3> c{}; // high-byte changes, total jump, total size
            for (int f = 0; f < kLockFrames; ++f) {
                for (int axis = 0; axis < 3; ++axis) {
                    const qsizetype at = q + f * kFrameLength + 2 * axis;
                    c[2] += std::abs(be16(at));
                    if (f == 0)
                        continue;
                    c[0] += d[at] != d[at - kFrameLength] ? 1.0 : 0.0;
                    c[1] += std::abs(be16(at) - be16(at - kFrameLength));
                }
            }
            return c;
        };
        qsizetype best = -1;
        if (const auto here = cost(p)) {
            best = p;
            for (qsizetype r = 1; r < kFrameLength && best == p; ++r) {
                auto other = cost(p + r);
                if (!other)
                    other = cost(p + r + kFrameLength);
                if (other && *other < *here)
                    best = p + r;
            }
        }
        if (best == p) {
            m_locked = true;
            m_columns = {};
            m_inGarbage = false;
            continue;
        }
        // One byte at a time, so that a reply starting anywhere in the noise is still seen.
        if (!m_inGarbage) {
            m_rejects.add(QStringLiteral(QT_TRANSLATE_NOOP("rejects", "bad frame")), 0);
            m_inGarbage = true;
        }
        ++m_rejects.bytes;
        ++p;
    }
    return p;
}

} // namespace magbench
