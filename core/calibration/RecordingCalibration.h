#pragma once

#include "Calibration.h"
#include "analysis/LiveTraces.h"
#include "io/Recording.h"
#include "io/Units.h"

#include <QString>

namespace magbench {

/// A recording read from a file and calibrated: what the CLI's `calibrate` and the window's
/// "Calibrate a recording…" both do.
struct RecordingCalibration
{
    bool ok = false;
    QString error; ///< names the file and the problem
    Recording recording;
    InputUnits units;
    std::vector<Eigen::Vector3d> rawNt; ///< the samples in nT
    CalibrationResult result;
};

/// Reads a CSV recording (x, y, z; t optional), decides its units ("nT", "uT", "gauss",
/// "counts:N" or "auto"), takes a reference magnetometer's magnitude per sample from
/// `fieldColumn` when one is named, and runs the calibration. options.progress and
/// options.fit.cancel are honoured; a cancelled run says so.
RecordingCalibration calibrateRecording(const QString& path, const QString& unitsSpec,
                                        CalibrationOptions options,
                                        const QString& fieldColumn = QString());

/// The calibrated recording's traces to plot, corrected with its fit (or with `correction`
/// when one is given: a profile being verified): over its times, or the sample index where it
/// has none.
LiveTraces plotTraces(const RecordingCalibration& run,
                      const std::optional<AffineModel>& correction = std::nullopt);

} // namespace magbench
