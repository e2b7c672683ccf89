#pragma once

#include <Eigen/Core>

#include <QString>
#include <QStringList>

#include <vector>

namespace magbench {

/// Whether a fit's data determine its parameters: the verdict of the column-scaled Jacobian.
struct Identifiability
{
    bool identifiable = true;
    int rank = 0;                       ///< numerical rank of the Jacobian
    int freeCount = 0;                  ///< number of parameters fitted
    double reciprocalCondition = 1.0;   ///< smallest / largest singular value (columns scaled)
    std::vector<double> singularValues; ///< relative to the largest, descending
    std::vector<int> undetermined; ///< indices (into the free parameters) not fixed by the data
    std::vector<std::vector<int>>
        groups; ///< sets of free parameters that trade off against each other
};

/// A Jacobian J reduced to its triangular factor: J·D⁻¹ = Q·R with D the column norms. R (n×n)
/// carries everything the rank analysis and the covariance need, whatever the number of rows.
struct CompressedJacobian
{
    Eigen::MatrixXd r;           ///< upper-triangular factor of the column-scaled Jacobian
    Eigen::VectorXd columnNorms; ///< D; a zero norm is a parameter the data never touch
    Eigen::Index rows = 0;

    /// R·D: the factor of the unscaled Jacobian, with RᵀR = JᵀJ.
    Eigen::MatrixXd unscaledR() const;
};

/// Rank analysis of a Jacobian whose columns are the free parameters.
namespace identifiability {

/// Singular values below this share of the largest count as zero: structural zeros sit near
/// 1e-16, while any parameter that the data do fix sits many orders above it.
constexpr double kRankTolerance = 1e-9;

/// Analyses J (rows: residuals, columns: free parameters). Scales the columns to unit norm first so
/// that parameters of different units (nT against unitless scale) are compared fairly.
Identifiability analyze(const Eigen::MatrixXd& jacobian, double tolerance = kRankTolerance);
/// The same from a Jacobian already compressed.
Identifiability analyze(const CompressedJacobian& compressed, double tolerance = kRankTolerance);
/// Column scaling and QR of a Jacobian; takes it by value so a caller can move it in.
CompressedJacobian compress(Eigen::MatrixXd jacobian);

} // namespace identifiability
} // namespace magbench
