#include "AffineModel.h"

#include <Eigen/LU>

#include <QJsonArray>

namespace magbench {

AffineModel::AffineModel(const Eigen::Matrix3d& matrix, const Eigen::Vector3d& offset)
    : m_matrix(matrix), m_offset(offset)
{
}

Eigen::Vector3d AffineModel::output(const Eigen::Vector3d& b) const
{
    return m_matrix.partialPivLu().solve(b) + m_offset;
}

QJsonObject AffineModel::toJson() const
{
    QJsonArray rows;
    for (int r = 0; r < 3; ++r)
        rows.append(QJsonArray{m_matrix(r, 0), m_matrix(r, 1), m_matrix(r, 2)});
    QJsonObject o;
    o.insert("matrix", rows);
    o.insert("offset_nT", QJsonArray{m_offset.x(), m_offset.y(), m_offset.z()});
    return o;
}

} // namespace magbench
