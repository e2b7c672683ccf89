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
    for (std::size_t i = 0; i < trajectory.size(); ++i) {
        const Eigen::Vector3d truth = trajectory[i] * world;
        Eigen::Vector3d y = model.output(truth);
        if (m_config.noiseNt > 0.0) {
            for (int a = 0; a < 3; ++a)
                y[a] += m_config.noiseNt * noise(rng);
        }
        if (m_config.lsbNt > 0.0) {
            for (int a = 0; a < 3; ++a)
                y[a] = m_config.lsbNt * std::round(y[a] / m_config.lsbNt);
        }
        rec.time.push_back(static_cast<double>(i) * dt);
        rec.output.push_back(y);
        rec.reference.push_back(truth);
    }
    return rec;
}

} // namespace magbench
