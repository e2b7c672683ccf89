#include "device/Protocol.h"

#include "device/CalibrationPacket.h"
#include "device/Hmr2300Decoder.h"
#include "device/LineSplitter.h"
#include "device/MavlinkDecoder.h"
#include "device/MotionCalDecoder.h"
#include "device/TextDecoder.h"

#include <QCoreApplication>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace magbench {

namespace protocol {

QString name(Protocol p)
{
    switch (p) {
    case Protocol::Csv:
        return QStringLiteral("csv");
    case Protocol::MotionCal:
        return QStringLiteral("motioncal");
    case Protocol::Uni:
        return QStringLiteral("uni");
    case Protocol::Hmr2300Ascii:
        return QStringLiteral("hmr2300-ascii");
    case Protocol::Hmr2300Binary:
        return QStringLiteral("hmr2300-binary");
    case Protocol::Mavlink:
        return QStringLiteral("mavlink");
    }
    return {};
}

QString displayName(Protocol p)
{
    switch (p) {
    case Protocol::Csv:
        return QCoreApplication::translate("protocols", "CSV / Arduino plotter");
    case Protocol::MotionCal:
        return QCoreApplication::translate("protocols", "MotionCal Raw: (Teensy, Adafruit)");
    case Protocol::Uni:
        return QCoreApplication::translate("protocols", "NXP Uni:");
    case Protocol::Hmr2300Ascii:
        return QCoreApplication::translate("protocols", "HMR2300 ASCII");
    case Protocol::Hmr2300Binary:
        return QCoreApplication::translate("protocols", "HMR2300 binary");
    case Protocol::Mavlink:
        return QCoreApplication::translate("protocols", "MAVLink (ArduPilot, PX4)");
    }
    return name(p);
}

std::optional<Protocol> fromName(const QString& name)
{
    const QString n = name.trimmed().toLower();
    for (const Protocol p : all()) {
        if (protocol::name(p) == n)
            return p;
    }
    return std::nullopt;
}

std::vector<Protocol> all()
{
    return {Protocol::Csv,          Protocol::MotionCal,     Protocol::Uni,
            Protocol::Hmr2300Ascii, Protocol::Hmr2300Binary, Protocol::Mavlink};
}

} // namespace protocol

void RejectCounts::add(const QString& reason, long long rejectedBytes)
{
    ++byReason[reason];
    bytes += rejectedBytes;
}

long long RejectCounts::total() const
{
    long long n = 0;
    for (const auto& [reason, count] : byReason)
        n += count;
    return n;
}

