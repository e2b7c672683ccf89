#include "Simulator.h"

#include <cmath>
#include <random>

namespace magbench {

Simulator::Simulator(const SimulatorConfig& config) : m_config(config) {}

Recording Simulator::run(const Trajectory& trajectory) const
{
    const PaperModel model(m_config.params, m_config.projection);
    const Eigen::Vector3d world = m_config.field.worldVector();
    std::mt19937_64 rng(m_config.seed);
    std::normal_distribution<double> noise(0.0, 1.0);

    Recording rec;
    rec.time.reserve(trajectory.size());
    rec.output.reserve(trajectory.size());
    rec.reference.reserve(trajectory.size());
    const double dt = m_config.rateHz > 0.0 ? 1.0 / m_config.rateHz : 0.0;
    // The disturbance: stationary AR(1), d ← ρ d + √(1 − ρ²) σ ε, started from its own spread.
    const double rho =
        m_config.disturbanceTauS > 0.0 ? std::exp(-dt / m_config.disturbanceTauS) : 0.0;
    std::mt19937_64 slow(m_config.seed ^ 0x5deece66dULL);
    Eigen::Vector3d disturbance = Eigen::Vector3d::Zero();
    if (m_config.disturbanceNt > 0.0) {
        for (int a = 0; a < 3; ++a)
            disturbance[a] = m_config.disturbanceNt * noise(slow);
    }
    const double magnitude = world.norm();
    for (std::size_t i = 0; i < trajectory.size(); ++i) {
        const double t = static_cast<double>(i) * dt;
        Eigen::Vector3d field = world;
        if (m_config.fieldDriftNtPerS != 0.0 && magnitude > 0.0)
            field *= 1.0 + m_config.fieldDriftNtPerS * t / magnitude;
        if (m_config.disturbanceNt > 0.0) {
            for (int a = 0; a < 3; ++a)
                disturbance[a] = rho * disturbance[a] +
                                 std::sqrt(1.0 - rho * rho) * m_config.disturbanceNt * noise(slow);
            field += disturbance;
        }
        const Eigen::Vector3d truth = trajectory[i] * field;
        Eigen::Vector3d y = model.output(truth);
        if (m_config.noiseNt > 0.0) {
            for (int a = 0; a < 3; ++a)
                y[a] += m_config.noiseNt * noise(rng);
        }
        if (m_config.lsbNt > 0.0) {
            for (int a = 0; a < 3; ++a)
                y[a] = m_config.lsbNt * std::round(y[a] / m_config.lsbNt);
        }
        rec.time.push_back(t);
        rec.output.push_back(y);
        rec.reference.push_back(truth);
    }
    return rec;
}

} // namespace magbench
