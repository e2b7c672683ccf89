#pragma once

#include "analysis/QualityGates.h"
#include "analysis/SphereCoverage.h"
#include "fit/ScalarFit.h"

#include <QJsonObject>

#include <functional>
#include <vector>

namespace magbench {

/// How a bench calibration runs.
struct CalibrationOptions
{
    ScalarFitOptions fit; ///< fit.model is used when autoModel is false
    /// Where fit.fieldNt comes from, for the profile and the certificate ("given", "WMM2025 at
    /// …", "the simulated magnetometer's field"); empty when the field is unknown.
    QString referenceSource;
    bool autoModel = true; ///< take the ladder's recommendation
    GateThresholds gates;
    /// Told before each stage: reading (0), then each model of the ladder (1 … 4), of
    /// kProgressSteps; called on the calibrating thread.
    std::function<void(int step, int steps, const QString& what)> progress;
    static constexpr int kProgressSteps = 5;
    /// The ladder compares the models on at most this many samples (every k-th of a longer
    /// recording); the model it chooses is fitted to all of them.
    static constexpr int kLadderSamples = 20000;
    /// The ladder's fits stop after this many iterations: a model that needs more is crawling
    /// along what the data hardly fix, and is judged by its prediction as it stands. The model
    /// chosen gets its whole budget.
    static constexpr int kLadderIterations = 20;
};

/// One rung of the model ladder, fitted on the same data as the others.
struct LadderRow
{
    ScalarModel model = ScalarModel::Offset;
    bool ok = false;
    QString error;
    QString errorEnglish;     ///< the same in English, for the profile (as heldOutNoteEnglish, …)
    int parameters = 0;       ///< fitted parameters
    double residualRms = 0.0; ///< nT
    double aic = 0.0, bic = 0.0; ///< information criteria (Gaussian likelihood)
    /// nT: each orientation region predicted by the fit without it (ScalarFitReport); NaN or
    /// +∞ when that cannot be done, and heldOutNote says why.
    double heldOutRms = 0.0;
    QString heldOutNote;
    QString heldOutNoteEnglish;
    bool identifiable = false;
    bool wellDetermined = false;
    double coverage = 0.0;  ///< of this model's corrected directions
    bool plausible = false; ///< its field, offset, matrix and correlations pass their gates
    QString implausible;    ///< which of those gates fail, when one does
    QString implausibleEnglish;
};

/// The whole answer of a calibration: the ladder, the chosen fit, coverage and gates, a verdict.
struct CalibrationResult
{
    bool ok = false;
    QString error;

    std::vector<LadderRow> ladder;
    ScalarModel recommended = ScalarModel::Paper9;
    QString recommendation;        ///< the reason, in a sentence (in the language shown)
    QString recommendationEnglish; ///< the same in English, for the profile
    ScalarFitReport fit; ///< of the chosen model (the recommended one unless one was asked for)

    SphereCoverage cells; ///< corrected field directions in the sensor frame
    double coverage = 0.0;
    std::vector<Gate> gates;
    bool passed = false;
    int samplesTotal = 0;
    int ladderSamples = 0; ///< the samples the ladder compared the models on
    /// How long each stage took (ms): start, each model's fit, validation, gates.
    struct Timing
    {
        QString stage;
        double ms = 0.0;
    };
    std::vector<Timing> timings;

    /// The ladder for a profile, its texts in English.
    QJsonObject ladderJson() const;
};

/// Fits every model of the ladder (and each once more on part of the samples for the held-out
/// residual), picks one, and judges it by the quality gates. rawNt: the samples in nT.
CalibrationResult calibrate(const std::vector<Eigen::Vector3d>& rawNt,
                            const CalibrationOptions& options);

} // namespace magbench
