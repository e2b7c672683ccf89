#pragma once

#include "Identifiability.h"

#include <Eigen/Core>

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <vector>

namespace magbench {

/// How far to trust a fit's parameters: σ from the Ceres covariance, correlations, whether the
/// data determine each parameter at all, and advice when they do not. Shared by every fit.
struct ParameterAssessment
{
    static constexpr double kStrongCorrelation = 0.999;

    QStringList names;              ///< machine names, in the fit's order
    std::vector<double> values;     ///< estimates; NaN where the data leave a parameter open
    std::vector<double> sigma;      ///< 1σ; 0 for held, NaN for undetermined
    std::vector<bool> held;         ///< held at a known value
    std::vector<bool> determined;   ///< held, or fixed by the data
    Eigen::MatrixXd correlation;    ///< NaN in rows of undetermined parameters
    double maxAbsCorrelation = 0.0; ///< largest |correlation| between two fitted parameters

    Identifiability identifiability; ///< in terms of the free parameters
    QStringList undeterminedNames;
    /// Undetermined because the σ of some parameters pass their limits, not by rank alone.
    bool undeterminedBySigma = false;
    std::vector<QStringList> confoundedGroups;   ///< parameters that trade off exactly
    std::vector<QStringList> stronglyCorrelated; ///< pairs barely told apart (large σ)
    bool wellDetermined = false;                 ///< identifiable and no pair strongly correlated
    QString advice; ///< what would make the data determine everything well, when they do not

    int size() const { return static_cast<int>(names.size()); }
    /// Index of a parameter's name, or -1.
    int indexOf(const QString& name) const { return static_cast<int>(names.indexOf(name)); }

    /// Values by name, "sigma" by name, and the verdict: held, identifiable, rank, undetermined, …
    QJsonObject toJson() const;
    /// {"names": […], "matrix": [[…]…]}, null where a parameter is undetermined.
    QJsonObject correlationJson() const;
};

/// What assessParameters needs from a fit.
struct AssessmentInput
{
    QStringList names;
    std::vector<double> values; ///< all parameters, held ones included
    std::vector<bool> held;
    Eigen::MatrixXd jacobian; ///< residual rows × free parameters, in the order of `names`
    double residualSumSquares = 0.0;
    /// Field directions in the sensor frame, to recognise a turn about one axis in the advice.
    std::vector<Eigen::Vector3d> directions;
    /// Per parameter, the σ beyond which its value means nothing (a scale known to ±10 %, an
    /// offset to ±5 000 nT); such a parameter is undetermined in practice, whatever the rank.
    /// Empty or 0 for no limit.
    std::vector<double> sigmaLimit;
};

/// The σ limits of parameters named as MagBench names them: angles ("alpha", "…_rad") 0.1 rad,
/// scales and matrix entries 0.1, fields and offsets ("…_nT") a tenth of the field.
std::vector<double> defaultSigmaLimits(const QStringList& names, double fieldNt);

/// Rank analysis, covariance (scaled by the residual variance seen) and verdict of a fit.
ParameterAssessment assessParameters(AssessmentInput input);

} // namespace magbench
