#pragma once

#include <Eigen/Core>

#include <QString>

#include <optional>
#include <vector>

namespace magbench {

/// The unit of a recording's raw numbers, and how many nT one of them is.
struct InputUnits
{
    QString name = QStringLiteral("nT"); ///< "nT", "uT", "gauss" or "counts:…"
    double ntPerUnit = 1.0;
    bool guessed = false;
    QString note; ///< how a guess was made, for the report

    /// The samples in nT.
    std::vector<Eigen::Vector3d> toNt(const std::vector<Eigen::Vector3d>& raw) const;
};

namespace units {

/// "nT", "uT" (or "µT"), "gauss" (or "G"), "counts:NT_PER_COUNT" (limits::kMinNtPerUnit to
/// kMaxNtPerUnit), or "auto" (then `raw` decides).
std::optional<InputUnits> parse(const QString& spec, const std::vector<Eigen::Vector3d>& raw,
                                QString* error);
/// Whether `spec` is one parse() takes, before any data is read; the message says why not.
bool valid(const QString& spec, QString* error);
/// The median of the samples' magnitudes (computed without overflow or underflow); none for no
/// samples.
std::optional<double> medianMagnitude(const std::vector<Eigen::Vector3d>& samples);
/// The one units check of every reader of samples (calibrate, apply, shake, the window): a
/// message when the samples in nT are no magnetometer's (median magnitude below
/// limits::kMinMedianNt or above kMaxMedianNt: the units are wrong), else empty. `source`
/// names the file.
QString implausibleMagnitude(const QString& source, const InputUnits& units,
                             const std::vector<Eigen::Vector3d>& samplesNt);
/// Guesses from the median magnitude, assuming an Earth-like field of 20–70 µT plus hard iron.
std::optional<InputUnits> guess(const std::vector<Eigen::Vector3d>& raw, QString* error);

} // namespace units
} // namespace magbench