QString RejectCounts::summary() const
{
    if (byReason.empty())
        return QCoreApplication::translate("rejects", "nothing rejected");
    std::vector<std::pair<QString, long long>> parts(byReason.begin(), byReason.end());
    std::stable_sort(parts.begin(), parts.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    QStringList items;
    // The reasons are kept in English (QT_TRANSLATE_NOOP("rejects", …) where they are given).
    for (const auto& [reason, count] : parts)
        //: a count and why: "10 not a number"
        items << QCoreApplication::translate("rejects", "%1 %2")
                     .arg(count)
                     .arg(QCoreApplication::translate("rejects", reason.toUtf8().constData()));
    return QCoreApplication::translate("rejects", "%1 rejected: %2")
        .arg(total())
        .arg(items.join(QStringLiteral(", ")));
}

std::unique_ptr<Decoder> makeDecoder(Protocol protocol, const TextFormat& text,
                                     const MavlinkSource& mavlink)
{
    switch (protocol) {
    case Protocol::MotionCal:
    case Protocol::Uni:
        return std::make_unique<MotionCalDecoder>(protocol);
    case Protocol::Hmr2300Ascii:
    case Protocol::Hmr2300Binary:
        return std::make_unique<Hmr2300Decoder>(protocol);
    case Protocol::Mavlink:
        return std::make_unique<MavlinkDecoder>(mavlink);
    case Protocol::Csv:
        break;
    }
    return std::make_unique<TextDecoder>(text);
}

double ntPerUnit(Protocol protocol)
{
    switch (protocol) {
    case Protocol::MotionCal:
        return 100.0; // 0.1 µT per count
    case Protocol::Uni:
        return 1000.0; // µT
    case Protocol::Hmr2300Ascii:
    case Protocol::Hmr2300Binary:
        return 1000.0 / 150.0; // 150 counts per µT: ±2 G = ±30000 counts
    case Protocol::Mavlink:
        return 100.0; // SCALED_IMU: mgauss
    case Protocol::Csv:
        break;
    }
    return 1.0;
}

Eigen::Vector3d rawFromNt(Protocol protocol, const Eigen::Vector3d& nt)
{
    return nt / ntPerUnit(protocol);
}

namespace {

/// Arduino's int(x) for the Raw: line: toward zero; NaN becomes 0 rather than undefined.
long long truncated(double x)
{
    if (!std::isfinite(x))
        return x > 0 ? std::numeric_limits<int>::max()
                     : (x < 0 ? std::numeric_limits<int>::min() : 0);
    return static_cast<long long>(std::clamp(std::trunc(x), -2147483648.0, 2147483647.0));
}

/// The HMR2300 rounds to counts and its output saturates at int16.
int hmrCounts(double x)
{
    if (std::isnan(x))
        return 0;
    return static_cast<int>(std::clamp(std::round(x), -32767.0, 32767.0));
}

/// One 7-character HMR2300 field: sign or space, then the magnitude with a thousands comma,
/// right-aligned, the unused leading digits and comma as spaces ("-32,000", "- 2,899", "-   548").
void appendHmrField(QByteArray& out, int v)
{
    char f[7] = {' ', ' ', ' ', ' ', ' ', ' ', ' '};
    f[0] = v < 0 ? '-' : ' ';
    int m = std::abs(v);
    for (int i = 6; i >= 4; --i) {
        f[i] = static_cast<char>('0' + m % 10);
        m /= 10;
        if (m == 0)
            break;
    }
    if (m > 0) {
        f[3] = ',';
        for (int i = 2; i >= 1 && m > 0; --i) {
            f[i] = static_cast<char>('0' + m % 10);
            m /= 10;
        }
    }
    out.append(f, 7);
    out.append("  ");
}

void appendShortest(QByteArray& out, double v)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr - buf);
}

} // namespace

QByteArray encodeSample(Protocol protocol, const Eigen::Vector3d& raw)
{
    QByteArray out;
    switch (protocol) {
    case Protocol::MotionCal:
        // A board lying still: 1 g on z (8192 counts), no rotation.
        out = QByteArrayLiteral("Raw:0,0,8192,0,0,0,");
        for (int i = 0; i < 3; ++i) {
            out.append(QByteArray::number(truncated(raw[i])));
            out.append(i < 2 ? "," : "\r\n");
        }
        return out;
    case Protocol::Uni:
        // Accel m/s² with 2 decimals, gyro rad/s with 4, mag µT with 2: the Adafruit sketch.
        out = QByteArrayLiteral("Uni:0.00,0.00,9.80,0.0000,0.0000,0.0000,");
        for (int i = 0; i < 3; ++i) {
            out.append(CalibrationPacket::arduinoFloat(raw[i], 2));
            out.append(i < 2 ? "," : "\r\n");
        }
        return out;
    case Protocol::Hmr2300Ascii:
        out.reserve(28);
        for (int i = 0; i < 3; ++i)
            appendHmrField(out, hmrCounts(raw[i]));
        out.append('\r');
        return out;
    case Protocol::Hmr2300Binary:
        out.reserve(7);
        for (int i = 0; i < 3; ++i) {
            const auto c = static_cast<quint16>(static_cast<qint16>(hmrCounts(raw[i])));
            out.append(static_cast<char>(c >> 8));
            out.append(static_cast<char>(c & 0xff));
        }
        out.append('\r');
        return out;
    case Protocol::Mavlink: {
        // An autopilot's SCALED_IMU, lying still (1 g on z), from system 1, component 1.
        mavlink::ScaledImu m;
        m.acc = {0, 0, 1000};
        for (int i = 0; i < 3; ++i)
            m.mag[static_cast<std::size_t>(i)] = static_cast<std::int16_t>(
                std::isnan(raw[i]) ? 0.0 : std::clamp(std::round(raw[i]), -32768.0, 32767.0));
        return mavlink::encodeFrame(mavlink::frameOf(m, 1, 1));
    }
    case Protocol::Csv:
        break;
    }
    // Shortest text that reads back as the same double: "enough decimals", never too many.
    for (int i = 0; i < 3; ++i) {
        appendShortest(out, raw[i]);
        out.append(i < 2 ? ',' : '\n');
    }
    return out;
}

