#include "ReferenceFit.h"

#include "LmSolve.h"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <QJsonArray>

#include <cmath>
#include <limits>
#include <memory>

namespace magbench {
namespace {

constexpr int N = PaperParams::Count;

/// Residuals of K consecutive samples: model output for the known field minus the measured
/// output (nT). Blocks of many samples keep Ceres' per-block overhead small at large N.
template <int K> struct ReferenceResidual
{
    ReferenceResidual(const Eigen::Vector3d* y, const Eigen::Vector3d* b, Projection projection)
        : m_y(y), m_b(b), m_projection(projection)
    {
    }

    template <typename T> bool operator()(const T* params, T* residual) const
    {
        for (int k = 0; k < K; ++k) {
            const T b[3] = {T(m_b[k].x()), T(m_b[k].y()), T(m_b[k].z())};
            T y[3];
            paperModelOutput(params, b, m_projection, y);
            for (int a = 0; a < 3; ++a)
                residual[3 * k + a] = y[a] - T(m_y[k][a]);
        }
        return true;
    }

    const Eigen::Vector3d* m_y; ///< the caller's samples, which outlive the problem
    const Eigen::Vector3d* m_b;
    Projection m_projection;
};

constexpr int kBlockSamples = 16;

template <int K>
void addResiduals(ceres::Problem& problem, const Eigen::Vector3d* y, const Eigen::Vector3d* b,
                  Projection projection, double* x)
{
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ReferenceResidual<K>, 3 * K, N>(
                                 new ReferenceResidual<K>(y, b, projection)),
                             nullptr, x);
}

/// Closed-form start: Y = M·B + Q is linear in the upper-triangular M and in Q, so each output
/// axis is a small linear least-squares problem (minimum norm where the data leave it open). For
/// the small-angle model with free (or held) offsets this is already the optimum.
std::array<double, N> linearStart(const std::vector<Eigen::Vector3d>& y,
                                  const std::vector<Eigen::Vector3d>& b,
                                  const std::array<std::optional<double>, N>& held)
{
    const Eigen::Index n = static_cast<Eigen::Index>(y.size());
    double scale = 0.0;
    for (const auto& v : b)
        scale = std::max(scale, v.cwiseAbs().maxCoeff());
    scale = scale > 0.0 ? scale : 1.0;

    // Returns the coefficients of field components axis..z, then the offset.
    auto solveAxis = [&](int axis) {
        const std::optional<double> offset = held[PaperParams::Qx + axis];
        const int fieldCols = 3 - axis;
        const int cols = fieldCols + (offset ? 0 : 1);
        Eigen::MatrixXd a(n, cols);
        Eigen::VectorXd rhs(n);
        for (Eigen::Index i = 0; i < n; ++i) {
            for (int c = 0; c < fieldCols; ++c)
                a(i, c) = b[i][axis + c] / scale;
            if (!offset)
                a(i, fieldCols) = 1.0;
            rhs(i) = y[i][axis] - offset.value_or(0.0);
        }
        Eigen::VectorXd x = a.completeOrthogonalDecomposition().solve(rhs);
        x.head(fieldCols) /= scale;
        Eigen::VectorXd full(fieldCols + 1);
        full << x.head(fieldCols), offset ? *offset : x(fieldCols);
        return full;
    };
    const Eigen::VectorXd ex = solveAxis(0), ey = solveAxis(1), ez = solveAxis(2);

    std::array<double, N> p{};
    p[PaperParams::Kx] = ex(0);
    p[PaperParams::Beta] = ex(0) != 0.0 ? ex(1) / ex(0) : 0.0;
    p[PaperParams::Gamma] = ex(0) != 0.0 ? ex(2) / ex(0) : 0.0;
    p[PaperParams::Qx] = ex(3);
    p[PaperParams::Ky] = ey(0);
    p[PaperParams::Alpha] = ey(0) != 0.0 ? ey(1) / ey(0) : 0.0;
    p[PaperParams::Qy] = ey(2);
    p[PaperParams::Kz] = ez(0);
    p[PaperParams::Qz] = ez(1);
    // A nonsense start (no field along an axis) falls back to the ideal sensor.
    for (int k : {PaperParams::Kx, PaperParams::Ky, PaperParams::Kz}) {
        if (!(p[k] > 0.0) || !std::isfinite(p[k]))
            p[k] = 1.0;
    }
    for (double& v : p) {
        if (!std::isfinite(v))
            v = 0.0;
    }
    return p;
}

language::Text checkInput(const std::vector<Eigen::Vector3d>& outputs,
                          const std::vector<Eigen::Vector3d>& references, int freeCount)
{
    using language::Text;
    if (outputs.size() != references.size())
        return Text::of("fit", QT_TRANSLATE_NOOP("fit", "%1 outputs but %2 reference vectors: "
                                                        "they must pair up"))
            .arg(outputs.size())
            .arg(references.size());
    if (freeCount == 0)
        return Text::of("fit", QT_TRANSLATE_NOOP("fit", "every parameter is held: there is "
                                                        "nothing to fit"));
    if (static_cast<int>(outputs.size()) < freeCount)
        return Text::of("fit", QT_TRANSLATE_NOOP("fit", "%1 samples is fewer than the %2 "
                                                        "parameters to fit"))
            .arg(outputs.size())
            .arg(freeCount);
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        if (!outputs[i].allFinite() || !references[i].allFinite())
            return Text::of("fit", QT_TRANSLATE_NOOP("fit", "sample %1 is not a finite number"))
                .arg(i + 1);
    }
    return {};
}

} // namespace

