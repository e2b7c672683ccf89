#include "PaperModel.h"

#include <Eigen/LU>

namespace magbench {

PaperModel::PaperModel(const PaperParams& params, Projection projection)
    : m_params(params), m_projection(projection)
{
    const Eigen::Matrix3d c = Eigen::Vector3d(params.kx, params.ky, params.kz).asDiagonal();
    m_gain = c * projectionMatrix();
    m_inverseGain = m_gain.inverse();
}

Eigen::Matrix3d PaperModel::projectionMatrix() const
{
    // The columns of P are the images of the unit field vectors; take them from the one model
    // function.
    const auto values = m_params.toArray();
    std::array<double, PaperParams::Count> unit = values;
    unit[PaperParams::Kx] = unit[PaperParams::Ky] = unit[PaperParams::Kz] = 1.0;
    unit[PaperParams::Qx] = unit[PaperParams::Qy] = unit[PaperParams::Qz] = 0.0;
    Eigen::Matrix3d p;
    for (int col = 0; col < 3; ++col) {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(col);
        Eigen::Vector3d y;
        paperModelOutput(unit.data(), e.data(), m_projection, y.data());
        p.col(col) = y;
    }
    return p;
}

Eigen::Vector3d PaperModel::output(const Eigen::Vector3d& b) const
{
    const auto values = m_params.toArray();
    Eigen::Vector3d y;
    paperModelOutput(values.data(), b.data(), m_projection, y.data());
    return y;
}

Eigen::Vector3d PaperModel::correct(const Eigen::Vector3d& y) const
{
    return m_inverseGain * (y - m_params.offset);
}

AffineModel PaperModel::toAffine() const
{
    return AffineModel(m_inverseGain, m_params.offset);
}

Eigen::Matrix3d PaperModel::closedFormInverseGain(const PaperParams& p)
{
    Eigen::Matrix3d m;
    m << 1.0 / p.kx, -p.beta / p.ky, (p.alpha * p.beta - p.gamma) / p.kz, //
        0.0, 1.0 / p.ky, -p.alpha / p.kz,                                 //
        0.0, 0.0, 1.0 / p.kz;
    return m;
}

} // namespace magbench
