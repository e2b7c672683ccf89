#pragma once

#include "Identifiability.h"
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
    QString error; ///< why the fit could not run, for the operator

    PaperParams params;                                ///< estimates (undetermined ones are NaN)
    std::array<double, PaperParams::Count> sigma{};    ///< 1σ; 0 for held, NaN for undetermined
    std::array<bool, PaperParams::Count> held{};       ///< held at a known value
    std::array<bool, PaperParams::Count> determined{}; ///< held, or fixed by the data
    Eigen::Matrix<double, PaperParams::Count, PaperParams::Count> correlation;

    int samples = 0;
    int iterations = 0;
    double residualRms = 0.0;       ///< rms of the residual vector components (nT)
    double maxAbsCorrelation = 0.0; ///< largest |correlation| between two fitted parameters
    /// Determined pairs whose |correlation| passes kStrongCorrelation: barely told apart, so their
    /// σ are large.
    std::vector<QStringList> stronglyCorrelated;
    /// Identifiable and no pair strongly correlated.
    bool wellDetermined = false;
    static constexpr double kStrongCorrelation = 0.999;

    Identifiability identifiability; ///< in terms of the free parameters
    QStringList undeterminedNames;
    std::vector<QStringList> confoundedGroups;
    QString advice; ///< what would make the data determine everything well, when they do not

    QJsonObject toJson() const;
};

/// The paper's method: known true field vectors B and measured outputs Y, fitted to Y = C·P·B + Q
/// by Levenberg–Marquardt (Ceres), with σ from the Ceres covariance and an identifiability verdict.
ReferenceFitReport fitReference(const std::vector<Eigen::Vector3d>& outputs,
                                const std::vector<Eigen::Vector3d>& references,
                                const ReferenceFitOptions& options = {});

} // namespace magbench
