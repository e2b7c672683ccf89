#pragma once

#include "Calibration.h"

#include <Eigen/Core>

#include <QString>

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

namespace magbench {

/// One step of the guided rotation: what to do, and the coverage that ends it.
struct GuidanceStep
{
    QString title;              ///< in the language shown
    QString instruction;        ///< in the language shown
    double untilCoverage = 0.0; ///< the step is done at this share of the sphere's cells
    QString instructionEnglish; ///< the instruction as written in the source
    /// The instruction asks for a slow move: the motion meter warns above
    /// CollectionOptions::slowlyDegPerS (the text and the warning cannot disagree).
    bool slowly() const
    {
        return (instructionEnglish.isEmpty() ? instruction : instructionEnglish)
            .contains(QLatin1String("slowly"));
    }
};

/// How the operator is moving, with a hint when it hurts the calibration.
struct MotionReading
{
    /// How fast the field direction turns in the sensor frame (a magnetometer alone cannot see
    /// a turn about the field itself, so this is at most the sensor's own rate).
    double rateDegPerS = 0.0;
    /// The jump of the (corrected) |B| between adjacent samples, smoothed: noise and jolts,
    /// what a steadier hand lowers. Not the paper's shake error (shake::attitude).
    double jitterNt = 0.0;
    QString hint;         ///< "slow down", "hold steadier", "keep turning", or empty
    bool tooFast = false; ///< faster than the step allows (the hint says "slow down")
};

/// Settings of a guided collection.
struct CollectionOptions
{
    /// A new sample must lie this far (as an angle on a sphere of the field's radius) from every
    /// accepted one, measured in raw space (ArduPilot's rule), so that no offset estimate is
    /// needed to tell a sensor left still from one that turns.
    double minSpacingDeg = 5.0;
    int refitEvery = 60; ///< accepted samples between background refits
    double tooFastDegPerS = 200.0;
    double slowlyDegPerS = 150.0; ///< the limit of a step that says "slowly" (at most the above)
    double shakyNt = 500.0;
    CalibrationOptions calibration;
};

/// The bench procedure without a window: takes samples as they arrive, keeps those that add a
/// new direction, tracks coverage and motion, guides the operator step by step, refits as the
/// coverage grows, and finishes when every quality gate passes. The window and the headless demo
/// drive it alike; it does no I/O and runs no threads (the caller runs refits where it likes).
class CollectionSession
{
public:
    explicit CollectionSession(const CollectionOptions& options = {});

    /// The steps, in order, in the language installed.
    static const std::vector<GuidanceStep>& steps();

    /// One sample (nT) at time t (s). Returns true when it was accepted for the fit.
    bool addSample(double t, const Eigen::Vector3d& nt);

    int received() const { return m_received; }
    int accepted() const { return static_cast<int>(m_accepted.size()); }
    const std::vector<Eigen::Vector3d>& acceptedSamples() const { return m_accepted; }

    const SphereCoverage& cells() const { return m_cells; }
    double coverage() const { return m_cells.coverage(); }
    int stepIndex() const { return m_step; }
    const GuidanceStep& step() const { return steps()[static_cast<std::size_t>(m_step)]; }
    /// Where to turn next, in the sensor frame: the middle of the largest empty region.
    std::optional<Eigen::Vector3d> nextDirection() const;
    MotionReading motion() const { return m_motion; }
    /// The fastest turn the current step allows before the meter says "slow down" (°/s).
    double speedLimit() const;
    const CollectionOptions& options() const { return m_options; }

    /// True when enough new samples came since the last fit.
    bool refitDue() const;
    /// Fits the accepted samples now (a few ms for hundreds of samples) and takes the result.
    const CalibrationResult& refit();
    /// Takes a result fitted elsewhere (e.g. in a worker thread) from acceptedSamples().
    void setFit(const CalibrationResult& result);
    const std::optional<CalibrationResult>& fit() const { return m_fit; }
    /// Every gate of the latest fit passes.
    bool finished() const { return m_fit && m_fit->ok && m_fit->passed; }

private:
    Eigen::Vector3d direction(const Eigen::Vector3d& nt) const;
    void rebuildCoverage();
    void updateCentre();
    void advanceStep();

    CollectionOptions m_options;
    std::vector<Eigen::Vector3d> m_accepted;
    double m_spacingNt = 0.0;
    std::unordered_map<std::uint64_t, std::vector<int>> m_grid; ///< accepted samples by raw cube
    SphereCoverage m_cells;
    std::optional<CalibrationResult> m_fit;
    int m_fittedAt = 0;
    int m_received = 0;
    int m_step = 0;
    Eigen::Vector3d m_sum = Eigen::Vector3d::Zero();    ///< of accepted samples
    Eigen::Vector3d m_centre = Eigen::Vector3d::Zero(); ///< the offset estimate before a fit
    std::optional<Eigen::Vector3d> m_lastDirection;
    std::optional<double> m_lastField;
    double m_lastT = 0.0;
    double m_stillFor = 0.0;
    MotionReading m_motion;

    std::uint64_t cubeKey(long long i, long long j, long long k) const;
};

} // namespace magbench
