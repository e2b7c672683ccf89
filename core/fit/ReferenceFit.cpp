#include "ReferenceFit.h"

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

/// Stops the solver when the caller's cancel hook says so.
class CancelCallback : public ceres::IterationCallback
{
public:
    explicit CancelCallback(std::function<bool()> cancel) : m_cancel(std::move(cancel)) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override
    {
        return m_cancel && m_cancel() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
    }

private:
    std::function<bool()> m_cancel;
};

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

/// The sensor axis about which every reference direction keeps the same angle, if there is one.
std::optional<Eigen::Vector3d> singleTurnAxis(const std::vector<Eigen::Vector3d>& refs)
{
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    int count = 0;
    for (const auto& r : refs) {
        if (r.norm() > 0.0) {
            mean += r.normalized();
            ++count;
        }
    }
    if (count < 3)
        return std::nullopt;
    mean /= count;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& r : refs) {
        if (r.norm() > 0.0) {
            const Eigen::Vector3d d = r.normalized() - mean;
            cov += d * d.transpose();
        }
    }
    cov /= count;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    if (eig.eigenvalues()(0) > 1e-12 * std::max(eig.eigenvalues()(2), 1e-300))
        return std::nullopt;
    Eigen::Vector3d axis = eig.eigenvectors().col(0);
    // Point it the way its largest component points, so the message reads naturally.
    Eigen::Index largest = 0;
    axis.cwiseAbs().maxCoeff(&largest);
    if (axis(largest) < 0.0)
        axis = -axis;
    return axis;
}

QString adviceFor(const std::vector<QStringList>& groups, const std::vector<Eigen::Vector3d>& refs,
                  const QString& verdict)
{
    QStringList pairs;
    bool offsets = false;
    for (const auto& g : groups) {
        pairs << g.join(QStringLiteral(" and "));
        for (const auto& name : g)
            offsets = offsets || name.startsWith(QLatin1Char('q'));
    }
    QString text = QStringLiteral("The data %1 %2.").arg(verdict, pairs.join("; "));
    if (const auto axis = singleTurnAxis(refs)) {
        text += QStringLiteral(" The field kept one fixed angle to the sensor axis (%1, %2, %3): "
                               "the sensor was turned about that axis only.")
                    .arg(axis->x(), 0, 'f', 3)
                    .arg(axis->y(), 0, 'f', 3)
                    .arg(axis->z(), 0, 'f', 3);
    }
    text += QStringLiteral(" Rotate the sensor about a second axis as well (tip it nose up and "
                           "down, or roll it) so that the field moves along every sensor axis");
    if (offsets)
        text += QStringLiteral(", or hold the offsets at values measured separately "
                               "(magbench-cli: --fix-offset X,Y,Z)");
    return text + QLatin1Char('.');
}

QString checkInput(const std::vector<Eigen::Vector3d>& outputs,
                   const std::vector<Eigen::Vector3d>& references, int freeCount)
{
    if (outputs.size() != references.size())
        return QStringLiteral("%1 outputs but %2 reference vectors: they must pair up")
            .arg(outputs.size())
            .arg(references.size());
    if (freeCount == 0)
        return QStringLiteral("every parameter is held: there is nothing to fit");
    if (static_cast<int>(outputs.size()) < freeCount)
        return QStringLiteral("%1 samples is fewer than the %2 parameters to fit")
            .arg(outputs.size())
            .arg(freeCount);
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        if (!outputs[i].allFinite() || !references[i].allFinite())
            return QStringLiteral("sample %1 is not a finite number").arg(i + 1);
    }
    return {};
}

/// The linearised problem r(θ) = R·(θ − θ̂), whose Jacobian is the compressed factor R.
class SquareRootInformation : public ceres::CostFunction
{
public:
    explicit SquareRootInformation(Eigen::MatrixXd r) : m_r(std::move(r))
    {
        set_num_residuals(static_cast<int>(m_r.rows()));
        mutable_parameter_block_sizes()->push_back(static_cast<int>(m_r.cols()));
    }

    bool Evaluate(double const* const* params, double* residuals, double** jacobians) const override
    {
        const auto n = m_r.cols();
        Eigen::Map<Eigen::VectorXd>(residuals, m_r.rows()) =
            m_r * Eigen::Map<const Eigen::VectorXd>(params[0], n);
        if (jacobians && jacobians[0]) {
            Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
                jacobians[0], m_r.rows(), n) = m_r;
        }
        return true;
    }

