#pragma once

#include <Eigen/Core>

#include <vector>

namespace magbench {

/// The paper's shake error of a series of field vectors: the change of the total field |B|
/// between adjacent samples, which a moving platform reads as a spurious field change.
struct ShakeStats
{
    int samples = 0;
    double fieldMin = 0.0, fieldMax = 0.0; ///< range of the total field (nT)
    double shakeMax = 0.0;                 ///< largest |ΔF| between adjacent samples (nT)
    double shakeMean = 0.0, shakeRms = 0.0;
    double shakeP50 = 0.0, shakeP95 = 0.0, shakeP99 = 0.0; ///< distribution of |ΔF|
    std::vector<double> totalField;                        ///< |B| of each sample
    std::vector<double> shake; ///< signed ΔF, one fewer than the samples
};

/// Counts of values in equal bins between lo and hi.
struct Histogram
{
    double lo = 0.0, hi = 0.0;
    std::vector<int> counts;
};

namespace shake {

/// Total field of each vector.
std::vector<double> totalField(const std::vector<Eigen::Vector3d>& vectors);
/// Full shake statistics of a series (raw output, or output after a correction).
ShakeStats analyze(const std::vector<Eigen::Vector3d>& vectors);
/// Histogram of values over their own range.
Histogram histogram(const std::vector<double>& values, int bins);

} // namespace shake
} // namespace magbench
