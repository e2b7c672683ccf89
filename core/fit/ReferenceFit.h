#pragma once

#include "ParameterAssessment.h"
#include "model/PaperModel.h"

#include <Eigen/Core>

#include <QJsonObject>
#include <QString>

#include <array>
#include <functional>
#include <optional>
#include <vector>

namespace magbench {

/// Options of the reference-vector fit.
struct ReferenceFitOptions
{
    Projection projection = Projection::SmallAngle;
    /// Parameters held at known values (PaperParams::Index order); the rest are fitted.
    std::array<std::optional<double>, PaperParams::Count> held{};
    int maxIterations = 100;
    /// Polled between iterations; returning true stops the fit with an error "cancelled".
    std::function<bool()> cancel;

    /// Holds the three offsets at the given values (nT), as the paper does.
    void holdOffsets(const Eigen::Vector3d& q);
};

/// What the reference-vector fit found, and how far to trust it.
struct ReferenceFitReport
{
    bool ok = false;
    QString error;        ///< why the fit could not run, for the operator (in the language shown)
    QString errorEnglish; ///< the same in English (toJson)

    PaperParams params;        ///< estimates (undetermined ones are NaN)
    ParameterAssessment stats; ///< σ, correlations and verdict, in PaperParams::Index order

    int samples = 0;
    int iterations = 0;
    double residualRms = 0.0; ///< rms of the residual vector components (nT)

    QJsonObject toJson() const;
};

/// The paper's method: known true field vectors B and measured outputs Y, fitted to Y = C·P·B + Q
/// by Levenberg–Marquardt (Ceres), with σ from the Ceres covariance and an identifiability verdict.
ReferenceFitReport fitReference(const std::vector<Eigen::Vector3d>& outputs,
                                const std::vector<Eigen::Vector3d>& references,
                                const ReferenceFitOptions& options = {});

} // namespace magbench