void ReferenceFitOptions::holdOffsets(const Eigen::Vector3d& q)
{
    held[PaperParams::Qx] = q.x();
    held[PaperParams::Qy] = q.y();
    held[PaperParams::Qz] = q.z();
}

ReferenceFitReport fitReference(const std::vector<Eigen::Vector3d>& outputs,
                                const std::vector<Eigen::Vector3d>& references,
                                const ReferenceFitOptions& options)
{
    ReferenceFitReport report;
    report.samples = static_cast<int>(outputs.size());
    std::vector<int> freeIndex;
    std::vector<bool> held(N);
    for (int i = 0; i < N; ++i) {
        held[i] = options.held[i].has_value();
        if (!held[i])
            freeIndex.push_back(i);
    }
    const int nFree = static_cast<int>(freeIndex.size());
    language::Text failure = checkInput(outputs, references, nFree);
    if (!failure.isEmpty()) {
        report.error = failure.shown;
        report.errorEnglish = failure.english;
        return report;
    }

    std::array<double, N> x = linearStart(outputs, references, options.held);
    for (int i = 0; i < N; ++i) {
        if (options.held[i])
            x[i] = *options.held[i];
    }

    ceres::Problem problem;
    std::size_t i = 0;
    for (; i + kBlockSamples <= outputs.size(); i += kBlockSamples)
        addResiduals<kBlockSamples>(problem, &outputs[i], &references[i], options.projection,
                                    x.data());
    for (; i < outputs.size(); ++i)
        addResiduals<1>(problem, &outputs[i], &references[i], options.projection, x.data());
    if (nFree < N) {
        std::vector<int> constant;
        for (int k = 0; k < N; ++k) {
            if (held[k])
                constant.push_back(k);
        }
        problem.SetManifold(x.data(), new ceres::SubsetManifold(N, constant));
    }

    ceres::Solver::Summary summary;
    if (!solveLm(problem, options.maxIterations, options.cancel, &summary, &failure)) {
        report.error = failure.shown;
        report.errorEnglish = failure.english;
        return report;
    }
    report.iterations = static_cast<int>(summary.iterations.size());
    const int dof = 3 * report.samples;
    report.residualRms = std::sqrt(2.0 * summary.final_cost / dof);

    // Jacobian over the free parameters, from the same automatic derivatives the solver uses.
    using Jet = ceres::Jet<double, N>;
    std::array<Jet, N> px;
    for (int k = 0; k < N; ++k)
        px[k] = Jet(x[k], k);
    AssessmentInput in;
    in.jacobian.resize(dof, nFree);
    for (std::size_t s = 0; s < outputs.size(); ++s) {
        Jet r[3];
        ReferenceResidual<1>(&outputs[s], &references[s], options.projection)(px.data(), r);
        for (int a = 0; a < 3; ++a) {
            for (int c = 0; c < nFree; ++c)
                in.jacobian(3 * static_cast<Eigen::Index>(s) + a, c) = r[a].v[freeIndex[c]];
        }
    }
    for (const auto& name : PaperParams::names())
        in.names << name;
    in.values.assign(x.begin(), x.end());
    in.held = held;
    in.residualSumSquares = 2.0 * summary.final_cost;
    in.directions = references;
    double meanField = 0.0;
    for (const auto& b : references)
        meanField += b.norm() / static_cast<double>(references.size());
    in.sigmaLimit = defaultSigmaLimits(in.names, meanField);
    report.stats = assessParameters(std::move(in));
    report.params = PaperParams::fromArray(report.stats.values.data());
    report.ok = true;
    return report;
}

QJsonObject ReferenceFitReport::toJson() const
{
    if (!ok)
        return {{"ok", false}, {"error", errorEnglish.isEmpty() ? error : errorEnglish}};
    QJsonObject o = stats.toJson();
    o.insert("ok", true);
    o.insert("residual_rms_nT", residualRms);
    o.insert("samples", samples);
    o.insert("iterations", iterations);
    return o;
}

} // namespace magbench
