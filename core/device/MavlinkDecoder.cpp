#include "device/MavlinkDecoder.h"

#include "io/SafeText.h"

#include <QCoreApplication>

#include <algorithm>

namespace magbench {

namespace {

// The reasons are kept in English and translated where they are shown (RejectCounts::summary).
const char* const kBadCrc = QT_TRANSLATE_NOOP("rejects", "bad CRC");
const char* const kUnknownId = QT_TRANSLATE_NOOP("rejects", "unknown message id");
const char* const kBetweenFrames = QT_TRANSLATE_NOOP("rejects", "bytes between frames");
const char* const kNotFinite = QT_TRANSLATE_NOOP("rejects", "not finite");

constexpr double kNtPerMilligauss = 100.0;
constexpr double kNtPerGauss = 1e5;
/// HIGHRES_IMU fields_updated: bits 6, 7, 8 are xmag, ymag, zmag.
constexpr std::uint16_t kHighresMagUpdated = 0x1c0;

bool isMagnetometer(std::uint32_t id)
{
    return id == mavlink::kScaledImu || id == mavlink::kScaledImu2 || id == mavlink::kScaledImu3 ||
           id == mavlink::kRawImu || id == mavlink::kHighresImu;
}

Eigen::Vector3d vectorOf(const std::array<std::int16_t, 3>& v)
{
    return {double(v[0]), double(v[1]), double(v[2])};
}

/// The sender, as the summaries name it: "1/1" (system/component).
QString senderOf(const mavlink::Frame& f)
{
    return QStringLiteral("%1/%2").arg(int(f.systemId)).arg(int(f.componentId)); // notr
}

/// A float as the summaries write it: shortest exact, the same on every run.
QString number(double v)
{
    return QString::number(v, 'g', 9);
}

/// Text a vehicle sent, safe to show: controls become spaces.
QString shownText(const QByteArray& bytes)
{
    QString s = QString::fromUtf8(bytes);
    for (QChar& c : s) {
        if (safetext::isControl(c))
            c = QLatin1Char(' ');
    }
    return s;
}

} // namespace

MavlinkDecoder::MavlinkDecoder(const MavlinkSource& source)
    : m_source(source), m_sampleSystem(source.systemId), m_released(!source.holdUntilCorrected)
{
    m_frames.reserve(64);
}

void MavlinkDecoder::feed(QByteArrayView bytes, std::vector<DecodedSample>& samples,
                          std::vector<DeviceEvent>& events)
{
    m_frames.clear();
    m_parser.feed(bytes, m_frames);
    const std::vector<int>& sizes = m_parser.lastFrameSizes();
    for (std::size_t i = 0; i < m_frames.size(); ++i)
        handle(m_frames[i], sizes[i], samples, events);

    // The parser's counts are totals over the stream, so these are the same however it was cut:
    // a dropped frame is one reject, a run of noise between frames is one, the bytes are every
    // byte not in a good frame.
    for (; m_badCrcSeen < m_parser.badCrc(); ++m_badCrcSeen)
        m_rejects.add(QString::fromLatin1(kBadCrc), 0);
    for (; m_unknownSeen < m_parser.unknownIds(); ++m_unknownSeen)
        m_rejects.add(QString::fromLatin1(kUnknownId), 0);
    for (; m_noiseRunsSeen < m_parser.noiseRuns(); ++m_noiseRunsSeen)
        m_rejects.add(QString::fromLatin1(kBetweenFrames), 0);
    m_rejects.bytes += m_parser.skippedBytes() - m_skippedSeen;
    m_skippedSeen = m_parser.skippedBytes();
}

void MavlinkDecoder::handle(const mavlink::Frame& f, int wireSize,
                            std::vector<DecodedSample>& samples, std::vector<DeviceEvent>& events)
{
    if (isMagnetometer(f.messageId)) {
        magnetometer(f, wireSize, samples);
        return;
    }
    DeviceEvent e;
    e.kind = DeviceEvent::Kind::Mavlink;
    e.messageId = f.messageId;
    e.systemId = f.systemId;
    e.componentId = f.componentId;
    e.payload = f.payload;
    const QString from = senderOf(f);
    switch (f.messageId) {
    case mavlink::kHeartbeat: {
        const auto m = mavlink::Heartbeat::parse(f.payload);
        e.values = {double(m.type),       double(m.autopilot),    double(m.baseMode),
                    double(m.customMode), double(m.systemStatus), double(m.mavlinkVersion)};
        e.text = QStringLiteral("HEARTBEAT %1: type %2, autopilot %3, base mode %4, custom mode "
                                "%5, status %6, version %7") // notr
                     .arg(from)
                     .arg(int(m.type))
                     .arg(int(m.autopilot))
                     .arg(int(m.baseMode))
                     .arg(m.customMode)
                     .arg(int(m.systemStatus))
                     .arg(int(m.mavlinkVersion));
        noteHeartbeat(f, m);
        break;
    }
    case mavlink::kParamValue: {
        const auto m = mavlink::ParamValue::parse(f.payload);
        e.values = {double(m.paramValue), double(m.paramType), double(m.paramIndex),
                    double(m.paramCount)};
        // One arg() for all: a '%' in the name cannot take the place of what follows.
        e.text =
            QStringLiteral("PARAM_VALUE %1: %2 = %3 (type %4, index %5 of %6)") // notr
                .arg(from, shownText(m.paramId), number(m.paramValue), QString::number(m.paramType),
                     QString::number(m.paramIndex), QString::number(m.paramCount));
        break;
    }
    case mavlink::kCommandAck: {
        const auto m = mavlink::CommandAck::parse(f.payload);
        e.values = {double(m.command), double(m.result), double(m.progress),
                    double(m.resultParam2)};
        e.text = QStringLiteral("COMMAND_ACK %1: command %2, result %3, progress %4, param2 %5")
                     .arg(from) // notr
                     .arg(m.command)
                     .arg(int(m.result))
                     .arg(int(m.progress))
                     .arg(m.resultParam2);
        break;
    }
    case mavlink::kStatusText: {
        const auto m = mavlink::StatusText::parse(f.payload);
        e.values = {double(m.severity)};
        e.text = QStringLiteral("STATUSTEXT %1: [%2] %3") // notr
                     .arg(from)
                     .arg(int(m.severity))
                     .arg(shownText(m.text));
        break;
    }
    default:
        ++m_ignored; // a vehicle's other traffic: checked and passed over
        return;
    }
    events.push_back(std::move(e));
}

void MavlinkDecoder::magnetometer(const mavlink::Frame& f, int wireSize,
                                  std::vector<DecodedSample>& samples)
{
    Eigen::Vector3d raw;
    double scale = kNtPerMilligauss;
    bool fresh = true;
    switch (f.messageId) {
    case mavlink::kRawImu:
        raw = vectorOf(mavlink::RawImu::parse(f.payload).mag);
        scale = m_source.rawImuNtPerUnit;
        break;
    case mavlink::kHighresImu: {
        const auto m = mavlink::HighresImu::parse(f.payload);
        raw = {double(m.mag[0]), double(m.mag[1]), double(m.mag[2])};
        scale = kNtPerGauss;
        // A sender that fills fields_updated says when the magnetometer part is not new.
        fresh = m.fieldsUpdated == 0 || (m.fieldsUpdated & kHighresMagUpdated) != 0;
        break;
    }
    default:
        raw = vectorOf(mavlink::ScaledImu::parse(f.messageId, f.payload).mag);
        break;
    }
    const Eigen::Vector3d sent = raw * scale;

    auto seen = std::find_if(m_seen.begin(), m_seen.end(), [&](const ImuSeen& s) {
        return s.messageId == f.messageId && s.systemId == f.systemId &&
               s.componentId == f.componentId;
    });
    if (seen == m_seen.end()) {
        m_seen.push_back({f.messageId, f.systemId, f.componentId, 0, Eigen::Vector3d::Zero()});
        seen = std::prev(m_seen.end());
    }
    ++seen->count;
    seen->lastNt = sent;

    if (f.messageId != m_source.messageId) {
        ++m_ignored; // another compass, or the same one in another message
        return;
    }
    if (m_sampleSystem == 0)
        m_sampleSystem = f.systemId;
    if (f.systemId != m_sampleSystem || !fresh) {
        ++m_ignored; // another vehicle's, or a repeat of the last reading
        return;
    }
    if (!sent.allFinite()) {
        m_rejects.add(QString::fromLatin1(kNotFinite), wireSize);
        return;
    }
    if (!m_released) {
        ++m_held; // never mixed: a corrected stream does not begin with uncorrected samples
        return;
    }
    const Eigen::Vector3d nt = m_m * sent + m_b;
    if (!nt.allFinite()) {
        m_rejects.add(QString::fromLatin1(kNotFinite), wireSize);
        return;
    }
    samples.push_back({raw, nt});
}

void MavlinkDecoder::noteHeartbeat(const mavlink::Frame& f, const mavlink::Heartbeat& m)
{
    if (m.type == mavlink::kTypeGcs)
        return;
    if (m_source.systemId != 0 && f.systemId != m_source.systemId)
        return;
    const bool same =
        m_heartbeat && f.systemId == m_vehicleSystem && f.componentId == m_vehicleComponent;
    // A vehicle's gimbal or companion computer (autopilot "invalid") gives way to its autopilot.
    const bool better = !m_heartbeat || (m_heartbeat->autopilot == mavlink::kAutopilotInvalid &&
                                         m.autopilot != mavlink::kAutopilotInvalid);
    if (!same && !better)
        return;
    m_heartbeat = m;
    m_vehicleSystem = f.systemId;
    m_vehicleComponent = f.componentId;
}

void MavlinkDecoder::setCorrection(const Eigen::Matrix3d& m, const Eigen::Vector3d& b)
{
    m_m = m;
    m_b = b;
    m_released = true;
}

void MavlinkDecoder::release()
{
    m_m.setIdentity();
    m_b.setZero();
    m_released = true;
}

} // namespace magbench
