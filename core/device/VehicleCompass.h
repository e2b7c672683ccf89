#pragma once

#include "device/AutopilotParams.h"

#include <QJsonObject>
#include <QString>

#include <cstdint>
#include <map>
#include <optional>

namespace magbench {

/// Which compass of which flight controller a recording and its profile come from: what the
/// write over MAVLink and the .param/.params exports check a profile against.
struct VehicleCompass
{
    Autopilot autopilot = Autopilot::ArduPilot;
    /// From HEARTBEAT's type: "Copter", "Plane", "Rover", "Sub", or "vehicle".
    QString vehicleType;
    int compass = 1;            ///< 1…3 (SCALED_IMU, SCALED_IMU2, SCALED_IMU3)
    std::uint32_t deviceId = 0; ///< COMPASS_DEV_ID* / CAL_MAG*_ID; 0: not known
    int systemId = 1;           ///< the vehicle's MAVLink system id
    /// The compass's calibration parameters as the vehicle held them when it was recorded (its
    /// as found): name → value. At most 32, names of at most 16 of A–Z, 0–9 and _.
    std::map<QString, double> asFoundParameters;

    /// "ArduPilot Copter, compass 1 (device id 97539)".
    QString describe() const;
    /// {"autopilot", "vehicle_type", "compass", "device_id", "system_id",
    /// "as_found_parameters"}.
    QJsonObject toJson() const;
    /// nullopt with a reason for anything else (a wrong type, a compass not 1…3, …).
    static std::optional<VehicleCompass> fromJson(const QJsonObject& o, QString* error);

    /// The recording's note for it ("vehicle: {…}", DeviceSession::addRecordingNote).
    QString recordingNote() const;
    /// The note read back from a recording (the first 64 lines are looked at); nullopt when the
    /// recording has none, or with *error set when it has a note that does not read.
    static std::optional<VehicleCompass> fromRecording(const QString& csvPath, QString* error);

    bool operator==(const VehicleCompass&) const = default;
};

/// The MAVLink vehicle type's word: 1 Plane, 2/3/4/13/14/15 Copter, 10/11 Rover, 12 Sub.
QString vehicleTypeName(int mavType);

} // namespace magbench
