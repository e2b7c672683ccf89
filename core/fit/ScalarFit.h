#pragma once

#include "EllipsoidFit.h"
#include "ParameterAssessment.h"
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

enum class RobustLoss { None, Huber, Cauchy };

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
    int maxIterations = 100;
    std::function<bool()> cancel; ///< polled between iterations
    /// The algebraic start when already computed (the ladder fits every model from one).
    std::optional<Ellipsoid> start;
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
    bool converged = true;          ///< false when the iteration budget ran out first
    double residualRms = 0.0;       ///< rms of |B| − F over all samples (nT)
    std::vector<double> residuals;  ///< |B| − F of every sample (nT)
    double robustScale = 0.0;       ///< δ of the robust loss (nT); 0 without one
    double downWeightedShare = 0.0; ///< share of samples the robust loss down-weighted

    /// Validation by orientation: the rms of |B| − F over the samples of each orientation region
    /// (orientationregion), predicted by the fit without that region (nT). NaN when fewer than
    /// two regions hold samples; +∞ when the other regions cannot fix the model without one.
    double heldOutRms = std::numeric_limits<double>::quiet_NaN();
    int heldOutRegions = 0;     ///< regions left out in turn
    QString heldOutNote;        ///< why the held-out residual is not finite, when it is not
    QString heldOutNoteEnglish; ///< the same in English
    double validationMs = 0;    ///< the time the validation and the resampled σ took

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

/// Fits |correction(Y)| = F over all samples with Ceres (Levenberg–Marquardt), starting from the
/// algebraic ellipsoid fit; σ from the Ceres covariance and the identifiability verdict.
ScalarFitReport fitScalar(const std::vector<Eigen::Vector3d>& rawNt,
                          const ScalarFitOptions& options);

} // namespace magbench
