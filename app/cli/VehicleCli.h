#pragma once

#include "CliSupport.h"

#include "device/DeviceSession.h"
#include "device/VehicleLink.h"

namespace magbench {
struct CalibrationProfile;
}

namespace cli {

/// The options of a MAVLink link that record and write share: --compass, --gcs-system-id,
/// --imu-rate.
QList<QCommandLineOption> vehicleOptions();
/// They read; nullopt with *error for a value out of range. `compass` is the profile's when the
/// command line does not give one (0: none).
std::optional<magbench::VehicleLinkOptions> readVehicleOptions(const QCommandLineParser& parser,
                                                               int profileCompass, QString* error);
/// Says on stderr what the vehicle link finds: the vehicle and compass, its compasses, problems.
void sayVehicle(magbench::VehicleLink& vehicle);
/// "compass 1 (device id 97539, 1 250 frames), compass 2 (…)".
QString compassList(const magbench::VehicleLink& vehicle);

/// `write` to a flight controller over MAVLink: the profile's parameters by PARAM_SET, each
/// proved by read-back, with the vehicle's own |B| before and after. Exit 0 confirmed, 1 no
/// vehicle, 4 not confirmed (what was changed put back), 5 refused.
int writeToVehicle(const magbench::CalibrationProfile& profile, const QString& file,
                   const QCommandLineParser& parser, magbench::SessionOptions o);

} // namespace cli
