#pragma once

#include "AffineModel.h"
#include "PaperParams.h"

#include <Eigen/Core>

#include <cmath>

namespace magbench {

/// Which axis projection P the model uses: the small-angle form (paper eq. 2) or the exact one (eq.
/// 1).
enum class Projection { SmallAngle, ExactAngle };

/// Sensor output Y = C·P·B + Q for parameters in PaperParams::Index order. Templated so the fit
/// can differentiate it automatically; the only place where the paper's equations are written.
template <typename T> void paperModelOutput(const T* p, const T* b, Projection projection, T* y)
{
    using std::cos;
    using std::sin;
    using std::sqrt;
    const T& alpha = p[PaperParams::Alpha];
    const T& beta = p[PaperParams::Beta];
    const T& gamma = p[PaperParams::Gamma];
    T x1, y1;
    if (projection == Projection::SmallAngle) {
        x1 = b[0] + beta * b[1] + gamma * b[2];
        y1 = b[1] + alpha * b[2];
    } else {
        // x1 is a unit vector whose y and z components are sin β and sin γ.
        const T sb = sin(beta), sg = sin(gamma);
        x1 = sqrt(T(1.0) - sb * sb - sg * sg) * b[0] + sb * b[1] + sg * b[2];
        y1 = cos(alpha) * b[1] + sin(alpha) * b[2];
    }
    y[0] = p[PaperParams::Kx] * x1 + p[PaperParams::Qx];
    y[1] = p[PaperParams::Ky] * y1 + p[PaperParams::Qy];
    y[2] = p[PaperParams::Kz] * b[2] + p[PaperParams::Qz];
}

/// The paper's 9-parameter sensor error model and its correction B = (C·P)⁻¹·(Y − Q).
class PaperModel
{
public:
    explicit PaperModel(const PaperParams& params = {},
                        Projection projection = Projection::SmallAngle);

    const PaperParams& params() const { return m_params; }
    Projection projection() const { return m_projection; }

    /// The axis projection matrix P.
    Eigen::Matrix3d projectionMatrix() const;
    /// The gain matrix C·P that maps the true field to the output (less the offset).
    Eigen::Matrix3d gain() const { return m_gain; }
    /// (C·P)⁻¹, computed numerically.
    Eigen::Matrix3d inverseGain() const { return m_inverseGain; }

    /// What the sensor outputs for the true field b (nT).
    Eigen::Vector3d output(const Eigen::Vector3d& b) const;
    /// The true field recovered from the output y (nT).
    Eigen::Vector3d correct(const Eigen::Vector3d& y) const;

    /// The same correction written as B = A·(Y − b).
    AffineModel toAffine() const;

    /// The closed form of (C·P)⁻¹ for the small-angle P, as written out in paper-model.md.
    static Eigen::Matrix3d closedFormInverseGain(const PaperParams& params);

private:
    PaperParams m_params;
    Projection m_projection;
    Eigen::Matrix3d m_gain;
    Eigen::Matrix3d m_inverseGain;
};

} // namespace magbench
