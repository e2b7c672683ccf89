#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <random>

namespace magbench {

/// A hand turning a sensor: a continuous random rotation at a human rate (the axis wanders, the
/// speed swells and fades around `rateDegPerS`), a small tremor (the paper's shake) and pauses.
/// Endless and repeatable for a seed.
class TumbleMotion
{
public:
    explicit TumbleMotion(std::uint64_t seed, double rateDegPerS = 60.0, double tremorDeg = 0.3);

    /// Advances by dt seconds; returns the orientation (world → sensor).
    Eigen::Matrix3d step(double dt);

private:
    std::mt19937_64 m_rng;
    double m_rate;
    double m_tremor;
    Eigen::Matrix3d m_orientation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d m_axis = Eigen::Vector3d::UnitZ();
    double m_phase = 0.0;     ///< of the swelling speed
    double m_pauseLeft = 0.0; ///< seconds still to hold still
    double m_untilPause = 4.0;
    double m_tremorPhase = 0.0;
};

} // namespace magbench
