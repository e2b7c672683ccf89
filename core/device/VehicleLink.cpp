#include "device/VehicleLink.h"

#include "device/DeviceSession.h"
#include "device/MavlinkDecoder.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace magbench {

namespace {

/// How long a MAVLink stream may go without a vehicle's HEARTBEAT before its samples are let
/// through as sent (a plain MAVLink stream, no autopilot to ask).
constexpr int kHeartbeatWaitMs = 3000;

bool isInteger(std::uint8_t type)
{
    return type >= 1 && type <= 8;
}

} // namespace

VehicleLink::VehicleLink(DeviceSession& session, const VehicleLinkOptions& options, QObject* parent)
    : QObject(parent), m_session(session), m_options(options)
{
    qRegisterMetaType<magbench::VehicleParameter>("magbench::VehicleParameter");
    m_options.compass = std::clamp(m_options.compass, 1, 3);
    m_heartbeat.setInterval(1000);
    connect(&m_heartbeat, &QTimer::timeout, this, &VehicleLink::onHeartbeatTimer);
    m_read.setInterval(std::max(50, m_options.paramTimeoutMs));
    connect(&m_read, &QTimer::timeout, this, &VehicleLink::onReadTimer);
    connect(&session, &DeviceSession::protocolChosen, this,
            [this](Protocol p, const QString&) { onProtocol(p); });
    connect(&session, &DeviceSession::eventReceived, this, &VehicleLink::onEvent);
    connect(&session, &DeviceSession::stateChanged, this, [this](LinkState s, const QString&) {
        if (m_active && s == LinkState::Open)
            requestStreams(); // a reconnect: the vehicle may have been reset meanwhile
    });
}

void VehicleLink::prepare(SessionOptions& options, int compass)
{
    options.mavlink.messageId = compassMessage(compass);
    options.mavlink.holdUntilCorrected = true;
}

std::uint32_t VehicleLink::compassMessage(int compass)
{
    return compass == 2 ? mavlink::kScaledImu2
                        : (compass == 3 ? mavlink::kScaledImu3 : mavlink::kScaledImu);
}

MavlinkDecoder* VehicleLink::decoder() const
{
    return dynamic_cast<MavlinkDecoder*>(m_session.decoder());
}

void VehicleLink::onProtocol(Protocol p)
{
    m_active = p == Protocol::Mavlink;
    if (!m_active) {
        m_heartbeat.stop();
        return;
    }
    m_heartbeat.start();
    onHeartbeatTimer();
    requestStreams();
    QTimer::singleShot(kHeartbeatWaitMs, this, [this] {
        MavlinkDecoder* d = decoder();
        if (!m_active || m_autopilot || !d || d->released())
            return;
        d->release();
        Q_EMIT problem(tr("No vehicle HEARTBEAT in %1 s: this MAVLink stream has no autopilot "
                          "to ask for its compass parameters, so its samples are taken as sent.")
                           .arg(kHeartbeatWaitMs / 1000));
    });
}

void VehicleLink::send(const mavlink::Frame& frame)
{
    const QByteArray bytes = mavlink::encodeFrame(frame);
    if (!bytes.isEmpty() && portOpen(m_session.link().state()))
        m_session.link().write(bytes);
}

void VehicleLink::onHeartbeatTimer()
{
    mavlink::Heartbeat hb;
    hb.type = mavlink::kTypeGcs;
    hb.autopilot = mavlink::kAutopilotInvalid;
    hb.systemStatus = 4; // MAV_STATE_ACTIVE
    sendMessage(hb);
    // Until the stream comes, ask again every few seconds (a vehicle still booting).
    if (++m_heartbeatsSent % 5 == 0) {
        const MavlinkDecoder* d = decoder();
        const bool streaming =
            d && std::any_of(d->imuSeen().begin(), d->imuSeen().end(), [&](const auto& s) {
                return s.messageId == compassMessage(m_options.compass);
            });
        if (!streaming)
            requestStreams();
    }
}

void VehicleLink::requestStreams()
{
    const std::uint8_t target = m_vehicleSystem ? m_vehicleSystem : 1;
    const float intervalUs = 1e6f / static_cast<float>(std::max(1, m_options.imuRateHz));
    for (const std::uint32_t id :
         {std::uint32_t(mavlink::kScaledImu), std::uint32_t(mavlink::kScaledImu2),
          std::uint32_t(mavlink::kScaledImu3)}) {
        mavlink::CommandLong c;
        c.targetSystem = target;
        c.targetComponent = m_vehicleComponent ? m_vehicleComponent : 1;
        c.command = mavlink::kCmdSetMessageInterval;
        c.params[0] = static_cast<float>(id);
        c.params[1] = intervalUs;
        sendMessage(c);
    }
    // Older ArduPilot answers only the stream groups.
    mavlink::RequestDataStream r;
    r.targetSystem = target;
    r.targetComponent = m_vehicleComponent ? m_vehicleComponent : 1;
    r.streamId = mavlink::kDataStreamRawSensors;
    r.rateHz = static_cast<std::uint16_t>(std::clamp(m_options.imuRateHz, 1, 1000));
    r.startStop = 1;
    sendMessage(r);
}

