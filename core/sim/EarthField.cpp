#include "EarthField.h"

#include <cmath>
#include <numbers>

namespace magbench {

Eigen::Vector3d EarthField::worldVector() const
{
    const double h = magnitude * std::cos(inclination);
    return {h * std::cos(declination), h * std::sin(declination),
            magnitude * std::sin(inclination)};
}

EarthField EarthField::paper()
{
    return {50000.0, 43.0 * std::numbers::pi / 180.0, 0.0};
}

} // namespace magbench
