#pragma once

#include <Eigen/Core>

#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace magbench {

/// A sequence of sensor orientations: each matrix maps world-frame vectors into the sensor frame.
/// With no declination, a turn by φ about z puts the field's horizontal projection at φ from the
/// sensor's x axis, which is the angle the paper's sweep is written in.
using Trajectory = std::vector<Eigen::Matrix3d>;

/// The orientation trajectories of the simulator.
namespace trajectory {

/// The paper's static sweep: φ = start, start + step, … up to start + turn (inclusive), in degrees.
Trajectory sweep(double startDeg, double stepDeg, double turnDeg = 360.0);
/// The paper's dynamic shake: φ back and forth between two angles, `samples` orientations.
Trajectory shake(double firstDeg, double secondDeg, int samples);
/// Orientations drawn uniformly over the whole rotation group (so the field direction covers the
/// sphere).
Trajectory sphere(int samples, std::uint64_t seed);
/// A turn about the sensor's z axis only: `samples` orientations spaced evenly over a full turn.
Trajectory yaw(int samples);
/// A hand turning the sensor (TumbleMotion): smooth, with pauses and tremor, `samples`
/// orientations at `rateHz`; neighbouring samples share their orientation, as on a real bench.
Trajectory tumble(int samples, double rateHz, std::uint64_t seed, double turnDegPerS = 60.0);
/// A hand that only reaches part of the sphere: the field's direction in the sensor frame wanders
/// smoothly inside a cap holding `coverage` (0 … 1) of the sphere around a direction drawn from
/// the seed, turning at about `turnDegPerS`.
Trajectory partial(int samples, double coverage, double rateHz, std::uint64_t seed,
                   const Eigen::Vector3d& worldField, double turnDegPerS = 40.0);

/// The names accepted on the command line.
enum class Kind { Sweep, Shake, Sphere, Yaw, Tumble, Partial };
std::optional<Kind> kindFromName(const QString& name);

} // namespace trajectory
} // namespace magbench
