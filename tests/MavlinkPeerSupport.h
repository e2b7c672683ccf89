#pragma once

#include "device/Mavlink.h"

#include <QByteArray>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

/// What tst_mavlink_peer needs around the node-mavlink peer (tests/mavlink-peer/peer.mjs): the
/// process and its line protocol, random field values, and the frames node-mavlink is known to
/// write differently from the MAVLink specification.
namespace mavlinkpeer {

// The test's own float <-> bits, so that MagBench's floatBits() is not what checks itself.
inline std::uint32_t bitsOf(float f)
{
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
}
inline float floatOf(std::uint32_t b)
{
    float f;
    std::memcpy(&f, &b, sizeof f);
    return f;
}
inline bool isSignallingNan(std::uint32_t b)
{
    return (b & 0x7f800000u) == 0x7f800000u && (b & 0x007fffffu) != 0 && !(b & 0x00400000u);
}

/// A float as it comes out of JavaScript. node-mavlink holds a float field in a JS number (a
/// double): Buffer.readFloatLE and the float -> double conversion before writeFloatLE set the quiet
/// bit of a signalling NaN (IEEE 754; x86's cvtss2sd, ARM's fcvt), so node-mavlink cannot carry a
/// signalling NaN's bits; every other pattern, quiet NaNs' payloads included, it carries exactly.
inline float throughJs(float f)
{
    const std::uint32_t b = bitsOf(f);
    return isSignallingNan(b) ? floatOf(b | 0x00400000u) : f;
}

/// Random field values over their types' whole ranges, with the edges (0, min, max) often, so
/// that v2's truncation of trailing zeros happens at every length. A Gen made with zero = true
/// gives zero everywhere (an all-zero payload) and empty strings.
class Gen
{
public:
    explicit Gen(std::uint64_t seed, bool zero = false) : m_rng(seed), m_zero(zero) {}

    int below(int n) { return static_cast<int>(m_rng() % static_cast<std::uint64_t>(n)); }

    template <class T> T integer()
    {
        static_assert(std::is_integral_v<T>);
        using U = std::make_unsigned_t<T>;
        if (m_zero)
            return T(0);
        switch (below(8)) {
        case 0:
        case 1:
            return T(0);
        case 2:
            return std::numeric_limits<T>::min();
        case 3:
            return std::numeric_limits<T>::max();
        default:
            return static_cast<T>(static_cast<U>(m_rng()));
        }
    }

    /// A third of the time a special pattern (signed zeros, infinities, quiet and signalling NaNs
    /// with payloads, subnormals, the extremes), otherwise any 32 bits.
    float real()
    {
        static constexpr std::uint32_t special[] = {0x00000000, 0x80000000, 0x7f800000, 0xff800000,
                                                    0x7fc00000, 0xffc00000, 0x7fc12345, 0x7f800001,
                                                    0xffa5a5a5, 0x7fbfffff, 0x00000001, 0x807fffff,
                                                    0x00800000, 0x7f7fffff, 0xff7fffff, 0x3f800000};
        if (m_zero)
            return 0.0f;
        if (below(3) == 0)
            return floatOf(special[below(static_cast<int>(std::size(special)))]);
        return floatOf(static_cast<std::uint32_t>(m_rng()));
    }