namespace {

struct Trial
{
    std::size_t samples = 0;
    std::size_t events = 0;
};

Trial tryDecoder(Protocol p, QByteArrayView bytes)
{
    const auto decoder = makeDecoder(p);
    std::vector<DecodedSample> samples;
    std::vector<DeviceEvent> events;
    decoder->feed(bytes, samples, events);
    return {samples.size(), events.size()};
}

struct Candidate
{
    Protocol protocol = Protocol::Csv;
    double score = 0.0;
    QString reason;
};

/// "42 MAVLink frames pass their CRC (v2: HEARTBEAT, SCALED_IMU, …)".
Candidate mavlinkCandidate(const std::vector<mavlink::Frame>& frames, const std::vector<int>& sizes,
                           qsizetype total, double weight)
{
    long long covered = 0;
    for (const int s : sizes)
        covered += s;
    bool v1 = false, v2 = false;
    std::vector<std::uint32_t> ids;
    for (const auto& f : frames) {
        (f.version == 1 ? v1 : v2) = true;
        if (std::find(ids.begin(), ids.end(), f.messageId) == ids.end())
            ids.push_back(f.messageId);
    }
    QStringList names;
    for (std::size_t i = 0; i < ids.size() && i < 4; ++i)
        names << QString::fromLatin1(mavlink::messageInfo(ids[i])->name);
    if (ids.size() > 4)
        names << QStringLiteral("…");
    QStringList versions;
    if (v1)
        versions << QStringLiteral("v1"); // notr
    if (v2)
        versions << QStringLiteral("v2"); // notr
    const double share = std::min(1.0, static_cast<double>(covered) /
                                           static_cast<double>(std::max<qsizetype>(1, total)));
    return {Protocol::Mavlink, share * weight,
            QCoreApplication::translate("detection", "%1 MAVLink frames pass their CRC (%2: %3)")
                .arg(QString::number(frames.size()), versions.join(QStringLiteral(", ")),
                     names.join(QStringLiteral(", ")))};
}

} // namespace

