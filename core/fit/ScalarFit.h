#pragma once

#include "AffineNormals.h"
#include "EllipsoidFit.h"
#include "ParameterAssessment.h"
#include "SampleWeights.h"
#include "io/Language.h"
#include "model/AffineModel.h"
#include "model/PaperModel.h"

#include <Eigen/Core>

#include <QJsonObject>
#include <QString>

#include <functional>
#include <limits>
#include <optional>
#include <vector>

namespace magbench {

/// The models of the ladder, simplest first.
enum class ScalarModel {
    Offset,   ///< hard iron only: B = Y − q (3, plus the field when it is free)
    Scale,    ///< offsets and per-axis scale: B = diag(1/k)·(Y − q) (6)
    Paper9,   ///< the paper's scale, non-orthogonality and offset: B = (C·P)⁻¹·(Y − Q) (9)
    Affine12, ///< full soft iron B = A·(Y − q), A stored symmetric positive definite (9 of 12)
};

namespace scalarmodel {
/// "offset", "scale", "paper9", "affine12".
QString name(ScalarModel model);
std::optional<ScalarModel> fromName(const QString& name);
/// Every model, simplest first.
std::vector<ScalarModel> all();
} // namespace scalarmodel

/// Options of the scalar (field-magnitude) fit.
struct ScalarFitOptions
{
    ScalarModel model = ScalarModel::Paper9;
    /// The known magnitude of the field (nT); empty when it is unknown, and then the absolute
    /// scale is unknown too (the correction keeps the ellipsoid's volume).
    std::optional<double> fieldNt;
    /// A reference magnetometer's magnitude for every sample (nT), e.g. an Overhauser beside the
    /// bench; when given it replaces fieldNt and the field may drift during the session.
    std::vector<double> fieldSeriesNt;
    RobustLoss robust = RobustLoss::None;
    Projection projection = Projection::SmallAngle;
    std::optional<Eigen::Vector3d> heldOffset; ///< offsets measured separately (nT)
    /// How the samples weigh (SampleWeights.h): balanced weights are found from the start's
    /// field directions, and once more from the fit's own when its centre has moved.
    SampleWeighting weighting = SampleWeighting::Equal;
    /// The weights already found for these samples (the ladder shares them); empty: found here.
    std::vector<double> weights;
    /// A fit converges when the Gauss–Newton step still to go is below a thousandth of the
    /// parameters' σ (its Mahalanobis length); this is only the bound on the iterations that
    /// may take, past which the fit is reported as not converged.
    int maxIterations = 200;
    std::function<bool()> cancel; ///< polled between iterations
    /// The algebraic start when already computed (the ladder fits every model from one).
    std::optional<Ellipsoid> start;
    /// Another start, e.g. the solution of the model below on the ladder, as the ellipsoid its
    /// correction maps onto the sphere of the field; the fit begins from the better of the two.
    std::optional<Ellipsoid> warmStart;
    /// Blocks of consecutive samples for the σ that survives correlated residuals (the
    /// delete-a-block jackknife, docs/uncertainty.md); 0 for the white-noise σ alone.
    int timeBlocks = 10;
};

/// What the scalar fit found, and how far to trust it.
struct ScalarFitReport
{
    bool ok = false;
    QString error;        ///< in the language shown
    QString errorEnglish; ///< the same in English, for files (toJson, a profile's ladder)

    ScalarModel model = ScalarModel::Paper9;
    AffineModel correction;    ///< B = A·(Y − b), nT in and out
    ParameterAssessment stats; ///< the model's parameters, then "field_nT"
    double fieldNt = 0.0;      ///< the magnitude fitted to (the mean of a reference series)
    bool fieldKnown = false;   ///< false: field_nT is an assumption, the absolute scale unknown

    int samples = 0;
    int iterations = 0;
    bool converged = true;   ///< false when the iteration budget ran out before the step shrank
    QString convergenceNote; ///< why it did not converge (language shown)
    QString convergenceNoteEnglish; ///< the same in English
    SampleWeighting weighting = SampleWeighting::Equal;
    /// rms of |B| − F over all samples (nT), every sample alike: the figure the residual gate
    /// judges and a verification of the same samples gives, whatever the weighting.
    double residualRms = 0.0;
    /// The same with each sample weighed as the fit weighed it (balanced: every orientation cell
    /// alike): what the fit minimised.
    double residualRmsWeighted = 0.0;
    std::vector<double> residuals;  ///< |B| − F of every sample (nT)
    double robustScale = 0.0;       ///< δ of the robust loss (nT); 0 without one
    double downWeightedShare = 0.0; ///< share of samples the robust loss down-weighted

    /// Validation by orientation: the rms of |B| − F over the samples of each orientation region
    /// (orientationregion), predicted by the fit without that region (nT). NaN when fewer than
    /// two regions hold samples; +∞ when the other regions cannot fix the model without one.
    double heldOutRms = std::numeric_limits<double>::quiet_NaN();
    int heldOutRegions = 0; ///< regions left out in turn
    /// Per orientation region: the mean of ((|B| − F)/F)² over its samples as predicted by the
    /// fit without it; NaN for a region not left out (too few samples) or not predictable.
    std::vector<double> heldOutRegionMse;
    std::vector<int> heldOutRegionSamples; ///< the samples of each region
    /// Validation in time: per stretch of consecutive samples (timeBlocks of them), the mean of
    /// ((|B| − F)/F)² over its samples, every sample alike, as predicted by the fit without that
    /// stretch: how the calibration predicts the next stretch of turning. Empty when the
    /// recording is too short to be cut into stretches; NaN for a stretch not predictable.
    std::vector<double> heldOutStretchMse;
    QString heldOutNote;        ///< why the held-out residual is not finite, when it is not
    QString heldOutNoteEnglish; ///< the same in English
    double validationMs = 0;    ///< the time the validation and the resampled σ took

    /// A correction this fit found, as the ellipsoid it maps onto the sphere of its field (a
    /// warm start for the next model).
    Ellipsoid asEllipsoid() const;
    /// The model's own parameters (without field_nT) in stats order, for a profile.
    std::vector<double> modelParameters() const;
    /// Its texts in English.
    QJsonObject toJson() const;
    void setError(const language::Text& e)
    {
        error = e.shown;
        errorEnglish = e.english;
    }
};

/// Fits |correction(Y)| = F over all samples by Levenberg–Marquardt to convergence (ScalarSolver),
/// starting from the algebraic ellipsoid fit; σ from the Ceres covariance and the identifiability
/// verdict, and the validation by orientation region and by stretch of consecutive samples.
ScalarFitReport fitScalar(const std::vector<Eigen::Vector3d>& rawNt,
                          const ScalarFitOptions& options);

} // namespace magbench
