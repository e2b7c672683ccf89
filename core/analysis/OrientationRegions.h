#pragma once

#include "io/Language.h"

#include <Eigen/Core>

#include <QString>

#include <vector>

namespace magbench {

/// Twelve regions of the sphere of field directions in the sensor frame, around the vertices of
/// an icosahedron (each about 8 % of the sphere, all alike): what the calibration leaves out, one
/// at a time, to see whether a model predicts orientations it has not seen.
namespace orientationregion {

constexpr int kRegions = 12;

/// The region a direction (any length but zero) falls in: its nearest vertex.
int of(const Eigen::Vector3d& direction);
/// The unit vector at the middle of a region.
Eigen::Vector3d centre(int region);
/// The region of every sample, seen from `centre` (the raw samples' ellipsoid centre); -1 for a
/// sample at the centre itself.
std::vector<int> ofSamples(const std::vector<Eigen::Vector3d>& samples,
                           const Eigen::Vector3d& centre);
/// "the field directions around (+0.53, +0.85, +0.00)", for messages (in the language shown).
QString describe(int region);
/// The same in the language shown and in English.
language::Text describeText(int region);

} // namespace orientationregion
} // namespace magbench
