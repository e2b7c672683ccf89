#include "EllipsoidFit.h"

#include <QCoreApplication>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>

namespace magbench {

Eigen::Matrix3d Ellipsoid::sphereMap(double radius) const
{
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(shape);
    return radius * eig.operatorSqrt();
}

double Ellipsoid::meanRadius(const std::vector<Eigen::Vector3d>& samples) const
{
    double sum = 0.0;
    for (const auto& y : samples)
        sum += (y - center).norm();
    return samples.empty() ? 0.0 : sum / static_cast<double>(samples.size());
}

std::optional<Ellipsoid> fitEllipsoid(const std::vector<Eigen::Vector3d>& samples, QString* error,
                                      QString* errorEnglish)
{
    auto fail = [&](const char* why) -> std::optional<Ellipsoid> {
        if (error)
            *error = QCoreApplication::translate("fit", why);
        if (errorEnglish)
            *errorEnglish = QString::fromUtf8(why);
        return std::nullopt;
    };
    if (samples.size() < 10)
        return fail(QT_TRANSLATE_NOOP("fit", "an ellipsoid needs at least 10 samples"));

    // Centre and scale first so that the 10×10 scatter matrix is well conditioned.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& y : samples)
        mean += y;
    mean /= static_cast<double>(samples.size());
    double scale = 0.0;
    for (const auto& y : samples)
        scale += (y - mean).squaredNorm();
    scale = std::sqrt(scale / static_cast<double>(samples.size()));
    if (!(scale > 0.0) || !std::isfinite(scale))
        return fail(QT_TRANSLATE_NOOP("fit", "the samples do not move: no ellipsoid to fit"));

    // Scatter matrix of the design rows [x², y², z², 2yz, 2xz, 2xy, 2x, 2y, 2z, 1].
    Eigen::Matrix<double, 10, 10> s = Eigen::Matrix<double, 10, 10>::Zero();
    for (const auto& raw : samples) {
        const Eigen::Vector3d p = (raw - mean) / scale;
        Eigen::Matrix<double, 10, 1> d;
        d << p.x() * p.x(), p.y() * p.y(), p.z() * p.z(), 2 * p.y() * p.z(), 2 * p.x() * p.z(),
            2 * p.x() * p.y(), 2 * p.x(), 2 * p.y(), 2 * p.z(), 1.0;
        s.selfadjointView<Eigen::Lower>().rankUpdate(d);
    }
    s = s.selfadjointView<Eigen::Lower>();
    const Eigen::Matrix<double, 6, 6> s11 = s.topLeftCorner<6, 6>();
    const Eigen::Matrix<double, 6, 4> s12 = s.topRightCorner<6, 4>();
    const Eigen::Matrix<double, 4, 4> s22 = s.bottomRightCorner<4, 4>();
    const Eigen::FullPivLU<Eigen::Matrix<double, 4, 4>> s22lu(s22);
    if (!s22lu.isInvertible())
        return fail(
            QT_TRANSLATE_NOOP("fit", "the samples are degenerate (all in one plane or line)"));
    const Eigen::Matrix<double, 4, 6> s22is21 = s22lu.solve(s12.transpose());

    // Li & Griffiths' constraint kJ − I² = 1 with k = 4, which only an ellipsoid satisfies:
    // vᵀ·C·v for the six quadratic coefficients.
    Eigen::Matrix<double, 6, 6> c = Eigen::Matrix<double, 6, 6>::Zero();
    c.topLeftCorner<3, 3>() << -1, 1, 1, 1, -1, 1, 1, 1, -1;
    c.bottomRightCorner<3, 3>() = -4.0 * Eigen::Matrix3d::Identity();
    const Eigen::Matrix<double, 6, 6> e = c.inverse() * (s11 - s12 * s22is21);

    // The solution satisfies the constraint (vᵀCv > 0). With noise exactly one eigenvector does,
    // with a positive eigenvalue; with exact data the solution's eigenvalue is zero, so take the
    // smallest residual vᵀS̃v/vᵀCv among the eigenvectors that satisfy it.
    const Eigen::Matrix<double, 6, 6> reduced = s11 - s12 * s22is21;
    Eigen::EigenSolver<Eigen::Matrix<double, 6, 6>> es(e);
    int best = -1;
    double bestResidual = 0.0;
    for (int i = 0; i < 6; ++i) {
        if (std::abs(es.eigenvalues()(i).imag()) > 1e-9 * std::abs(es.eigenvalues()(i)))
            continue;
        const Eigen::Matrix<double, 6, 1> v = es.eigenvectors().col(i).real();
        const double constraint = v.dot(c * v);
        if (!(constraint > 0.0))
            continue;
        const double residual = v.dot(reduced * v) / constraint;
        if (best < 0 || residual < bestResidual) {
            best = i;
            bestResidual = residual;
        }
    }
    if (best < 0)
        return fail(QT_TRANSLATE_NOOP("fit", "the samples do not describe an ellipsoid"));
    Eigen::Matrix<double, 6, 1> v1 = es.eigenvectors().col(best).real();
    const Eigen::Matrix<double, 4, 1> v2 = -s22is21 * v1;

    Eigen::Matrix3d m;
    m << v1(0), v1(5), v1(4), //
        v1(5), v1(1), v1(3),  //
        v1(4), v1(3), v1(2);
    const Eigen::Vector3d u(v2(0), v2(1), v2(2));
    const double d = v2(3);
    const Eigen::FullPivLU<Eigen::Matrix3d> mlu(m);
    if (!mlu.isInvertible())
        return fail(QT_TRANSLATE_NOOP("fit", "the samples do not describe an ellipsoid"));
    const Eigen::Vector3d centerScaled = -mlu.solve(u);
    const double k = centerScaled.dot(m * centerScaled) - d;
    Eigen::Matrix3d shape = m / k;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> check(shape);
    if (!(k != 0.0) || !(check.eigenvalues().minCoeff() > 0.0))
        return fail(QT_TRANSLATE_NOOP("fit", "the samples do not describe an ellipsoid"));

    Ellipsoid el;
    el.center = mean + scale * centerScaled;
    el.shape = shape / (scale * scale);
    return el;
}

} // namespace magbench
