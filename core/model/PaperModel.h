#pragma once

#include "AffineModel.h"
#include "PaperParams.h"

#include <Eigen/Core>

#include <cmath>

namespace magbench {

/// Which axis projection P the model uses: the small-angle form (paper eq. 2) or the exact one (eq.
/// 1).
enum class Projection { SmallAngle, ExactAngle };

/// The six entries of the upper-triangular gain G = C·P (G11, G12, G13, G22, G23, G33) for
/// parameters in PaperParams::Index order. Templated so that fits can differentiate it
/// automatically; the only place where the paper's axis equations are written.
template <typename T> void paperGain(const T* p, Projection projection, T* g)
{
    using std::cos;
    using std::sin;
    using std::sqrt;
    const T& alpha = p[PaperParams::Alpha];
    const T& beta = p[PaperParams::Beta];
    const T& gamma = p[PaperParams::Gamma];
    const T& kx = p[PaperParams::Kx];
    const T& ky = p[PaperParams::Ky];
    if (projection == Projection::SmallAngle) {
        g[0] = kx;
        g[1] = kx * beta;
        g[2] = kx * gamma;
        g[3] = ky;
        g[4] = ky * alpha;
    } else {
        // x1 is a unit vector whose y and z components are sin β and sin γ.
        const T sb = sin(beta), sg = sin(gamma);
        g[0] = kx * sqrt(T(1.0) - sb * sb - sg * sg);
        g[1] = kx * sb;
        g[2] = kx * sg;
        g[3] = ky * cos(alpha);
        g[4] = ky * sin(alpha);
    }
    g[5] = p[PaperParams::Kz];
}

/// Sensor output Y = C·P·B + Q.
template <typename T> void paperModelOutput(const T* p, const T* b, Projection projection, T* y)
{
    T g[6];
    paperGain(p, projection, g);
    y[0] = g[0] * b[0] + g[1] * b[1] + g[2] * b[2] + p[PaperParams::Qx];
    y[1] = g[3] * b[1] + g[4] * b[2] + p[PaperParams::Qy];
    y[2] = g[5] * b[2] + p[PaperParams::Qz];
}

/// Corrected field B = (C·P)⁻¹·(Y − Q), by back-substitution through the triangular gain.
template <typename T> void paperModelCorrect(const T* p, const T* y, Projection projection, T* b)
{
    T g[6];
    paperGain(p, projection, g);
    const T dx = y[0] - p[PaperParams::Qx], dy = y[1] - p[PaperParams::Qy],
            dz = y[2] - p[PaperParams::Qz];
    b[2] = dz / g[5];
    b[1] = (dy - g[4] * b[2]) / g[3];
    b[0] = (dx - g[1] * b[1] - g[2] * b[2]) / g[0];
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
