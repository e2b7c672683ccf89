#pragma once

#include <Eigen/Core>

#include <QString>

#include <optional>
#include <vector>

namespace magbench {

/// A closed-form ellipsoid through the raw samples: (Y − center)ᵀ·M·(Y − center) = 1.
struct Ellipsoid
{
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Matrix3d shape = Eigen::Matrix3d::Identity(); ///< M, symmetric positive definite

    /// The symmetric correction S = F·√M that maps the ellipsoid onto a sphere of radius F.
    Eigen::Matrix3d sphereMap(double radius) const;
    /// Mean radius of the samples about the center: the field magnitude in raw units, roughly.
    double meanRadius(const std::vector<Eigen::Vector3d>& samples) const;
};

/// The Li–Griffiths ellipsoid-specific least-squares fit (2004), the algebraic start of the
/// scalar calibration. Nothing when the samples do not describe an ellipsoid (too few, coplanar).
std::optional<Ellipsoid> fitEllipsoid(const std::vector<Eigen::Vector3d>& samples,
                                      QString* error = nullptr, QString* errorEnglish = nullptr);

} // namespace magbench
