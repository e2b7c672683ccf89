#pragma once

#include <Eigen/Core>

#include <QJsonObject>

namespace magbench {

/// The general affine correction B = A·(Y − b): a 3×3 matrix and an offset, 12 numbers.
class AffineModel
{
public:
    AffineModel() = default;
    AffineModel(const Eigen::Matrix3d& matrix, const Eigen::Vector3d& offset);

    const Eigen::Matrix3d& matrix() const { return m_matrix; }
    const Eigen::Vector3d& offset() const { return m_offset; }

    /// The true field recovered from the output y (nT).
    Eigen::Vector3d correct(const Eigen::Vector3d& y) const { return m_matrix * (y - m_offset); }
    /// The output that the true field b produces: Y = A⁻¹·B + b.
    Eigen::Vector3d output(const Eigen::Vector3d& b) const;

    /// {"matrix": [[…],[…],[…]] row-major, "offset_nT": […]}.
    QJsonObject toJson() const;

private:
    Eigen::Matrix3d m_matrix = Eigen::Matrix3d::Identity();
    Eigen::Vector3d m_offset = Eigen::Vector3d::Zero();
};

} // namespace magbench
