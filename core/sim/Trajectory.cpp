#include "Trajectory.h"

#include "TumbleMotion.h"

#include <Eigen/Geometry>

#include <algorithm>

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

Trajectory tumble(int samples, double rateHz, std::uint64_t seed, double turnDegPerS)
{
    TumbleMotion hand(seed, turnDegPerS);
    const double dt = 1.0 / std::max(rateHz, 1e-9);
    Trajectory t;
    t.reserve(static_cast<std::size_t>(std::max(samples, 0)));
    for (int i = 0; i < samples; ++i)
        t.push_back(hand.step(dt));
    return t;
}

Trajectory partial(int samples, double coverage, double rateHz, std::uint64_t seed,
                   const Eigen::Vector3d& worldField, double turnDegPerS)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n;
    // A cap of area share c around `axis` has the half-angle acos(1 − 2c).
    const double c = std::clamp(coverage, 1e-4, 1.0);
    const double cosEdge = 1.0 - 2.0 * c;
    const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    const Eigen::Vector3d w = worldField.normalized();
    const double dt = 1.0 / std::max(rateHz, 1e-9);
    const double step = turnDegPerS * std::numbers::pi / 180.0 * dt;
    Eigen::Vector3d d = axis, heading = axis.unitOrthogonal();
    double roll = 0.0;
    Trajectory t;
    t.reserve(static_cast<std::size_t>(std::max(samples, 0)));
    for (int i = 0; i < samples; ++i) {
        // The direction walks on the sphere with a slowly turning heading; at the cap's edge it
        // turns back inwards, as an arm does at the end of its reach.
        heading =
            (heading + 0.3 * std::sqrt(dt) * Eigen::Vector3d(n(rng), n(rng), n(rng))).normalized();
        heading = (heading - heading.dot(d) * d).normalized();
        Eigen::Vector3d next = (d + step * heading).normalized();
        if (next.dot(axis) < cosEdge) {
            heading = (axis - axis.dot(d) * d).normalized();
            next = (d + step * heading).normalized();
        }
        d = next;
        roll += 0.5 * step + 0.02 * std::sqrt(dt) * n(rng);
        // The orientation that shows the field along d, turned about d by the roll (which a
        // magnitude fit cannot see, but a real hand does).
        const Eigen::Matrix3d toD = Eigen::Quaterniond::FromTwoVectors(w, d).toRotationMatrix();
        t.push_back(Eigen::AngleAxisd(roll, d).toRotationMatrix() * toD);
    }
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
    if (name == QLatin1String("tumble"))
        return Kind::Tumble;
    if (name == QLatin1String("partial"))
        return Kind::Partial;
    return std::nullopt;
}

} // namespace magbench::trajectory
