#pragma once

#include <Eigen/Core>

#include <vector>

namespace magbench {

/// Samples of one session: time (s), raw output (nT) and, where known, the true field (nT).
struct Recording
{
    std::vector<double> time;
    std::vector<Eigen::Vector3d> output;
    std::vector<Eigen::Vector3d> reference; ///< empty when the true field is not known
    std::vector<int> line; ///< the file line of each sample, when read from a file, else empty

    int size() const { return static_cast<int>(output.size()); }
    bool hasReference() const { return !reference.empty() && reference.size() == output.size(); }
};

} // namespace magbench