private:
    Eigen::MatrixXd m_r;
};

/// (JᵀJ)⁻¹ from Ceres' Covariance, the `nullity` smallest eigenvalues dropped; empty on failure.
Eigen::MatrixXd ceresCovariance(const Eigen::MatrixXd& r, int nullity)
{
    const int n = static_cast<int>(r.cols());
    std::vector<double> theta(n, 0.0);
    ceres::Problem problem;
    problem.AddResidualBlock(new SquareRootInformation(r), nullptr, theta.data());
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    co.null_space_rank = nullity;
    co.min_reciprocal_condition_number = 1e-30;
    co.num_threads = 1;
    ceres::Covariance covariance(co);
    const std::vector<std::pair<const double*, const double*>> blocks = {
        {theta.data(), theta.data()}};
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cov(n, n);
    if (!covariance.Compute(blocks, &problem) ||
        !covariance.GetCovarianceBlock(theta.data(), theta.data(), cov.data()))
        return {};
    return cov;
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
    report.correlation.setZero();
    std::vector<int> freeIndex;
    for (int i = 0; i < N; ++i) {
        report.held[i] = options.held[i].has_value();
        if (!report.held[i])
            freeIndex.push_back(i);
    }
    const int nFree = static_cast<int>(freeIndex.size());
    report.error = checkInput(outputs, references, nFree);
    if (!report.error.isEmpty())
        return report;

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
        for (int i = 0; i < N; ++i) {
            if (report.held[i])
                constant.push_back(i);
        }
        problem.SetManifold(x.data(), new ceres::SubsetManifold(N, constant));
    }

    ceres::Solver::Options so;
    so.minimizer_type = ceres::TRUST_REGION;
    so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    so.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
    so.max_num_iterations = options.maxIterations;
    so.function_tolerance = 1e-12;
    so.gradient_tolerance = 1e-12;
    so.parameter_tolerance = 1e-12;
    so.num_threads = 1;
    so.logging_type = ceres::SILENT;
    CancelCallback cancel(options.cancel);
    if (options.cancel)
        so.callbacks.push_back(&cancel);
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    if (summary.termination_type == ceres::USER_FAILURE) {
        report.error = QStringLiteral("cancelled");
        return report;
    }
    if (!summary.IsSolutionUsable()) {
        report.error = QStringLiteral("the fit did not converge: %1")
                           .arg(QString::fromStdString(summary.message));
        return report;
    }
    report.iterations = static_cast<int>(summary.iterations.size());
    const int dof = 3 * report.samples;
    report.residualRms = std::sqrt(2.0 * summary.final_cost / dof);

    // Jacobian over the free parameters, from the same automatic derivatives the solver uses.
    using Jet = ceres::Jet<double, N>;
    std::array<Jet, N> px;
    for (int i = 0; i < N; ++i)
        px[i] = Jet(x[i], i);
    Eigen::MatrixXd jac(dof, nFree);
    for (std::size_t s = 0; s < outputs.size(); ++s) {
        Jet r[3];
        ReferenceResidual<1>(&outputs[s], &references[s], options.projection)(px.data(), r);
        for (int a = 0; a < 3; ++a) {
            for (int c = 0; c < nFree; ++c)
                jac(3 * static_cast<Eigen::Index>(s) + a, c) = r[a].v[freeIndex[c]];
        }
    }
    const CompressedJacobian compressed = identifiability::compress(std::move(jac));
    report.identifiability = identifiability::analyze(compressed);
    const int nullity = nFree - report.identifiability.rank;

    std::array<bool, N> undetermined{};
    for (int u : report.identifiability.undetermined) {
        undetermined[freeIndex[u]] = true;
        report.undeterminedNames << PaperParams::names()[freeIndex[u]];
    }
    for (const auto& g : report.identifiability.groups) {
        QStringList names;
        for (int u : g)
            names << PaperParams::names()[freeIndex[u]];
        report.confoundedGroups.push_back(names);
    }
    if (!report.identifiability.identifiable)
        report.advice = adviceFor(report.confoundedGroups, references, "cannot tell apart");

    // Covariance from Ceres, evaluated on the QR-compressed Jacobian (n rows with the same JᵀJ as
    // the 3N of the samples, so it costs nothing at any N). Where the data leave directions open,
    // their eigenvalues are dropped, so the parameters the data do fix still get an honest σ.
    Eigen::Matrix<double, N, N> cov;
    cov.setConstant(std::numeric_limits<double>::quiet_NaN());
    const Eigen::MatrixXd freeCov = ceresCovariance(compressed.unscaledR(), nullity);
    if (freeCov.size() > 0) {
        for (int a = 0; a < nFree; ++a) {
            for (int c = 0; c < nFree; ++c)
                cov(freeIndex[a], freeIndex[c]) = freeCov(a, c);
        }
    }
    // Ceres assumes unit-variance residuals; scale by the residual variance actually seen.
    const int redundancy = dof - report.identifiability.rank;
    const double s2 = redundancy > 0 ? 2.0 * summary.final_cost / redundancy : 0.0;

    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::array<double, N> estimate = x;
    for (int i = 0; i < N; ++i) {
        report.determined[i] = report.held[i] || !undetermined[i];
        if (report.held[i]) {
            report.sigma[i] = 0.0;
        } else if (undetermined[i]) {
            report.sigma[i] = nan;
            estimate[i] = nan;
        } else {
            report.sigma[i] = std::sqrt(std::max(0.0, cov(i, i) * s2));
        }
    }
    report.params = PaperParams::fromArray(estimate.data());
    for (int i = 0; i < N; ++i) {
        for (int j = 0; j < N; ++j) {
            const bool fitted = !report.held[i] && !report.held[j];
            if (!fitted) {
                report.correlation(i, j) = i == j ? 1.0 : 0.0;
            } else if (undetermined[i] || undetermined[j]) {
                report.correlation(i, j) = nan;
            } else {
                const double d = std::sqrt(cov(i, i) * cov(j, j));
                report.correlation(i, j) = d > 0.0 ? cov(i, j) / d : (i == j ? 1.0 : 0.0);
                if (i != j)
                    report.maxAbsCorrelation =
                        std::max(report.maxAbsCorrelation, std::abs(report.correlation(i, j)));
                if (i < j &&
                    std::abs(report.correlation(i, j)) > ReferenceFitReport::kStrongCorrelation)
                    report.stronglyCorrelated.push_back(
                        {PaperParams::names()[i], PaperParams::names()[j]});
            }
        }
    }
    report.wellDetermined =
        report.identifiability.identifiable && report.stronglyCorrelated.empty();
    if (report.identifiability.identifiable && !report.wellDetermined)
        report.advice = adviceFor(report.stronglyCorrelated, references, "can barely tell apart");
    report.ok = true;
    return report;
}

