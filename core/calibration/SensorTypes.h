#pragma once

#include "analysis/QualityGates.h"

#include <QString>

#include <optional>
#include <vector>

namespace magbench {

/// One magnetometer of the catalogue (resources/sensor-types.json, docs/sensor-types.md): its
/// datasheet's full-scale range, resolution and RMS noise, in nT, and where they come from.
struct SensorType
{
    QString id;   ///< "hmc5883l", …, "fluxgate"
    QString name; ///< "Honeywell HMC5883L"
    std::optional<double> rangeNt, resolutionNt, noiseNt; ///< none: not known (or the user's)
    QString setting; ///< the range and mode the figures are for
    QString source;  ///< the datasheet cited
    QString url;
};

namespace sensortypes {

/// The largest hard-iron offset a calibration may leave, as a share of the sensor's range: a
/// quarter leaves three quarters of the range for the field and what moves it.
constexpr double kOffsetShareOfRange = 0.25;
/// The residual rms may be this many times the sensor's own noise (or two of its steps, for a
/// sensor whose resolution is coarser than its noise).
constexpr double kResidualPerNoise = 5.0;
constexpr double kResidualPerStep = 2.0;

/// The catalogue, as built into MagBench, in its order.
const std::vector<SensorType>& catalogue();
/// The type of an id (case-insensitive), or nullptr.
const SensorType* find(const QString& id);
/// The ids, for messages and help.
QStringList ids();

/// The gates a calibration of this type is judged by, from `generic` (the thresholds given):
/// the largest offset at most kOffsetShareOfRange of the range, the residual rms at most
/// kResidualPerNoise × its noise (or kResidualPerStep × its resolution, if larger), the field
/// within the range. A range or noise the catalogue does not give leaves that gate generic;
/// `userRangeNt` is the range of a "fluxgate (user range)". `basis` says what was done, for the
/// summary and the certificate (language shown).
GateThresholds thresholdsFor(const SensorType& type, const GateThresholds& generic,
                             std::optional<double> userRangeNt, QString* basis);
/// What the gates are when no type is given: "generic gates (no sensor type)".
QString genericBasis();

} // namespace sensortypes
} // namespace magbench
