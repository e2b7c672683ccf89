#pragma once

#include "analysis/QualityGates.h"
#include "analysis/SphereCoverage.h"
#include "fit/ScalarFit.h"

#include <QJsonObject>

#include <functional>
#include <limits>
#include <vector>

namespace magbench {

/// How a bench calibration runs.
struct CalibrationOptions
{
    /// fit.model is used when autoModel is false, fit.weighting when autoWeighting is false
    ScalarFitOptions fit;
    /// Where fit.fieldNt comes from, for the profile and the certificate ("given", "WMM2025 at
    /// …", "the simulated magnetometer's field"); empty when the field is unknown.
    QString referenceSource;
    bool autoModel = true;     ///< take the ladder's recommendation of the model
    bool autoWeighting = true; ///< and of the weighting
    GateThresholds gates;
    /// Told before each stage: reading (0), then each model of the ladder (1 … 4), of
    /// kProgressSteps; called on the calibrating thread.
    std::function<void(int step, int steps, const QString& what)> progress;
    static constexpr int kProgressSteps = 5;
    /// The ladder compares the models on at most this many samples (every k-th of a longer
    /// recording, so every orientation stays); the one it chooses is then polished on all of
    /// them, from the ladder's solution. Every fit runs to convergence (ScalarFitOptions).
    static constexpr int kLadderSamples = 4096;
};

/// One rung of the model ladder, a model with a weighting, fitted on the same data as the others.
struct LadderRow
{
    ScalarModel model = ScalarModel::Offset;
    SampleWeighting weighting = SampleWeighting::Equal;
    bool ok = false;
    bool converged = false;
    QString convergenceNote; ///< why it did not converge (language shown)
    QString convergenceNoteEnglish;
    int iterations = 0;
    QString error;
    QString errorEnglish;     ///< the same in English, for the profile (as heldOutNoteEnglish, …)
    int parameters = 0;       ///< fitted parameters
    double residualRms = 0.0; ///< nT
    double aic = 0.0, bic = 0.0; ///< information criteria (Gaussian likelihood)
    /// nT: each orientation region predicted by the fit without it (ScalarFitReport); NaN or
    /// +∞ when that cannot be done, and heldOutNote says why.
    double heldOutRms = 0.0;
    /// Each orientation region left out, the mean of ((|B| − F)/F)² over its samples as the fit
    /// without it predicts them (NaN where the region was not left out); the model choice
    /// compares the candidates region by region (ModelChoice.h).
    std::vector<double> heldOutRegionMse;
    /// Each stretch of consecutive samples left out, the same (ScalarFitReport).
    std::vector<double> heldOutStretchMse;
    /// nT: the same balanced over the regions left out (each region alike), F·√(mean of those).
    double heldOutBalancedRms = std::numeric_limits<double>::quiet_NaN();
    QString heldOutNote;
    QString heldOutNoteEnglish;
    bool identifiable = false;
    bool wellDetermined = false;
    double coverage = 0.0;  ///< of this model's corrected directions
    bool plausible = false; ///< its field, offset, matrix and correlations pass their gates
    AffineModel correction; ///< what this rung found (on the ladder's samples)
    double fieldNt = 0.0;
    QString implausible; ///< which of those gates fail, when one does
    QString implausibleEnglish;
};

/// The whole answer of a calibration: the ladder, the chosen fit, coverage and gates, a verdict.
struct CalibrationResult
{
    bool ok = false;
    QString error;

    std::vector<LadderRow> ladder; ///< by model, simplest first, and each model's weightings
    ScalarModel recommended = ScalarModel::Paper9;
    SampleWeighting recommendedWeighting = SampleWeighting::Equal;
    QString recommendation;        ///< the reason, in a sentence (in the language shown)
    QString recommendationEnglish; ///< the same in English, for the profile
    ScalarFitReport fit; ///< of the chosen model (the recommended one unless one was asked for)
    /// What it can claim outside the orientations recorded (ModelChoice.h: orientationScope);
    /// empty when every region of directions holds samples.
    QString scope;
    QString scopeEnglish;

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
    /// The row of a model with a weighting; nullptr when the ladder has none.
    const LadderRow* row(ScalarModel model, SampleWeighting weighting) const;
};

/// Fits every model of the ladder (and each once more on part of the samples for the held-out
/// residual), picks one, and judges it by the quality gates. rawNt: the samples in nT.
CalibrationResult calibrate(const std::vector<Eigen::Vector3d>& rawNt,
                            const CalibrationOptions& options);

} // namespace magbench
