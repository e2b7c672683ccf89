#include "Trajectory.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>

namespace magbench::trajectory {
namespace {

Eigen::Matrix3d aboutZ(double deg)
{
    return Eigen::AngleAxisd(deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ())
        .toRotationMatrix();
}

} // namespace

Trajectory sweep(double startDeg, double stepDeg, double turnDeg)
{
    Trajectory t;
    if (!(stepDeg > 0.0) || !(turnDeg >= 0.0))
        return t;
    // Count steps with an integer so that 361° is reached exactly and not lost to rounding.
    const int steps = static_cast<int>(std::floor(turnDeg / stepDeg + 1e-9));
    t.reserve(steps + 1);
    for (int i = 0; i <= steps; ++i)
        t.push_back(aboutZ(startDeg + i * stepDeg));
    return t;
}

Trajectory shake(double firstDeg, double secondDeg, int samples)
{
    Trajectory t;
    const Eigen::Matrix3d a = aboutZ(firstDeg), b = aboutZ(secondDeg);
    for (int i = 0; i < samples; ++i)
        t.push_back(i % 2 == 0 ? a : b);
    return t;
}

Trajectory sphere(int samples, std::uint64_t seed)
{
    // Shoemake's uniform random unit quaternion.
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Trajectory t;
    for (int i = 0; i < samples; ++i) {
        const double u1 = u(rng), u2 = 2.0 * std::numbers::pi * u(rng),
                     u3 = 2.0 * std::numbers::pi * u(rng);
        const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
        const Eigen::Quaterniond q(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3),
                                   b * std::cos(u3));
        t.push_back(q.normalized().toRotationMatrix());
    }
    return t;
}

Trajectory yaw(int samples)
{
    Trajectory t;
    for (int i = 0; i < samples; ++i)
        t.push_back(aboutZ(360.0 * i / samples));
    return t;
}

std::optional<Kind> kindFromName(const QString& name)
{
    if (name == QLatin1String("sweep"))
        return Kind::Sweep;
    if (name == QLatin1String("shake"))
        return Kind::Shake;
    if (name == QLatin1String("sphere"))
        return Kind::Sphere;
    if (name == QLatin1String("yaw"))
        return Kind::Yaw;
    return std::nullopt;
}

} // namespace magbench::trajectory
