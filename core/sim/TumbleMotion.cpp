#include "TumbleMotion.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <numbers>

namespace magbench {

TumbleMotion::TumbleMotion(std::uint64_t seed, double rateDegPerS, double tremorDeg)
    : m_rng(seed), m_rate(rateDegPerS * std::numbers::pi / 180.0),
      m_tremor(tremorDeg * std::numbers::pi / 180.0)
{
    std::normal_distribution<double> n;
    m_axis = Eigen::Vector3d(n(m_rng), n(m_rng), n(m_rng)).normalized();
}

Eigen::Matrix3d TumbleMotion::step(double dt)
{
    std::normal_distribution<double> n;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    if (m_pauseLeft > 0.0) {
        m_pauseLeft -= dt;
    } else {
        // The axis wanders like a wrist re-gripping: a random walk on the sphere.
        m_axis = (m_axis + std::sqrt(dt) * 0.8 * Eigen::Vector3d(n(m_rng), n(m_rng), n(m_rng)))
                     .normalized();
        m_phase += dt * 2.0 * std::numbers::pi / 3.0;
        const double speed = m_rate * (0.6 + 0.4 * std::sin(m_phase));
        m_orientation = Eigen::AngleAxisd(speed * dt, m_axis).toRotationMatrix() * m_orientation;
        m_untilPause -= dt;
        if (m_untilPause <= 0.0) {
            m_pauseLeft = 0.5 + 1.0 * u(m_rng);
            m_untilPause = 3.0 + 4.0 * u(m_rng);
        }
    }
    // Tremor of about 8 Hz on top, whether moving or holding still.
    m_tremorPhase += dt * 2.0 * std::numbers::pi * 8.0;
    const Eigen::Vector3d jitter(std::sin(m_tremorPhase), std::cos(1.3 * m_tremorPhase),
                                 std::sin(0.7 * m_tremorPhase));
    const Eigen::Matrix3d tremor =
        Eigen::AngleAxisd(m_tremor * jitter.norm() / std::sqrt(3.0), jitter.normalized())
            .toRotationMatrix();
    Eigen::JacobiSVD<Eigen::Matrix3d> keep(m_orientation,
                                           Eigen::ComputeFullU | Eigen::ComputeFullV);
    m_orientation = keep.matrixU() * keep.matrixV().transpose(); // no drift from orthogonality
    return tremor * m_orientation;
}

} // namespace magbench