std::uint32_t VehicleLink::packedBits(double value, std::uint8_t type) const
{
    if (isInteger(type) && m_autopilot == Autopilot::Px4) {
        // PX4 packs an integer's bytes into param_value (MAV_PROTOCOL_CAPABILITY_PARAM_ENCODE_
        // BYTEWISE); ArduPilot sends the number as a float (C cast).
        const double v = std::isfinite(value) ? std::clamp(value, -2147483648.0, 4294967295.0) : 0;
        return v < 0 ? static_cast<std::uint32_t>(static_cast<std::int32_t>(v))
                     : static_cast<std::uint32_t>(v);
    }
    return mavlink::floatBits(static_cast<float>(value));
}

void VehicleLink::requestParameter(const QString& name)
{
    mavlink::ParamRequestRead r;
    r.targetSystem = m_vehicleSystem;
    r.targetComponent = m_vehicleComponent;
    r.paramId = name.toLatin1().left(16);
    r.paramIndex = -1;
    sendMessage(r);
}

void VehicleLink::setParameter(const QString& name, double value, std::uint8_t type)
{
    mavlink::ParamSet s;
    s.targetSystem = m_vehicleSystem;
    s.targetComponent = m_vehicleComponent;
    s.paramId = name.toLatin1().left(16);
    s.paramValue = mavlink::floatOfBits(packedBits(value, type));
    s.paramType = type;
    sendMessage(s);
}

void VehicleLink::onEvent(const DeviceEvent& event)
{
    if (event.kind != DeviceEvent::Kind::Mavlink)
        return;
    if (event.messageId == mavlink::kHeartbeat) {
        const auto hb = mavlink::Heartbeat::parse(event.payload);
        if (hb.type == mavlink::kTypeGcs || hb.autopilot == mavlink::kAutopilotInvalid)
            return; // another ground station, or a component that is no autopilot
        if (m_vehicleSystem == 0) {
            m_vehicleSystem = event.systemId;
            m_vehicleComponent = event.componentId;
            requestStreams(); // now to the vehicle by its id
        }
        if (event.systemId != m_vehicleSystem || m_autopilot || m_identified)
            return;
        m_vehicleType = hb.type;
        if (hb.autopilot == mavlink::kAutopilotArdupilotmega)
            m_autopilot = Autopilot::ArduPilot;
        else if (hb.autopilot == mavlink::kAutopilotPx4)
            m_autopilot = Autopilot::Px4;
        if (!m_autopilot) {
            m_identified = true;
            if (MavlinkDecoder* d = decoder())
                d->release();
            Q_EMIT problem(tr("The vehicle's autopilot (MAV_AUTOPILOT %1) is neither ArduPilot "
                              "nor PX4: its compass parameters are not known to MagBench, so the "
                              "samples are taken as it sends them and nothing can be written.")
                               .arg(hb.autopilot));
            return;
        }
        startReading();
        return;
    }
    if (event.messageId == mavlink::kParamValue) {
        if (m_vehicleSystem != 0 && event.systemId != m_vehicleSystem)
            return;
        const auto pv = mavlink::ParamValue::parse(event.payload);
        const QString name = QString::fromLatin1(pv.paramId);
        VehicleParameter p;
        p.bits = mavlink::floatBits(pv.paramValue);
        p.type = pv.paramType;
        if (isInteger(pv.paramType) && m_autopilot == Autopilot::Px4)
            p.value = pv.paramType == 5 ? double(p.bits) // UINT32
                                        : double(static_cast<std::int32_t>(p.bits));
        else
            p.value = pv.paramValue;
        p.heard = ++m_heardCount;
        m_params[name] = p;
        m_absent.erase(name);
        Q_EMIT parameterReceived(name, p);
        if (m_reading && m_asked.erase(name) && m_asked.empty())
            finishReading();
        else if (m_asFound && m_autopilot &&
                 autopilot::correctionParameters(*m_autopilot, m_options.compass).contains(name))
            followCorrection(); // a write: what the vehicle applies now is undone from now on
        return;
    }
    if (event.messageId == mavlink::kStatusText) {
        const auto st = mavlink::StatusText::parse(event.payload);
        const QString text = QString::fromUtf8(st.text);
        if (m_firmware.isEmpty() &&
            (text.startsWith(QLatin1String("Ardu")) || text.startsWith(QLatin1String("PX4"))))
            m_firmware = text;
        Q_EMIT statusText(st.severity, text);
    }
}

void VehicleLink::startReading()
{
    m_reading = true;
    m_asked.clear();
    QStringList names;
    for (int c = 1; c <= 3; ++c)
        names << autopilot::deviceIdParameter(*m_autopilot, c);
    names << autopilot::correctionParameters(*m_autopilot, m_options.compass);
    for (const QString& n : names) {
        m_asked[n] = 1;
        requestParameter(n);
    }
    m_read.start();
}