QJsonObject ReferenceFitReport::toJson() const
{
    QJsonObject o;
    if (!ok) {
        o.insert("ok", false);
        o.insert("error", error);
        return o;
    }
    auto number = [](double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); };
    const auto values = params.toArray();
    QJsonObject sig;
    QJsonArray heldNames;
    for (int i = 0; i < N; ++i) {
        o.insert(PaperParams::names()[i], number(values[i]));
        sig.insert(PaperParams::names()[i], number(sigma[i]));
        if (held[i])
            heldNames.append(PaperParams::names()[i]);
    }
    o.insert("ok", true);
    o.insert("sigma", sig);
    o.insert("held", heldNames);
    o.insert("identifiable", identifiability.identifiable);
    o.insert("rank", identifiability.rank);
    o.insert("free_parameters", identifiability.freeCount);
    o.insert("undetermined", QJsonArray::fromStringList(undeterminedNames));
    QJsonArray groups;
    for (const auto& g : confoundedGroups)
        groups.append(QJsonArray::fromStringList(g));
    o.insert("confounded", groups);
    if (!advice.isEmpty())
        o.insert("advice", advice);
    QJsonArray sv;
    for (double v : identifiability.singularValues)
        sv.append(v);
    o.insert("relative_singular_values", sv);
    o.insert("residual_rms_nT", residualRms);
    o.insert("max_abs_correlation", maxAbsCorrelation);
    QJsonArray weak;
    for (const auto& pair : stronglyCorrelated)
        weak.append(QJsonArray::fromStringList(pair));
    o.insert("strongly_correlated", weak);
    o.insert("well_determined", wellDetermined);
    o.insert("samples", samples);
    o.insert("iterations", iterations);
    return o;
}

} // namespace magbench
