#include "MavlinkVehicle.h"

#include <QtEndian>

#include <algorithm>
#include <cmath>

namespace magbench {
namespace {

namespace mav = mavlink;

constexpr std::uint8_t kResultUnsupported = 3; // MAV_RESULT_UNSUPPORTED
constexpr std::uint8_t kResultFailed = 4;      // MAV_RESULT_FAILED
constexpr std::uint8_t kStreamAll = 0;         // MAV_DATA_STREAM_ALL
constexpr std::uint8_t kBaseModeDisarmed = 81; // custom mode, stabilize, manual input enabled
constexpr std::uint8_t kStateStandby = 3;      // MAV_STATE_STANDBY
constexpr long long kHeartbeatMs = 1000;
constexpr long long kFloodMs = 20; // 50 Hz

template <class T> void put(QByteArray& b, T v)
{
    const T le = qToLittleEndian(v);
    b.append(reinterpret_cast<const char*>(&le), sizeof(T));
}
void putFloat(QByteArray& b, double v)
{
    put(b, mav::floatBits(static_cast<float>(v)));
}

/// A field in mgauss as the firmware casts its float to the message's int16 (toward zero),
/// clamped where a real one would wrap.
std::int16_t mgauss(double nt)
{
    return static_cast<std::int16_t>(std::clamp(std::trunc(nt / 100.0), -32768.0, 32767.0));
}

bool isTimed(std::uint32_t id)
{
    return id == mav::kHeartbeat || id == mav::kAttitude || id == mav::kGpsRawInt;
}
bool isImu(std::uint32_t id)
{
    return id == mav::kScaledImu || id == mav::kScaledImu2;
}

} // namespace

MavlinkVehicle::MavlinkVehicle(const VehicleConfig& config)
    : m_config(config), m_params(config.autopilot, config.start, config.px4MinChange),
      m_rng(config.seed ^ 0xc0a55)
{
    const bool flood = config.fault == VehicleFault::Flood;
    m_timed[mav::kHeartbeat] = {kHeartbeatMs, 0};
    m_timed[mav::kAttitude] = {flood ? kFloodMs : 0, 0};
    m_timed[mav::kGpsRawInt] = {flood ? kFloodMs : 0, 0};
    m_imu[mav::kScaledImu] = {std::max(0.0, config.imuRateHz), 0.0};
    m_imu[mav::kScaledImu2] = {std::max(0.0, config.imuRateHz), 0.0};
}

Eigen::Matrix3d MavlinkVehicle::secondCompassMatrix()
{
    Eigen::Matrix3d m;
    m << 1.03, 0.015, -0.01, //
        0.015, 0.97, 0.02,   //
        -0.01, 0.02, 1.01;
    return m;
}

Eigen::Vector3d MavlinkVehicle::secondCompassOffsetNt()
{
    return {350.0, -220.0, 180.0};
}

QByteArray MavlinkVehicle::banner() const
{
    return m_config.autopilot == Autopilot::ArduPilot ? QByteArray("ArduCopter V4.5.7 (5d5f3ad2)")
                                                      : QByteArray("PX4 v1.15.0"); // notr
}

std::optional<double> MavlinkVehicle::parameter(const QByteArray& name) const
{
    return m_params.value(name);
}

std::vector<QByteArray> MavlinkVehicle::parameterNames() const
{
    std::vector<QByteArray> names;
    for (int i = 0; i < m_params.count(); ++i)
        names.push_back(m_params.at(i).name);
    return names;
}

double MavlinkVehicle::messageRateHz(std::uint32_t id) const
{
    if (const auto imu = m_imu.find(id); imu != m_imu.end())
        return imu->second.rateHz;
    if (const auto t = m_timed.find(id); t != m_timed.end() && t->second.intervalMs > 0)
        return 1000.0 / static_cast<double>(t->second.intervalMs);
    return 0.0;
}

template <class M> QByteArray MavlinkVehicle::send(const M& message)
{
    return mav::encodeFrame(mav::frameOf(message, kSystemId, kComponentId, m_sequence++));
}

QByteArray MavlinkVehicle::sendPayload(std::uint32_t id, const QByteArray& payload)
{
    Frame f;
    f.sequence = m_sequence++;
    f.systemId = kSystemId;
    f.componentId = kComponentId;
    f.messageId = id;
    f.payload = payload;
    if (const mav::MessageInfo* info = mav::messageInfo(id))
        f.payload.resize(info->length, '\0'); // the extensions, zero
    return mav::encodeFrame(f);
}

bool MavlinkVehicle::addressedToUs(std::uint8_t system, std::uint8_t component) const
{
    return (system == 0 || system == kSystemId) && (component == 0 || component == kComponentId);
}

void MavlinkVehicle::applyRates(StreamControl& control)
{
    double fastest = 0.0;
    for (const auto& [id, s] : m_imu)
        fastest = std::max(fastest, s.rateHz);
    control.streaming = fastest > 0.0;
    if (fastest > 0.0)
        control.rateHz = fastest;
}

QByteArray MavlinkVehicle::onHostBytes(QByteArrayView bytes, StreamControl& control)
{
    applyRates(control);
    m_frames.clear();
    m_parser.feed(bytes, m_frames);
    QByteArray reply;
    for (const Frame& f : m_frames)
        reply += handle(f, control);
    return reply;
}

QByteArray MavlinkVehicle::handle(const Frame& f, StreamControl& control)
{
    switch (f.messageId) {
    case mav::kParamRequestList: {
        const auto r = mav::ParamRequestList::parse(f.payload);
        if (!addressedToUs(r.targetSystem, r.targetComponent))
            return {};
        QByteArray out;
        // ArduPilot: "requesting parameters is a convenient way to get extra information".
        if (m_config.autopilot == Autopilot::ArduPilot)
            out += bannerFrames();
        for (int i = 0; i < m_params.count(); ++i)
            out += paramValue(i, false);
        return out;
    }
    case mav::kParamRequestRead: {
        const auto r = mav::ParamRequestRead::parse(f.payload);
        if (!addressedToUs(r.targetSystem, r.targetComponent))
            return {};
        const int i = r.paramIndex >= 0 ? (r.paramIndex < m_params.count() ? r.paramIndex : -1)
                                        : m_params.indexOf(r.paramId);
        return i >= 0 ? paramValue(i, false) : QByteArray();
    }
    case mav::kParamSet: {
        const auto s = mav::ParamSet::parse(f.payload);
        if (!addressedToUs(s.targetSystem, s.targetComponent))
            return {};
        return onParamSet(s);
    }
    case mav::kCommandLong: {
        const auto c = mav::CommandLong::parse(f.payload);
        if (!addressedToUs(c.targetSystem, c.targetComponent))
            return {};
        return onCommand(c, f, control);
    }
    case mav::kRequestDataStream: {
        const auto r = mav::RequestDataStream::parse(f.payload);
        if (!addressedToUs(r.targetSystem, r.targetComponent))
            return {};
        if (r.streamId == kStreamAll || r.streamId == mav::kDataStreamRawSensors) {
            const double hz = r.startStop == 1 ? r.rateHz : 0.0;
            if (r.startStop <= 1) { // other values: ignored, as ArduPilot does
                setImuRate(mav::kScaledImu, hz, control);
                setImuRate(mav::kScaledImu2, hz, control);
            }
        }
        return {};
    }
    default:
        return {};
    }
}

QByteArray MavlinkVehicle::paramValue(int index, bool asSetReply)
{
    mav::ParamValue v;
    v.paramId = m_params.at(index).name;
    v.paramValue = m_params.wireValue(index);
    v.paramType = m_params.at(index).type;
    v.paramCount = static_cast<std::uint16_t>(m_params.count());
    // ArduPilot answers a PARAM_SET through send_parameter_value(): param_index −1.
    v.paramIndex = asSetReply && m_config.autopilot == Autopilot::ArduPilot
                       ? std::uint16_t(0xffff)
                       : static_cast<std::uint16_t>(index);
    return send(v);
}

QByteArray MavlinkVehicle::onParamSet(const mav::ParamSet& set)
{
    ParamSetSeen seen{set.paramId, set.paramValue, set.paramType, false};
    const int i = m_params.indexOf(set.paramId);
    if (i < 0) { // a name it does not have: ignored, as both firmwares do
        m_sets.push_back(seen);
        return {};
    }
    if (m_config.fault == VehicleFault::Refuses) {
        m_sets.push_back(seen);
        return paramValue(i, true); // the old value, kept
    }
    seen.stored =
        m_params.set(i, set.paramValue, set.paramType, m_config.fault == VehicleFault::Rounds);
    m_sets.push_back(seen);
    if (!seen.stored)
        return {};
    if (m_config.onParameterStored)
        m_config.onParameterStored(m_params.at(i).name, m_params.at(i).value);
    if (m_config.fault == VehicleFault::Silent)
        return {};
    return paramValue(i, true);
}

QByteArray MavlinkVehicle::onCommand(const mav::CommandLong& c, const Frame& f,
                                     StreamControl& control)
{
    mav::CommandAck ack;
    ack.command = c.command;
    ack.targetSystem = f.systemId;
    ack.targetComponent = f.componentId;
    ack.result = kResultUnsupported;
    if (c.command == mav::kCmdSetMessageInterval) {
        ack.result = kResultFailed;
        const double idValue = c.params[0], interval = c.params[1];
        const auto id = static_cast<std::uint32_t>(std::max(0.0, double(idValue)));
        if (std::isfinite(idValue) && std::isfinite(interval) && interval >= -1.0 &&
            idValue >= 0.0 && (isImu(id) || isTimed(id))) {
            ack.result = mav::kResultAccepted;
            if (isImu(id)) {
                const double hz = interval < 0    ? 0.0
                                  : interval == 0 ? m_config.imuRateHz
                                                  : 1e6 / interval;
                setImuRate(id, hz, control);
            } else {
                long long ms = 0;
                if (interval == 0) // the default
                    ms = id == mav::kHeartbeat                   ? kHeartbeatMs
                         : m_config.fault == VehicleFault::Flood ? kFloodMs
                                                                 : 0;
                else if (interval > 0)
                    ms = std::max(1LL, std::llround(interval / 1000.0));
                m_timed[id] = {ms, m_timeMs};
            }
        }
    }
    return send(ack);
}

void MavlinkVehicle::setImuRate(std::uint32_t id, double hz, StreamControl& control)
{
    m_imu[id].rateHz = std::isfinite(hz) ? std::max(0.0, hz) : 0.0;
    applyRates(control);
}

QByteArray MavlinkVehicle::statusText(const QByteArray& text, std::uint8_t severity)
{
    mav::StatusText s;
    s.severity = severity;
    s.text = text.left(50);
    return send(s);
}

QByteArray MavlinkVehicle::bannerFrames()
{
    QByteArray out = statusText(banner());
    if (m_config.autopilot == Autopilot::ArduPilot)
        out += statusText("Frame: QUAD/X"); // notr
    return out;
}

QByteArray MavlinkVehicle::heartbeat()
{
    mav::Heartbeat h;
    h.type = mav::kTypeQuadrotor;
    h.autopilot = m_config.autopilot == Autopilot::ArduPilot ? mav::kAutopilotArdupilotmega
                                                             : mav::kAutopilotPx4;
    h.baseMode = kBaseModeDisarmed;
    // ArduCopter: STABILIZE (0); PX4: main mode MANUAL (1) in bits 16–23.
    h.customMode = m_config.autopilot == Autopilot::ArduPilot ? 0u : (1u << 16);
    h.systemStatus = kStateStandby;
    return send(h);
}

QByteArray MavlinkVehicle::attitudeFrame()
{
    const Eigen::Matrix3d c = m_attitude.transpose(); // body → world (NED)
    QByteArray p;
    put(p, static_cast<std::uint32_t>(m_timeMs));
    putFloat(p, std::atan2(c(2, 1), c(2, 2)));               // roll
    putFloat(p, -std::asin(std::clamp(c(2, 0), -1.0, 1.0))); // pitch
    putFloat(p, std::atan2(c(1, 0), c(0, 0)));               // yaw
    putFloat(p, 0.0);
    putFloat(p, 0.0);
    putFloat(p, 0.0);
    return sendPayload(mav::kAttitude, p);
}

QByteArray MavlinkVehicle::gpsFrame()
{
    // Each firmware's simulator home: ArduPilot's CMAC field, PX4's Zurich.
    const bool ap = m_config.autopilot == Autopilot::ArduPilot;
    const std::int32_t alt = ap ? 584000 : 488000; // mm
    QByteArray p;
    put(p, static_cast<std::uint64_t>(m_timeMs) * 1000u);
    put(p, static_cast<std::int32_t>(ap ? -353632621 : 473977420)); // lat, degE7
    put(p, static_cast<std::int32_t>(ap ? 1491652374 : 85455940));  // lon
    put(p, alt);
    put(p, std::uint16_t(121));  // eph
    put(p, std::uint16_t(200));  // epv
    put(p, std::uint16_t(0));    // vel
    put(p, std::uint16_t(0));    // cog
    put(p, std::uint8_t(3));     // fix_type: 3D
    put(p, std::uint8_t(10));    // satellites_visible
    put(p, alt);                 // alt_ellipsoid
    put(p, std::uint32_t(1200)); // h_acc, mm
    put(p, std::uint32_t(2000)); // v_acc
    put(p, std::uint32_t(300));  // vel_acc
    put(p, std::uint32_t(0));    // hdg_acc
    return sendPayload(mav::kGpsRawInt, p);
}

QByteArray MavlinkVehicle::onPass(StreamControl& control)
{
    applyRates(control);
    m_params.sensorCycle(); // the sensors run at their own rate, streamed or not
    QByteArray out;
    for (auto& [id, t] : m_timed) {
        if (t.intervalMs <= 0)
            continue;
        for (int n = 0; t.dueMs <= m_timeMs && n < 5; ++n) {
            out += id == mav::kHeartbeat  ? heartbeat()
                   : id == mav::kAttitude ? attitudeFrame()
                                          : gpsFrame();
            t.dueMs += t.intervalMs;
        }
        if (t.dueMs <= m_timeMs) // after a stall: on from now, not a burst
            t.dueMs = m_timeMs + t.intervalMs;
    }
    if (!m_bannerSent) { // at boot, after the first heartbeat
        out += bannerFrames();
        m_bannerSent = true;
    }
    m_timeMs += kPassMs;
    return out;
}

QByteArray MavlinkVehicle::imuFrame(std::uint32_t id, const Eigen::Vector3d& fieldNt)
{
    mav::ScaledImu m;
    m.messageId = id;
    m.timeBootMs = static_cast<std::uint32_t>(m_timeMs);
    // At rest: the accelerometer reads −g (NED) in the body frame, in mG; no rotation rate.
    const Eigen::Vector3d acc = m_attitude * Eigen::Vector3d(0.0, 0.0, -1000.0);
    for (int a = 0; a < 3; ++a) {
        m.acc[a] = static_cast<std::int16_t>(std::lround(acc[a]));
        m.mag[a] = mgauss(fieldNt[a]);
    }
    m.temperature = 3500; // cdegC
    return send(m);
}

QByteArray MavlinkVehicle::sampleBytes(const SimSample& sample, StreamControl& control)
{
    applyRates(control);
    m_params.sensorCycle();
    if (sample.attitude)
        m_attitude = *sample.attitude;
    // Compass 2: the same true field (a replayed recording: its samples) through its own
    // errors, with noise of its own drawn every sample.
    const Eigen::Vector3d truth = sample.trueNt.value_or(sample.outputNt);
    Eigen::Vector3d raw2 = secondCompassMatrix() * truth + secondCompassOffsetNt();
    if (m_config.noiseNt > 0.0) {
        std::normal_distribution<double> n(0.0, m_config.noiseNt);
        for (int a = 0; a < 3; ++a)
            raw2[a] += n(m_rng);
    }
    QByteArray out;
    const double tick = std::max(1e-9, control.rateHz);
    for (auto& [id, s] : m_imu) {
        if (s.rateHz <= 0.0)
            continue;
        s.phase += s.rateHz / tick;
        if (s.phase < 1.0 - 1e-9)
            continue;
        s.phase = std::min(1.0, s.phase - 1.0); // due every 1/rate, never in a burst
        const int compass = id == mav::kScaledImu ? 0 : 1;
        out += imuFrame(id, m_params.corrected(compass, compass == 0 ? sample.outputNt : raw2));
    }
    return out;
}

} // namespace magbench
