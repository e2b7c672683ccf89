#pragma once

#include <Eigen/Core>

#include <vector>

namespace magbench {

/// Equal-area cells on the sphere of field directions in the sensor frame: 100 cells laid out as
/// MotionCal's (a polar cap, 15 temperate and 34 tropical cells in each hemisphere).
class SphereCoverage
{
public:
    static constexpr int kCells = 100;

    SphereCoverage();

    /// Counts one direction (any length but zero).
    void add(const Eigen::Vector3d& direction);
    /// Counts every direction of a series.
    void addAll(const std::vector<Eigen::Vector3d>& directions);
    void clear();

    /// The cell a direction falls in, 0 … kCells − 1.
    static int cellOf(const Eigen::Vector3d& direction);
    /// A cell's extent: z from top to bottom, longitude from lon0 to lon1 (rad, 0 … 2π).
    struct Bounds
    {
        double zTop, zBottom, lon0, lon1;
    };
    static Bounds cellBounds(int cell);
    /// The unit vector at the centre of a cell.
    static Eigen::Vector3d cellCenter(int cell);

    int count(int cell) const { return m_counts[cell]; }
    /// Share of cells holding at least `minimum` directions.
    double coverage(int minimum = 1) const;
    /// The centre of the largest empty region: the empty cell farthest from every filled one.
    /// Nothing to suggest when no cell is empty.
    bool nextDirection(Eigen::Vector3d* direction) const;

private:
    std::vector<int> m_counts;
};

} // namespace magbench
