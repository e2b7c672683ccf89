#pragma once

#include "fit/ReferenceFit.h"
#include "model/PaperModel.h"

#include <QJsonObject>

#include <map>

namespace magbench {

/// Range and largest shake of the total field of a series (nT).
struct FieldFigures
{
    double min = 0.0, max = 0.0, shakeMax = 0.0;
};

/// Corrected-field error against the true magnitude, and the corrected shake (nT).
struct CorrectedFigures
{
    double errMin = 0.0, errMax = 0.0, shakeMax = 0.0;
};

/// Corrected figures of every scenario for one set of estimates.
struct CorrectedScenario
{
    std::map<int, CorrectedFigures> sweep; ///< by step in degrees
    CorrectedFigures dynamic;
};

/// Section 2 of the paper recomputed: raw sweeps and dynamic shake, the Table-1 fit (offsets held,
/// then free), and the correction with the paper's rounded estimates and with MagBench's own.
struct PaperReproduction
{
    static constexpr int kSteps[3] = {1, 2, 5};
    static constexpr double kSweepStartDeg = 1.0;
    static constexpr double kShakeFirstDeg = 1.0, kShakeSecondDeg = 2.0;
    static constexpr int kShakeSamples = 20;

    std::map<int, FieldFigures> rawSweep;
    FieldFigures rawDynamic;
    ReferenceFitReport fitKnownOffset; ///< on the 1° sweep, offsets held at the device's values
    ReferenceFitReport fitFreeOffset;  ///< the same data with the offsets free: undetermined
    CorrectedScenario correctedPaper;  ///< with the rounded Table-1 estimates
    CorrectedScenario correctedOwn;    ///< with fitKnownOffset's estimates

    /// The object printed by `magbench-cli paper --json`.
    QJsonObject toJson() const;
};

/// What the paper printed, to put beside the recomputed figures.
struct PaperPrinted
{
    static constexpr double kRawSweepMin = 50030.0, kRawSweepMax = 56660.0; // read off its plot
    static constexpr double kRawDynamicMin = 51030.0, kRawDynamicMax = 51070.0;
    static constexpr double kCorrectedErrorBound = 0.3;
    /// Largest raw, and bound of the corrected, shake error for a sweep step of 1, 2 or 5°.
    static double rawShake(int stepDeg);
    static double correctedShakeBound(int stepDeg);
};

/// Runs the paper's scenario. Pure and quick (well under a second).
PaperReproduction reproducePaper();

/// Corrected figures of the paper's scenario for any set of estimates.
CorrectedScenario correctPaperScenario(const PaperParams& estimates);

} // namespace magbench