    /// 0..maxLength bytes of 1..255 (no NUL inside); the full length, with no NUL sent, often.
    QByteArray text(int maxLength)
    {
        if (m_zero)
            return {};
        const int n = below(4) == 0 ? maxLength : below(maxLength + 1);
        QByteArray t;
        for (int i = 0; i < n; ++i)
            t += static_cast<char>(1 + below(255));
        return t;
    }

private:
    std::mt19937_64 m_rng;
    bool m_zero;
};

// JSON values of the peer's protocol: integers as numbers, floats as their bit patterns, 64-bit
// integers as decimal strings, char arrays as strings of code points 0..255.
inline QJsonValue num(long long v)
{
    return QJsonValue(static_cast<qint64>(v));
}
inline QJsonValue bits(float f)
{
    return num(bitsOf(f));
}
inline QJsonValue u64(std::uint64_t v)
{
    return QString::number(v);
}
inline QJsonValue chars(const QByteArray& t)
{
    return QString::fromLatin1(t);
}

inline bool sameValue(const QJsonValue& a, const QJsonValue& b)
{
    if (a.isDouble() && b.isDouble())
        return a.toDouble() == b.toDouble(); // integers below 2^53 only
    if (a.isString() && b.isString())
        return a.toString() == b.toString();
    if (a.isArray() && b.isArray()) {
        const QJsonArray x = a.toArray(), y = b.toArray();
        if (x.size() != y.size())
            return false;
        for (qsizetype i = 0; i < x.size(); ++i)
            if (!sameValue(x[i], y[i]))
                return false;
        return true;
    }
    return false;
}

inline QString shown(const QJsonValue& v)
{
    if (v.isUndefined())
        return QStringLiteral("(absent)");
    QJsonArray a{v};
    const QByteArray t = QJsonDocument(a).toJson(QJsonDocument::Compact);
    return QString::fromUtf8(t.mid(1, t.size() - 2));
}

/// Every field that differs, "name: expected ≠ actual", over the union of both objects' keys.
inline QStringList fieldDiff(const QJsonObject& expected, const QJsonObject& actual)
{
    QStringList d;
    QStringList keys = expected.keys();
    for (const QString& k : actual.keys())
        if (!keys.contains(k))
            keys << k;
    for (const QString& k : keys)
        if (!sameValue(expected.value(k), actual.value(k)))
            d << QStringLiteral("%1: %2 ≠ %3")
                     .arg(k, shown(expected.value(k)), shown(actual.value(k)));
    return d;
}

/// `frame` (magic to the end of the payload) with its CRC appended: X.25 over everything after the
/// magic, then CRC_EXTRA.
inline QByteArray withCrc(QByteArray frame, std::uint8_t crcExtra)
{
    std::uint16_t crc = magbench::mavlink::crcX25(QByteArrayView(frame).sliced(1));
    const char extra = static_cast<char>(crcExtra);
    crc = magbench::mavlink::crcX25(QByteArrayView(&extra, 1), crc);
    frame += static_cast<char>(crc & 0xff);
    frame += static_cast<char>(crc >> 8);
    return frame;
}

/// Which of node-mavlink's known differences a frame meets.
enum Quirk { NoQuirk = 0, V1Extensions = 1, V2EmptyPayload = 2 };

/// The frame node-mavlink 2.3.0 writes for the frame MagBench wrote (`ours`, for a message whose
/// full payload is `full`), where the two are known to differ. Each difference was read in
/// node-mavlink's dist/lib/mavlink.js; the specification sides with MagBench on both:
/// - V1Extensions: MavLinkProtocolV1.serialize() sizes the frame by the class's PAYLOAD_LENGTH,
///   which counts the extension fields, and writes them. common.xml's rules for extensions
///   (mavlink.io, "Message Extensions"): "Extension fields are not sent when a message is encoded
///   using the MAVLink 1 protocol." MagBench sends the base length.
/// - V2EmptyPayload: MavLinkProtocolV2.calculateTruncatedPayloadLength() strips every trailing
///   zero, so an all-zero payload goes out with LEN 0. mavlink.io serialization.html, payload
///   truncation: "The first byte of the payload is never truncated, even if the payload consists
///   entirely of zeros." MagBench keeps one byte.
/// Everything else (header, field order, values, CRC) must be the same byte for byte.
inline QByteArray nodeFrameFor(const QByteArray& ours, const QByteArray& full, int* quirk = nullptr)
{
    using namespace magbench::mavlink;
    if (quirk)
        *quirk = NoQuirk;
    if (ours.size() < 8)
        return ours;
    const bool v1 = static_cast<std::uint8_t>(ours[0]) == kMagicV1;
    const int header = v1 ? 6 : 10;
    const std::uint32_t id =
        v1 ? static_cast<std::uint8_t>(ours[5])
           : (static_cast<std::uint8_t>(ours[7]) | static_cast<std::uint8_t>(ours[8]) << 8 |
              static_cast<std::uint8_t>(ours[9]) << 16);
    const MessageInfo* info = messageInfo(id);
    if (!info)
        return ours;
    if (v1 && info->length != info->baseLength) {
        if (quirk)
            *quirk = V1Extensions;
        QByteArray f = ours.left(header) + full;
        f[1] = static_cast<char>(full.size());
        return withCrc(f, info->crcExtra);
    }
    if (!v1 && full.count('\0') == full.size()) {
        if (quirk)
            *quirk = V2EmptyPayload;
        QByteArray f = ours.left(header);
        f[1] = 0;
        return withCrc(f, info->crcExtra);
    }
    return ours;
}

/// node with peer.mjs, asked in batches of JSON lines.
class Peer
{
public:
    ~Peer()
    {
        if (m_process.state() != QProcess::NotRunning) {
            m_process.closeWriteChannel();
            if (!m_process.waitForFinished(5000))
                m_process.kill();
            m_process.waitForFinished(5000);
        }
    }

    bool start(const QString& node, const QString& dir, QString* error)
    {
        m_process.setWorkingDirectory(dir);
        m_process.start(node, {QStringLiteral("peer.mjs")});
        if (!m_process.waitForStarted(20000)) {
            *error =
                QStringLiteral("node (%1) did not start: %2").arg(node, m_process.errorString());
            return false;
        }
        return true;
    }

    /// One answer for each request, in order; false (and *error) when the peer stops answering.
    bool ask(const std::vector<QJsonObject>& requests, std::vector<QJsonObject>& answers,
             QString* error)
    {
        answers.clear();
        QByteArray out;
        for (const QJsonObject& r : requests)
            out += QJsonDocument(r).toJson(QJsonDocument::Compact) + '\n';
        m_process.write(out);
        while (answers.size() < requests.size()) {
            while (m_process.canReadLine() && answers.size() < requests.size()) {
                const QByteArray line = m_process.readLine().trimmed();
                QJsonParseError e;
                const QJsonDocument d = QJsonDocument::fromJson(line, &e);
                if (!d.isObject()) {
                    *error = QStringLiteral("the peer answered something that is not a JSON "
                                            "object (%1): %2")
                                 .arg(e.errorString(), QString::fromUtf8(line.left(200)));
                    return false;
                }
                answers.push_back(d.object());
            }
            if (answers.size() < requests.size() && !m_process.waitForReadyRead(60000)) {
                *error = QStringLiteral("the peer stopped answering after %1 of %2 requests "
                                        "(%3); its stderr: %4")
                             .arg(answers.size())
                             .arg(requests.size())
                             .arg(m_process.errorString(),
                                  QString::fromUtf8(m_process.readAllStandardError().left(2000)));
                return false;
            }
        }
        return true;
    }

private:
    QProcess m_process;
};

/// The "version" of an installed package (its package.json), empty when it is not there.
inline QString installedVersion(const QString& packageDir)
{
    QFile f(packageDir + QStringLiteral("/package.json"));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll())
        .object()
        .value(QStringLiteral("version"))
        .toString();
}

} // namespace mavlinkpeer
