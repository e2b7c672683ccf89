#pragma once

#include "device/AutopilotParams.h"
#include "device/Mavlink.h"
#include "device/Protocol.h"
#include "device/VehicleCompass.h"

#include <QObject>
#include <QTimer>

#include <map>
#include <optional>
#include <set>
#include <vector>

namespace magbench {

class DeviceSession;
struct SessionOptions;
class MavlinkDecoder;

/// How MagBench appears to a vehicle, and what it asks of it.
struct VehicleLinkOptions
{
    std::uint8_t systemId = 255;    ///< MagBench's own MAVLink system id (a setting)
    std::uint8_t componentId = 190; ///< MAV_COMP_ID_MISSIONPLANNER, as ground stations use
    int compass = 1;                ///< 1…3: SCALED_IMU, SCALED_IMU2, SCALED_IMU3
    int imuRateHz = 50;             ///< asked for by SET_MESSAGE_INTERVAL and REQUEST_DATA_STREAM
    int paramTimeoutMs = 1000;      ///< per PARAM_REQUEST_READ, before it is asked again
    int paramAttempts = 3;          ///< asks per parameter before it counts as not there
};

/// A parameter's value as the vehicle last said it.
struct VehicleParameter
{
    double value = 0.0;      ///< the number (an INT32 one as its integer)
    std::uint32_t bits = 0;  ///< param_value's float bits as sent
    std::uint8_t type = 0;   ///< MAV_PARAM_TYPE
    std::uint64_t heard = 0; ///< increases with every PARAM_VALUE of it
};

/// MagBench as a MAVLink ground station on a DeviceSession whose protocol is MAVLink: it sends a
/// HEARTBEAT every second, asks for the compass's IMU stream, identifies the autopilot from the
/// vehicle's HEARTBEAT, reads the compasses' device ids and the chosen compass's calibration
/// parameters, and then tells the decoder how to undo the vehicle's own correction, so that the
/// samples are the sensor's field (the decoder holds them back until then; when the parameters
/// cannot be read they go out as the vehicle reports them, and that is said). Inert on any
/// other protocol.
class VehicleLink : public QObject
{
    Q_OBJECT

public:
    VehicleLink(DeviceSession& session, const VehicleLinkOptions& options = {},
                QObject* parent = nullptr);

    /// Sets a session's MAVLink source to the compass's message and holds samples until the
    /// vehicle's correction is known. Call before DeviceSession::start.
    static void prepare(SessionOptions& options, int compass);
    /// The message id of compass 1…3 (26, 116, 129).
    static std::uint32_t compassMessage(int compass);

    const VehicleLinkOptions& options() const { return m_options; }
    bool active() const { return m_active; }
    std::optional<Autopilot> autopilot() const { return m_autopilot; }
    /// The compass being calibrated, once the vehicle and its device id are known.
    std::optional<VehicleCompass> compass() const { return m_compass; }
    /// "ArduPilot Copter, compass 1 (device id 97539) over MAVLink at 115 200 baud"; while
    /// looking, what it waits for.
    QString summary() const;
    /// What the samples are, in units: "SCALED_IMU's magnetometer in mgauss (1 mgauss = 100 nT),
    /// with the vehicle's own correction taken off" (or left in, when it could not be read).
    QString unitsNote() const;
    /// The vehicle's correction of the compass as found (B = A·(raw − o) in nT), once read.
    std::optional<AffineModel> asFound() const { return m_asFound; }
    /// The correction the vehicle applies now, as its latest PARAM_VALUEs say (after a write,
    /// the new one: the decoder undoes it from the moment the vehicle reports it).
    std::optional<AffineModel> correction() const { return m_correction; }
    /// The firmware's version as its STATUSTEXT said it ("ArduCopter V4.5.7 …"), if it did.
    QString firmware() const { return m_firmware; }

    /// A compass the vehicle has: by its IMU message, or by a device id parameter.
    struct Compass
    {
        int number = 1;
        long long frames = 0;       ///< its IMU messages heard
        std::uint32_t deviceId = 0; ///< 0: none (the vehicle has no such compass) or not read
        bool deviceIdKnown = false;
    };
    std::vector<Compass> compasses() const;

    const std::map<QString, VehicleParameter>& parameters() const { return m_params; }
    std::uint8_t vehicleSystemId() const { return m_vehicleSystem; }
    std::uint8_t vehicleComponentId() const { return m_vehicleComponent; }

    /// Asks the vehicle for a parameter (PARAM_REQUEST_READ by name).
    void requestParameter(const QString& name);
    /// Sends PARAM_SET: a REAL32 as the float, an INT32 as this autopilot packs it (PX4 its
    /// bytes, ArduPilot the number).
    void setParameter(const QString& name, double value, std::uint8_t type);
    /// The float bits a PARAM_SET/PARAM_VALUE carries for this value and type on this autopilot.
    std::uint32_t packedBits(double value, std::uint8_t type) const;

Q_SIGNALS:
    /// The vehicle, its compass and the correction as found are known (or as much as could be).
    void identified(const QString& summary);
    void parameterReceived(const QString& name, const magbench::VehicleParameter& value);
    /// Something the technician must know: a vehicle that is not ArduPilot or PX4, parameters
    /// that could not be read (samples then as the vehicle reports them), a STATUSTEXT warning.
    void problem(const QString& message);
    void statusText(int severity, const QString& text);

private:
    void onProtocol(Protocol p);
    void onEvent(const DeviceEvent& event);
    void onHeartbeatTimer();
    void onReadTimer();
    void send(const mavlink::Frame& frame);
    template <class M> void sendMessage(const M& message)
    {
        send(mavlink::frameOf(message, m_options.systemId, m_options.componentId, m_sequence++));
    }
    void requestStreams();
    void startReading();
    void finishReading();
    void followCorrection();
    MavlinkDecoder* decoder() const;

    DeviceSession& m_session;
    VehicleLinkOptions m_options;
    bool m_active = false;
    QTimer m_heartbeat, m_read;
    std::uint8_t m_sequence = 0;
    std::optional<Autopilot> m_autopilot;
    int m_vehicleType = 0;
    std::uint8_t m_vehicleSystem = 0, m_vehicleComponent = 0;
    std::map<QString, VehicleParameter> m_params;
    std::uint64_t m_heardCount = 0;
    std::map<QString, int> m_asked; ///< parameters being read, with the asks so far
    std::set<QString> m_absent;     ///< parameters the vehicle did not answer for
    bool m_reading = false, m_identified = false;
    std::optional<VehicleCompass> m_compass;
    std::optional<AffineModel> m_asFound, m_correction;
    QString m_firmware;
    int m_heartbeatsSent = 0;
};

} // namespace magbench

Q_DECLARE_METATYPE(magbench::VehicleParameter)