Detection detectProtocol(QByteArrayView bytes)
{
    Detection none;
    none.reason = bytes.isEmpty()
                      ? QCoreApplication::translate("detection", "no bytes yet")
                      : QCoreApplication::translate("detection", "no known format in %1 bytes")
                            .arg(bytes.size());
    if (bytes.isEmpty())
        return none;

    std::size_t lines = 0;
    LineSplitter splitter;
    splitter.setInput(bytes);
    QByteArrayView line;
    for (auto r = splitter.next(line); r != LineSplitter::Result::End; r = splitter.next(line)) {
        if (r == LineSplitter::Result::TooLong || !line.trimmed().isEmpty())
            ++lines;
    }
    const auto textBytes = std::count_if(bytes.begin(), bytes.end(), [](char c) {
        return (c >= 0x20 && c < 0x7f) || c == '\r' || c == '\n' || c == '\t';
    });
    const double printable = static_cast<double>(textBytes) / static_cast<double>(bytes.size());

    // A handful of records is thin evidence however well they decode.
    const auto weight = [](std::size_t good) {
        return std::min(1.0, static_cast<double>(good) / 3.0);
    };
    const auto ofLines = [&](std::size_t good) {
        return lines ? std::min(1.0, static_cast<double>(good) / static_cast<double>(lines)) *
                           weight(good)
                     : 0.0;
    };

    std::vector<Candidate> specific;
    const Trial raw = tryDecoder(Protocol::MotionCal, bytes);
    const Trial uni = tryDecoder(Protocol::Uni, bytes);
    if (raw.samples + uni.samples > 0) {
        // Adafruit sketches print a Raw: and a Uni: line per reading; Uni: is the finer one.
        const bool useUni = uni.samples > 0 && 2 * uni.samples >= raw.samples;
        const std::size_t mine = useUni ? uni.samples : raw.samples;
        const std::size_t other = useUni ? raw.samples : uni.samples;
        QString why = QCoreApplication::translate("detection", "%1 of %2 lines are %3 lines")
                          .arg(mine)
                          .arg(lines)
                          .arg(useUni ? QStringLiteral("Uni:") : QStringLiteral("Raw:"));
        if (other > 0)
            why += QCoreApplication::translate("detection", ", %1 more are %2 lines")
                       .arg(other)
                       .arg(useUni ? QStringLiteral("Raw:") : QStringLiteral("Uni:"));
        if (raw.events > 0)
            why += QCoreApplication::translate("detection", ", %1 are Cal1:/Cal2: lines")
                       .arg(raw.events);
        specific.push_back({useUni ? Protocol::Uni : Protocol::MotionCal,
                            ofLines(raw.samples + uni.samples + raw.events), why});
    }
    const Trial ascii = tryDecoder(Protocol::Hmr2300Ascii, bytes);
    specific.push_back(
        {Protocol::Hmr2300Ascii, ofLines(ascii.samples),
         QCoreApplication::translate("detection", "%1 of %2 lines are HMR2300 readings")
             .arg(ascii.samples)
             .arg(lines)});
    // Text that happens to have a CR every seventh byte is still text.
    if (printable < 0.9) {
        const Trial binary = tryDecoder(Protocol::Hmr2300Binary, bytes);
        const double covered = std::min(1.0, 7.0 * static_cast<double>(binary.samples) /
                                                 static_cast<double>(bytes.size()));
        specific.push_back(
            {Protocol::Hmr2300Binary, covered * weight(binary.samples),
             QCoreApplication::translate("detection", "%1 HMR2300 binary frames cover %2% of "
                                                      "%3 bytes")
                 .arg(binary.samples)
                 .arg(qRound(covered * 100.0))
                 .arg(bytes.size())});
    }
    // A 16-bit CRC with a per-message seed: three frames that pass are no accident.
    mavlink::Parser parser;
    std::vector<mavlink::Frame> frames;
    parser.feed(bytes, frames);
    if (frames.size() >= 3)
        specific.push_back(
            mavlinkCandidate(frames, parser.lastFrameSizes(), bytes.size(), weight(frames.size())));
    const auto best =
        std::max_element(specific.begin(), specific.end(),
                         [](const auto& a, const auto& b) { return a.score < b.score; });
    // Generic text is the fallback: Raw: lines or HMR2300 readings hold numbers too.
    Candidate chosen = *best;
    if (best->score < 0.5) {
        const Trial csv = tryDecoder(Protocol::Csv, bytes);
        const Candidate text{
            Protocol::Csv, 0.9 * ofLines(csv.samples),
            QCoreApplication::translate("detection", "%1 of %2 lines hold three numbers")
                .arg(csv.samples)
                .arg(lines)};
        if (text.score > chosen.score)
            chosen = text;
    }
    if (chosen.score <= 0.0)
        return none;
    return {chosen.protocol, chosen.score, chosen.reason};
}

} // namespace magbench