void VehicleLink::onReadTimer()
{
    for (auto it = m_asked.begin(); it != m_asked.end();) {
        if (it->second >= m_options.paramAttempts) {
            m_absent.insert(it->first);
            it = m_asked.erase(it);
            continue;
        }
        ++it->second;
        requestParameter(it->first);
        ++it;
    }
    if (m_asked.empty())
        finishReading();
}

void VehicleLink::finishReading()
{
    m_read.stop();
    m_reading = false;
    m_identified = true;
    const Autopilot a = *m_autopilot;
    VehicleCompass c;
    c.autopilot = a;
    c.vehicleType = vehicleTypeName(m_vehicleType);
    c.compass = m_options.compass;
    c.systemId = m_vehicleSystem;
    std::optional<std::uint32_t> id;
    if (const auto it = m_params.find(autopilot::deviceIdParameter(a, c.compass));
        it != m_params.end() && std::isfinite(it->second.value) && it->second.value != 0) {
        id = static_cast<std::uint32_t>(static_cast<std::int64_t>(it->second.value));
        c.deviceId = *id;
    }
    std::map<QString, double> values;
    for (const auto& [name, p] : m_params)
        values[name] = p.value;
    for (const QString& name : autopilot::correctionParameters(a, c.compass))
        if (const auto it = values.find(name); it != values.end() && std::isfinite(it->second))
            c.asFoundParameters[name] = it->second;
    m_compass = c;
    QString why;
    m_asFound = autopilot::vehicleCorrection(a, c.compass, values, id, &why);
    m_correction = m_asFound;
    if (MavlinkDecoder* d = decoder()) {
        if (m_asFound)
            d->setCorrection(m_asFound->matrix().inverse(), m_asFound->offset());
        else
            d->release();
    }
    if (!m_asFound)
        Q_EMIT problem(tr("The correction %1 applies to compass %2 could not be read (%3): its "
                          "samples are taken as the vehicle reports them, with that correction "
                          "in them.")
                           .arg(autopilot::displayName(a))
                           .arg(c.compass)
                           .arg(why));
    if (c.deviceId == 0)
        Q_EMIT problem(tr("The vehicle did not give compass %1's device id (%2): a calibration "
                          "of it cannot be tied to its sensor.")
                           .arg(c.compass)
                           .arg(autopilot::deviceIdParameter(a, c.compass)));
    m_session.addRecordingNote(c.recordingNote());
    Q_EMIT identified(summary());
}

void VehicleLink::followCorrection()
{
    std::map<QString, double> values;
    for (const auto& [name, p] : m_params)
        values[name] = p.value;
    std::optional<std::uint32_t> id;
    if (m_compass && m_compass->deviceId != 0)
        id = m_compass->deviceId;
    const auto now = autopilot::vehicleCorrection(*m_autopilot, m_options.compass, values, id);
    MavlinkDecoder* d = decoder();
    if (!now || !d)
        return;
    m_correction = now;
    d->setCorrection(now->matrix().inverse(), now->offset());
}

QString VehicleLink::summary() const
{
    const QString baud = DeviceSession::grouped(m_session.baud());
    if (!m_active)
        return {};
    if (!m_autopilot)
        return tr("MAVLink at %1 baud: waiting for the vehicle's HEARTBEAT").arg(baud);
    if (!m_compass)
        return tr("%1 over MAVLink at %2 baud: reading its compass parameters")
            .arg(autopilot::displayName(*m_autopilot), baud);
    return tr("%1 over MAVLink at %2 baud").arg(m_compass->describe(), baud);
}

QString VehicleLink::unitsNote() const
{
    const char* const names[] = {"SCALED_IMU", "SCALED_IMU2", "SCALED_IMU3"}; // notr
    const QString message = QLatin1String(names[m_options.compass - 1]);
    return m_asFound ? tr("%1's magnetometer in mgauss (1 mgauss = 100 nT), with the vehicle's "
                          "own correction taken off: the sensor's field")
                           .arg(message)
                     : tr("%1's magnetometer in mgauss (1 mgauss = 100 nT), as the vehicle "
                          "reports it")
                           .arg(message);
}

std::vector<VehicleLink::Compass> VehicleLink::compasses() const
{
    std::vector<Compass> out;
    const MavlinkDecoder* d = decoder();
    for (int n = 1; n <= 3; ++n) {
        Compass c;
        c.number = n;
        if (d)
            for (const auto& s : d->imuSeen())
                if (s.messageId == compassMessage(n))
                    c.frames += s.count;
        if (m_autopilot) {
            const auto it = m_params.find(autopilot::deviceIdParameter(*m_autopilot, n));
            if (it != m_params.end() && std::isfinite(it->second.value)) {
                c.deviceIdKnown = true;
                c.deviceId =
                    static_cast<std::uint32_t>(static_cast<std::int64_t>(it->second.value));
            }
        }
        if (c.frames > 0 || c.deviceId != 0)
            out.push_back(c);
    }
    return out;
}

} // namespace magbench
