#pragma once

#include <Eigen/Core>

namespace magbench {

/// A constant geomagnetic field: magnitude (nT), inclination and declination (rad).
/// The world frame is north-east-down, so a positive inclination points the field downwards.
struct EarthField
{
    double magnitude = 50000.0;
    double inclination = 0.0;
    double declination = 0.0;

    /// The field vector in the world frame (nT).
    Eigen::Vector3d worldVector() const;
    /// The paper's section-2 field: 50 000 nT at 43° inclination, no declination.
    static EarthField paper();
};

} // namespace magbench
