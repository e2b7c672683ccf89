#pragma once

#include "EarthField.h"
#include "Trajectory.h"
#include "io/Recording.h"
#include "model/PaperModel.h"

#include <cstdint>

namespace magbench {

/// Settings of the simulated magnetometer.
struct SimulatorConfig
{
    EarthField field = EarthField::paper();
    PaperParams params = PaperParams::paperTrue();
    Projection projection = Projection::SmallAngle;
    double noiseNt = 0.0; ///< Gaussian noise per axis, standard deviation (nT)
    double lsbNt = 0.0;   ///< quantisation step of the output (nT); 0 for none
    double rateHz = 10.0; ///< sample rate, sets the time column
    /// A slow disturbance of the field at the sensor (nearby moving iron, a changing
    /// environment): per world axis an AR(1) process with this standard deviation (nT) and
    /// correlation time (s). 0: none.
    double disturbanceNt = 0.0;
    double disturbanceTauS = 0.0;
    /// The field's own slow change: its magnitude drifts by this much per second (nT/s).
    double fieldDriftNtPerS = 0.0;
    std::uint64_t seed = 1;
};

/// A magnetometer that is not there: the true field seen along a trajectory, passed through the
/// paper's error model, with noise and quantisation.
class Simulator
{
public:
    explicit Simulator(const SimulatorConfig& config);

    /// One sample per orientation; the reference column holds the true field in the sensor frame.
    Recording run(const Trajectory& trajectory) const;

    const SimulatorConfig& config() const { return m_config; }

private:
    SimulatorConfig m_config;
};

} // namespace magbench
