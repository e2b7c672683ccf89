#pragma once

#include "calibration/AsFound.h"
#include "device/VehicleCompass.h"
#include "io/Limits.h"
#include "model/AffineModel.h"

#include <QDateTime>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace magbench {

struct CalibrationResult;
struct InputUnits;

/// A saved calibration: what the sensor needs (B = matrix·(raw_nT − offset_nT)) and what a
/// calibration lab needs to trust it. Versioned JSON, "format": "magbench-profile".
struct CalibrationProfile
{
    static constexpr int kVersion = 2; ///< version 1 files are read and migrated

    /// What no magnetometer's calibration can be, refused on reading (docs/profile-format.md).
    static constexpr double kMaxOffsetNt = limits::kMaxOffsetNt;
    static constexpr double kMinScale = 1e-3, kMaxScale = 1e3;     ///< the matrix's singular values
    static constexpr double kMinNtPerUnit = limits::kMinNtPerUnit; ///< units of the raw input
    static constexpr double kMaxNtPerUnit = limits::kMaxNtPerUnit;
    static constexpr double kMaxFieldNt = limits::kMaxFieldNt; ///< the reference field
    static constexpr qint64 kMaxFileBytes = limits::kMaxProfileBytes;

    /// This calibration's own id (a UUID, made once when it is fitted): what the shared history
    /// files it under, so that a profile sent twice (a queue resent after an outage) is stored
    /// once. Empty in profiles before it (stableId() then stands in).
    QString profileId;
    QString sensorId;
    /// The magnetometer's type in the catalogue (docs/sensor-types.md); empty when not given.
    QString sensorType;
    /// How the sensor read on this calibration's samples with the calibration it came in with
    /// (the history's), and with this one (ISO/IEC 17025 §7.8): none when not known.
    std::optional<AsFound> asFound;
    std::optional<SensorReading> asLeft;
    QString operatorName; ///< who calibrated; empty when not given
    QString bench;        ///< the bench it was calibrated on (bench settings); empty when not given
    QString lot;          ///< the production lot the sensor belongs to; empty when not given
    /// What became of the sensor: empty (kept), or "rejected" when the operator rejected it at
    /// a FAIL (line mode): recorded so that the lot's statistics count it.
    QString disposition;
    /// The flight controller's compass it was recorded from (over MAVLink); none otherwise.
    std::optional<VehicleCompass> vehicle;
    QDateTime created;
    QString model; ///< "offset", "scale", "paper9", "affine12"
    /// How its samples were weighed: "equal", or "balanced" over orientations (SampleWeights.h);
    /// profiles before issue 21 were all "equal".
    QString weighting = QStringLiteral("equal");
    QString inputUnits = QStringLiteral("nT"); ///< of the raw numbers the device sends
    double inputNtPerUnit = 1.0;
    double referenceFieldNt = 0.0;
    QString referenceSource; ///< "given", "wmm:…", or "unknown (scale not absolute)"
    AffineModel correction;  ///< in nT

    QStringList parameterNames;
    std::vector<double> parameters, sigma;

    QJsonObject correlation; ///< {"names", "matrix"} of the parameters
    QJsonObject quality;     ///< residual, coverage, samples, identifiability, gates
    QString software = QStringLiteral("magbench " MAGBENCH_VERSION);
    /// The recording the calibration came from (a path, absolute when known); empty when the
    /// samples were not kept.
    QString recording;
    /// The recording's SHA-256 (hex) over its first recordingBytes bytes, which hold its first
    /// recordingSamples samples: what the calibration was made from, checkable while the file
    /// grows (a live session's flight recording). Empty / 0 when not known.
    QString recordingSha256;
    qint64 recordingBytes = 0;
    long long recordingSamples = 0;
    /// The version this profile was read from when older than kVersion (migrated on reading,
    /// saved as kVersion); 0 when it was current.
    int migratedFrom = 0;

    /// A profile of a calibration's chosen fit.
    static CalibrationProfile fromCalibration(const CalibrationResult& result,
                                              const InputUnits& units, const QString& sensorId,
                                              const QString& referenceSource);

    /// profileId, or for a profile without one a digest of its content ("sha256:…"): the same
    /// profile gives the same id wherever it is read.
    QString stableId() const;

    /// Every quality gate passed when the calibration was made (false when the profile does not
    /// say).
    bool passed() const;
    /// The gates that failed, each as "label: value (needs …)" (with what to do, when
    /// `hints`); "no verdict" when the profile has none; empty for a PASS.
    QStringList failedGates(bool hints = true) const;

    /// Why no magnetometer could have this calibration (an offset, a scale, the units or the
    /// reference beyond the bounds above, or a number that is not finite); empty when it could.
    QString implausible() const;

    /// The corrected field (nT) of one raw sample in the device's own units.
    Eigen::Vector3d apply(const Eigen::Vector3d& raw) const;

    QJsonObject toJson() const;
    /// Reads and checks a profile; a bad one gets a message that names the problem.
    static std::optional<CalibrationProfile> fromJson(const QJsonObject& o, QString* error);
    static std::optional<CalibrationProfile> load(const QString& path, QString* error);
    bool save(const QString& path, QString* error) const;
};

} // namespace magbench
