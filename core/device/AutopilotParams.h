#pragma once

#include "model/AffineModel.h"

#include <QString>
#include <QStringList>

#include <cstdint>
#include <map>
#include <optional>

namespace magbench {

/// The autopilots whose compass parameters MagBench writes (shared/docs/protocols.md §3).
enum class Autopilot { ArduPilot, Px4 };

/// Their parameters and how each firmware applies them, in one place: the exports, the write
/// over MAVLink and the undoing of a vehicle's correction all use these.
namespace autopilot {

constexpr double kNtPerMgauss = 100.0; ///< ArduPilot's unit
constexpr double kNtPerGauss = 1e5;    ///< PX4's unit
/// COMPASS_SCALE is applied only inside [COMPASS_MIN_SCALE_FACTOR, COMPASS_MAX_SCALE_FACTOR],
/// which differ between ArduPilot versions (1/1.5…1.5, 0.85…1.4); the parameter's documented
/// range ends at 1.3. A scale inside all of these works on every version.
constexpr double kArduScaleMin = 0.85;
constexpr double kArduScaleMax = 1.3;

/// "ardupilot", "px4".
QString key(Autopilot a);
std::optional<Autopilot> fromKey(const QString& key);
/// "ArduPilot", "PX4".
QString displayName(Autopilot a);

/// ArduPilot compass 1…3: COMPASS_<base><n>_<axis> ("OFS", 2, "X" → COMPASS_OFS2_X; compass 1
/// has no number); axis empty: COMPASS_<base><n> (COMPASS_SCALE2, COMPASS_DEV_ID3).
QString arduPilotName(const char* base, int compass, const char* axis = nullptr);
/// PX4 CAL_MAG<n>_<suffix>, n = 0…3.
QString px4Name(int instance, const char* suffix);

/// The parameter holding the compass's device id: COMPASS_DEV_ID[n] (ArduPilot compass 1…3) or
/// CAL_MAG<n>_ID (PX4 instance n = compass − 1).
QString deviceIdParameter(Autopilot a, int compass);
/// The parameters a calibration of that compass writes, without the device id.
QStringList correctionParameters(Autopilot a, int compass);

/// The correction the vehicle applies with these parameter values, as B_nT = A·(raw_nT − o):
/// ArduPilot B = M·s·(raw + OFS) (DIA 0 taken as 1, s = COMPASS_SCALE inside its valid range,
/// else 1); PX4 B = S·(raw − OFF), applied only when CAL_MAGn_ID is the compass's device id
/// (`deviceId`; identity otherwise). `values` are the parameters' numbers (an INT32 one as its
/// integer, however the autopilot packs it into PARAM_VALUE). nullopt with a reason when a
/// parameter is missing or the values are not finite or singular.
std::optional<AffineModel> vehicleCorrection(Autopilot a, int compass,
                                             const std::map<QString, double>& values,
                                             std::optional<std::uint32_t> deviceId,
                                             QString* why = nullptr);

} // namespace autopilot
} // namespace magbench
