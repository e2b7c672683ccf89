#pragma once

#include "model/AffineModel.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <optional>
#include <vector>

namespace magbench {

struct CalibrationProfile;

/// The symmetric form of an affine correction: A = R·S (polar decomposition) with S symmetric
/// positive-definite, so |S·x| = |A·x| for every x; the output of S is that of A rotated by Rᵀ.
struct SymmetricEquivalent
{
    AffineModel model;        ///< S and the same offset (nT)
    Eigen::Matrix3d rotation; ///< R, orthogonal: A = R·S
    bool wasSymmetric;        ///< A was symmetric positive-definite already (S = A, R = I)
};

/// S = sqrt(AᵀA) and R = A·S⁻¹; nullopt (and a message) for a non-finite or singular matrix.
std::optional<SymmetricEquivalent> symmetricEquivalent(const AffineModel& model,
                                                       QString* error = nullptr);

/// The firmwares a profile can be exported to.
enum class ExportFormat { MotionCal, ArduPilot, Px4, CHeader, Json };

/// "motioncal", "ardupilot", "px4", "c-header", "json".
QString formatName(ExportFormat format);
/// The format of a name formatName() gives; nullopt for any other.
std::optional<ExportFormat> formatFromName(const QString& name);
/// Every format's name, in enum order.
QStringList formatNames();

/// Where in the firmware the calibration goes.
struct ExportOptions
{
    /// ArduPilot compass 1..3 (COMPASS_OFS_, OFS2_, OFS3_; default 1); PX4 n = 0..3 (CAL_MAGn_;
    /// default 0). Other formats ignore it.
    std::optional<int> instance;
    /// The compass's device id: PX4's CAL_MAGn_ID (required: PX4 binds a calibration to the
    /// sensor by it), ArduPilot's COMPASS_DEV_ID[n] line in the .param file (when given). When
    /// not given, the profile's vehicle compass (profile.vehicle) gives it.
    std::optional<std::uint32_t> deviceId;
};

/// One firmware parameter of a calibration, as written to a file or sent over MAVLink.
struct FirmwareParameter
{
    QString name;
    double value = 0.0;
    std::uint8_t type = 9; ///< MAV_PARAM_TYPE: 9 REAL32, 6 INT32
};

/// The options' problem for this format (an instance out of range); empty when they fit.
QString optionsError(ExportFormat format, const ExportOptions& options);

/// A file for the firmware, or why there is none.
struct ExportResult
{
    bool ok = false;
    QString error;
    QByteArray bytes;
    QStringList notes; ///< the frame the firmware's output is in, range warnings
    /// ArduPilot and PX4: the parameters the file holds, in its order (the device id too).
    std::vector<FirmwareParameter> parameters;
};

/// The profile written for the firmware; a profile with non-finite numbers or a singular matrix
/// gives ok = false and a message.
ExportResult exportProfile(const CalibrationProfile& profile, ExportFormat format,
                           const ExportOptions& options = {});

} // namespace magbench
