#include "ScalarFit.h"

#include "EllipsoidFit.h"
#include "GroupedRefits.h"
#include "LmSolve.h"
#include "analysis/OrientationRegions.h"
#include "io/Limits.h"

#include <QCoreApplication>

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <QJsonArray>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>

namespace magbench {
namespace {

// The four parameterisations. Each maps its parameters to the corrected field; templated so that
// Ceres differentiates it. kOffset is the index of the first of the three offsets.

struct OffsetModel
{
    static constexpr int kParams = 3, kOffset = 0;
    static QStringList names() { return {"qx_nT", "qy_nT", "qz_nT"}; }
    template <typename T> static void correct(const T* p, const double* y, Projection, T* b)
    {
        for (int a = 0; a < 3; ++a)
            b[a] = T(y[a]) - p[a];
    }
    static std::vector<double> start(const Eigen::Vector3d& c, const Eigen::Matrix3d&,
                                     const Eigen::Matrix3d&)
    {
        return {c.x(), c.y(), c.z()};
    }
    static Eigen::Matrix3d matrix(const double*, Projection) { return Eigen::Matrix3d::Identity(); }
};

struct ScaleModel
{
    static constexpr int kParams = 6, kOffset = 3;
    static QStringList names() { return {"kx", "ky", "kz", "qx_nT", "qy_nT", "qz_nT"}; }
    template <typename T> static void correct(const T* p, const double* y, Projection, T* b)
    {
        for (int a = 0; a < 3; ++a)
            b[a] = (T(y[a]) - p[3 + a]) / p[a];
    }
    static std::vector<double> start(const Eigen::Vector3d& c, const Eigen::Matrix3d& u,
                                     const Eigen::Matrix3d&)
    {
        return {1.0 / u(0, 0), 1.0 / u(1, 1), 1.0 / u(2, 2), c.x(), c.y(), c.z()};
    }
    static Eigen::Matrix3d matrix(const double* p, Projection)
    {
        return Eigen::Vector3d(1.0 / p[0], 1.0 / p[1], 1.0 / p[2]).asDiagonal();
    }
};

struct Paper9Model
{
    static constexpr int kParams = 9, kOffset = 6;
    static QStringList names()
    {
        return {"alpha_rad", "beta_rad", "gamma_rad", "kx", "ky", "kz", "qx_nT", "qy_nT", "qz_nT"};
    }
    template <typename T>
    static void correct(const T* p, const double* y, Projection projection, T* b)
    {
        const T yt[3] = {T(y[0]), T(y[1]), T(y[2])};
        paperModelCorrect(p, yt, projection, b);
    }
    /// From the upper-triangular factor U = (C·P)⁻¹ of the ellipsoid, by the closed form.
    static std::vector<double> start(const Eigen::Vector3d& c, const Eigen::Matrix3d& u,
                                     const Eigen::Matrix3d&)
    {
        const double kx = 1.0 / u(0, 0), ky = 1.0 / u(1, 1), kz = 1.0 / u(2, 2);
        const double beta = -u(0, 1) * ky, alpha = -u(1, 2) * kz;
        const double gamma = alpha * beta - u(0, 2) * kz;
        return {alpha, beta, gamma, kx, ky, kz, c.x(), c.y(), c.z()};
    }
    static Eigen::Matrix3d matrix(const double* p, Projection projection)
    {
        return PaperModel(PaperParams::fromArray(p), projection).inverseGain();
    }
};

struct Affine12Model
{
    static constexpr int kParams = 9, kOffset = 6;
    static QStringList names()
    {
        return {"m11", "m22", "m33", "m12", "m13", "m23", "qx_nT", "qy_nT", "qz_nT"};
    }
    template <typename T> static void correct(const T* p, const double* y, Projection, T* b)
    {
        const T d[3] = {T(y[0]) - p[6], T(y[1]) - p[7], T(y[2]) - p[8]};
        b[0] = p[0] * d[0] + p[3] * d[1] + p[4] * d[2];
        b[1] = p[3] * d[0] + p[1] * d[1] + p[5] * d[2];
        b[2] = p[4] * d[0] + p[5] * d[1] + p[2] * d[2];
    }
    static std::vector<double> start(const Eigen::Vector3d& c, const Eigen::Matrix3d&,
                                     const Eigen::Matrix3d& s)
    {
        return {s(0, 0), s(1, 1), s(2, 2), s(0, 1), s(0, 2), s(1, 2), c.x(), c.y(), c.z()};
    }
    static Eigen::Matrix3d matrix(const double* p, Projection)
    {
        Eigen::Matrix3d m;
        m << p[0], p[3], p[4], p[3], p[1], p[5], p[4], p[5], p[2];
        return m;
    }
};

/// Residuals |B| − F of K consecutive samples; blocks of many keep Ceres' overhead small. With a
/// reference magnetometer's series, F of each sample is the field parameter times its share.
template <class Model, int K> struct ScalarResidual
{
    const Eigen::Vector3d* y; ///< the caller's samples, which outlive the problem
    const double* share;      ///< F_i / mean F of the same samples, or null for a constant field
    Projection projection;

    template <typename T> bool operator()(const T* p, const T* field, T* r) const
    {
        for (int k = 0; k < K; ++k) {
            T b[3];
            Model::correct(p, y[k].data(), projection, b);
            const T f = share ? field[0] * share[k] : field[0];
            r[k] = sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]) - f;
        }
        return true;
    }
};

constexpr int kBlockSamples = 64;

template <class Model, int K>
void addBlock(ceres::Problem& problem, const Eigen::Vector3d* y, const double* share,
              Projection projection, ceres::LossFunction* loss, double* p, double* field)
{
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<ScalarResidual<Model, K>, K, Model::kParams, 1>(
            new ScalarResidual<Model, K>{y, share, projection}),
        loss, p, field);
}

/// One Levenberg–Marquardt run of a model; the parameters and field are updated in place.
template <class Model>
bool solveOnce(const std::vector<Eigen::Vector3d>& y, const std::vector<double>& share,
               const ScalarFitOptions& o, ceres::LossFunction* loss, bool fieldFree,
               std::vector<double>& p, double& field, int* iterations, bool* converged,
               language::Text* error)
{
    ceres::Problem::Options po;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    std::size_t i = 0;
    auto shareAt = [&](std::size_t k) { return share.empty() ? nullptr : &share[k]; };
    // A robust loss acts on a whole block, so it needs one sample a block.
    if (!loss) {
        for (; i + kBlockSamples <= y.size(); i += kBlockSamples)
            addBlock<Model, kBlockSamples>(problem, &y[i], shareAt(i), o.projection, nullptr,
                                           p.data(), &field);
    }
    for (; i < y.size(); ++i)
        addBlock<Model, 1>(problem, &y[i], shareAt(i), o.projection, loss, p.data(), &field);
    if (!fieldFree)
        problem.SetParameterBlockConstant(&field);
    if (o.heldOffset) {
        for (int a = 0; a < 3; ++a)
            p[Model::kOffset + a] = (*o.heldOffset)[a];
        std::vector<int> constant = {Model::kOffset, Model::kOffset + 1, Model::kOffset + 2};
        if (static_cast<int>(constant.size()) == Model::kParams)
            problem.SetParameterBlockConstant(p.data());
        else
            problem.SetManifold(p.data(), new ceres::SubsetManifold(Model::kParams, constant));
    }
    ceres::Solver::Summary summary;
    if (!solveLm(problem, o.maxIterations, o.cancel, &summary, error))
        return false;
    *iterations += static_cast<int>(summary.iterations.size());
    *converged = summary.termination_type != ceres::NO_CONVERGENCE;
    return true;
}

/// A recording this long has its per-sample work after the solve split over two threads.
constexpr std::size_t kParallelRows = 30000;

/// work(from, to) over [0, n), in two halves side by side when n is large.
template <class Work> void inParallel(std::size_t n, Work& work)
{
    if (n <= kParallelRows) {
        work(0, n);
        return;
    }
    auto other = std::async(std::launch::async, [&] { work(n / 2, n); });
    work(0, n / 2);
    other.get();
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

template <class Model>
ScalarFitReport fitModel(const std::vector<Eigen::Vector3d>& y, const ScalarFitOptions& o,
                         ScalarModel which)
{
    constexpr int P = Model::kParams;
    ScalarFitReport report;
    report.model = which;
    report.samples = static_cast<int>(y.size());

    language::Text why;
    const auto ellipsoid = o.start ? o.start : fitEllipsoid(y, &why.shown, &why.english);
    if (!ellipsoid) {
        report.setError(
            language::Text::of("fit", QT_TRANSLATE_NOOP("fit", "no starting point: %1")).arg(why));
        return report;
    }
    language::Text failure;
    // A reference magnetometer's series gives each sample its own F: its mean, times a share.
    std::vector<double> share;
    std::optional<double> known = o.fieldNt;
    if (!o.fieldSeriesNt.empty()) {
        double mean = 0.0;
        for (double f : o.fieldSeriesNt)
            mean += f / static_cast<double>(o.fieldSeriesNt.size());
        for (double f : o.fieldSeriesNt)
            share.push_back(f / mean);
        known = mean;
    }
    // Without a known field the scale is free; the ellipsoid's volume-equivalent radius keeps
    // the correction's determinant at one, as MotionCal does.
    const bool fieldFree = !known && which == ScalarModel::Offset;
    double field = known ? *known : std::pow(ellipsoid->shape.determinant(), -1.0 / 6.0);
    if (which == ScalarModel::Offset && !known)
        field = ellipsoid->meanRadius(y);
    report.fieldKnown = known.has_value();

    const Eigen::Matrix3d scaledShape = field * field * ellipsoid->shape;
    const Eigen::Matrix3d u = scaledShape.llt().matrixU();
    std::vector<double> p = Model::start(ellipsoid->center, u, ellipsoid->sphereMap(field));

    if (!solveOnce<Model>(y, share, o, nullptr, fieldFree, p, field, &report.iterations,
                          &report.converged, &failure)) {
        report.setError(failure);
        return report;
    }

    auto residualsOf = [&](const std::vector<double>& params, double f) {
        std::vector<double> r(y.size());
        for (std::size_t i = 0; i < y.size(); ++i) {
            double b[3];
            Model::correct(params.data(), y[i].data(), o.projection, b);
            r[i] = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]) -
                   f * (share.empty() ? 1.0 : share[i]);
        }
        return r;
    };
    std::vector<double> weights(y.size(), 1.0);
    if (o.robust != RobustLoss::None) {
        // δ from a robust spread of the plain fit's residuals (1.5 σ, as MagComPy's Huber).
        const auto r = residualsOf(p, field);
        const double med = median(r);
        std::vector<double> dev(r.size());
        for (std::size_t i = 0; i < r.size(); ++i)
            dev[i] = std::abs(r[i] - med);
        report.robustScale = std::max(1.5 * 1.4826 * median(dev), 1e-9 * field);
        std::unique_ptr<ceres::LossFunction> loss;
        if (o.robust == RobustLoss::Huber)
            loss = std::make_unique<ceres::HuberLoss>(report.robustScale);
        else
            loss = std::make_unique<ceres::CauchyLoss>(report.robustScale);
        if (!solveOnce<Model>(y, share, o, loss.get(), fieldFree, p, field, &report.iterations,
                              &report.converged, &failure)) {
            report.setError(failure);
            return report;
        }
    }
    report.residuals = residualsOf(p, field);
    report.fieldNt = field;
    double sum2 = 0.0, weighted2 = 0.0;
    int down = 0;
    for (std::size_t i = 0; i < y.size(); ++i) {
        const double r = report.residuals[i];
        sum2 += r * r;
        if (o.robust != RobustLoss::None) {
            const double a = std::abs(r) / report.robustScale;
            if (a > 1.0)
                ++down;
            weights[i] =
                o.robust == RobustLoss::Huber ? std::min(1.0, 1.0 / a) : 1.0 / (1.0 + a * a);
        }
        weighted2 += weights[i] * r * r;
    }
    report.residualRms = std::sqrt(sum2 / static_cast<double>(y.size()));
    report.downWeightedShare = static_cast<double>(down) / static_cast<double>(y.size());

    // Jacobian over the free parameters (model, then field), rows weighted as the loss weights
    // them, from the same automatic derivatives the solver uses.
    using Jet = ceres::Jet<double, P + 1>;
    std::vector<bool> held(P + 1, false);
    if (o.heldOffset) {
        for (int a = 0; a < 3; ++a)
            held[Model::kOffset + a] = true;
    }
    held[P] = !fieldFree;
    std::vector<int> freeIndex;
    for (int k = 0; k <= P; ++k) {
        if (!held[k])
            freeIndex.push_back(k);
    }
    std::array<Jet, P> pj;
    for (int k = 0; k < P; ++k)
        pj[k] = Jet(p[k], k);
    const Jet fj(field, P);
    AssessmentInput in;
    in.jacobian.resize(static_cast<Eigen::Index>(y.size()),
                       static_cast<Eigen::Index>(freeIndex.size()));
    in.directions.resize(y.size());
    // Rows of a long recording in two halves side by side: this runs after the solve, when the
    // other core is usually free.
    auto rows = [&](std::size_t from, std::size_t to) {
        for (std::size_t i = from; i < to; ++i) {
            Jet r;
            ScalarResidual<Model, 1>{&y[i], share.empty() ? nullptr : &share[i],
                                     o.projection}(pj.data(), &fj, &r);
            const double w = std::sqrt(weights[i]);
            for (std::size_t c = 0; c < freeIndex.size(); ++c)
                in.jacobian(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)) =
                    w * r.v[freeIndex[c]];
            double b[3];
            Model::correct(p.data(), y[i].data(), o.projection, b);
            in.directions[i] = Eigen::Vector3d(b[0], b[1], b[2]);
        }
    };
    inParallel(y.size(), rows);
    in.names = Model::names();
    in.names << QStringLiteral("field_nT");
    in.values = p;
    in.values.push_back(field);
    in.held = held;
    in.residualSumSquares = weighted2;
    in.sigmaLimit = defaultSigmaLimits(in.names, field);

    // What the white-noise σ cannot see (docs/uncertainty.md): the fit without each
    // orientation region in turn, which predicts that region and shows what it alone held, and
    // without each stretch of consecutive samples, whose spread is the σ of correlated residuals.
    const auto validationStart = std::chrono::steady_clock::now();
    Eigen::VectorXd rw(static_cast<Eigen::Index>(y.size()));
    for (std::size_t i = 0; i < y.size(); ++i)
        rw(static_cast<Eigen::Index>(i)) = std::sqrt(weights[i]) * report.residuals[i];
    const std::vector<int> regions = orientationregion::ofSamples(y, ellipsoid->center);
    const int minRegion = std::max(10, static_cast<int>(y.size() / 200));
    // The stretches' refits beside the regions' (both only read the Jacobian).
    const int blocks = o.timeBlocks;
    const bool blocked = blocks >= 2 && static_cast<int>(y.size()) >=
                                            4 * blocks * static_cast<int>(freeIndex.size());
    std::future<std::vector<GroupRefit>> stretches;
    if (blocked)
        stretches =
            std::async(y.size() > kParallelRows ? std::launch::async : std::launch::deferred, [&] {
                return leaveGroupsOut(in.jacobian, rw,
                                      contiguousBlocks(static_cast<int>(y.size()), blocks), blocks,
                                      1);
            });
    in.regionRefits =
        leaveGroupsOut(in.jacobian, rw, regions, orientationregion::kRegions, minRegion);
    report.heldOutRegions = static_cast<int>(in.regionRefits.size());
    if (report.heldOutRegions >= 2) {
        double sum2 = 0.0;
        long long count = 0;
        for (const GroupRefit& fold : in.regionRefits) {
            if (!fold.determined) {
                sum2 = std::numeric_limits<double>::infinity();
                const language::Text note =
                    language::Text::of("fit",
                                       QT_TRANSLATE_NOOP("fit", "without %1 the other samples "
                                                                "cannot fix the %2 model"))
                        .arg(orientationregion::describeText(fold.group))
                        .arg(scalarmodel::name(which));
                report.heldOutNote = note.shown;
                report.heldOutNoteEnglish = note.english;
                break;
            }
            // The parameters of the fit without the region, and its prediction of the region.
            std::vector<double> pk = p;
            double fk = field;
            for (std::size_t c = 0; c < freeIndex.size(); ++c) {
                const double step = fold.delta(static_cast<Eigen::Index>(c));
                if (freeIndex[c] == P)
                    fk += step;
                else
                    pk[static_cast<std::size_t>(freeIndex[c])] += step;
            }
            for (std::size_t i = 0; i < y.size(); ++i) {
                if (regions[i] != fold.group)
                    continue;
                double b[3];
                Model::correct(pk.data(), y[i].data(), o.projection, b);
                const double r = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]) -
                                 fk * (share.empty() ? 1.0 : share[i]);
                sum2 += r * r;
                ++count;
            }
        }
        report.heldOutRms = count > 0 ? std::sqrt(sum2 / static_cast<double>(count)) : sum2;
    } else {
        const language::Text note = language::Text::of(
            "fit", QT_TRANSLATE_NOOP("fit", "the samples lie in fewer than two orientation "
                                            "regions, so no region can be left out"));
        report.heldOutNote = note.shown;
        report.heldOutNoteEnglish = note.english;
    }
    if (blocked) {
        in.blockVariance = jackknifeVariance(stretches.get());
        in.blocks = blocks;
    }
    report.validationMs = std::chrono::duration<double, std::milli>(
                              std::chrono::steady_clock::now() - validationStart)
                              .count();
    report.stats = assessParameters(std::move(in));

    const Eigen::Vector3d offset(p[Model::kOffset], p[Model::kOffset + 1], p[Model::kOffset + 2]);
    report.correction = AffineModel(Model::matrix(p.data(), o.projection), offset);
    report.ok = report.correction.matrix().allFinite() && offset.allFinite();
    if (!report.ok)
        report.setError(language::Text::of(
            "fit", QT_TRANSLATE_NOOP("fit", "the fit diverged (the model is not finite)")));
    return report;
}

language::Text checkInput(const std::vector<Eigen::Vector3d>& y, const ScalarFitOptions& o)
{
    using language::Text;
    for (std::size_t i = 0; i < y.size(); ++i) {
        if (!y[i].allFinite())
            return Text::of("fit", QT_TRANSLATE_NOOP("fit", "sample %1 is not a finite number"))
                .arg(i + 1);
    }
    if (o.fieldNt && !(*o.fieldNt > 0.0 && *o.fieldNt <= limits::kMaxFieldNt))
        return Text::of("fit", QT_TRANSLATE_NOOP("fit", "the reference field must be a positive "
                                                        "number of nT, at most %1 (100 gauss)"))
            .arg(limits::kMaxFieldNt, 0, 'g', 3);
    if (!o.fieldSeriesNt.empty()) {
        if (o.fieldSeriesNt.size() != y.size())
            return Text::of("fit", QT_TRANSLATE_NOOP("fit", "%1 reference magnitudes for %2 "
                                                            "samples: they must pair up"))
                .arg(o.fieldSeriesNt.size())
                .arg(y.size());
        for (std::size_t i = 0; i < o.fieldSeriesNt.size(); ++i) {
            if (!(o.fieldSeriesNt[i] > 0.0 && o.fieldSeriesNt[i] <= limits::kMaxFieldNt))
                return Text::of("fit",
                                QT_TRANSLATE_NOOP("fit", "reference magnitude %1 (%2) is not a "
                                                         "positive number of nT up to %3"))
                    .arg(i + 1)
                    .arg(o.fieldSeriesNt[i], 0, 'g', 6)
                    .arg(limits::kMaxFieldNt, 0, 'g', 3);
        }
    }
    if (o.heldOffset &&
        !(o.heldOffset->allFinite() && o.heldOffset->cwiseAbs().maxCoeff() <= limits::kMaxOffsetNt))
        return Text::of("fit", QT_TRANSLATE_NOOP("fit", "the held offsets must be finite, each at "
                                                        "most %1 nT"))
            .arg(limits::kMaxOffsetNt, 0, 'g', 3);
    return {};
}

} // namespace

namespace scalarmodel {

QString name(ScalarModel model)
{
    switch (model) {
    case ScalarModel::Offset:
        return QStringLiteral("offset");
    case ScalarModel::Scale:
        return QStringLiteral("scale");
    case ScalarModel::Paper9:
        return QStringLiteral("paper9");
    case ScalarModel::Affine12:
        return QStringLiteral("affine12");
    }
    return {};
}

std::optional<ScalarModel> fromName(const QString& text)
{
    for (ScalarModel m : all()) {
        if (name(m) == text)
            return m;
    }
    return std::nullopt;
}

std::vector<ScalarModel> all()
{
    return {ScalarModel::Offset, ScalarModel::Scale, ScalarModel::Paper9, ScalarModel::Affine12};
}

} // namespace scalarmodel

std::vector<double> ScalarFitReport::modelParameters() const
{
    return std::vector<double>(stats.values.begin(), stats.values.end() - 1);
}

ScalarFitReport fitScalar(const std::vector<Eigen::Vector3d>& rawNt, const ScalarFitOptions& o)
{
    ScalarFitReport failed;
    failed.model = o.model;
    failed.samples = static_cast<int>(rawNt.size());
    failed.setError(checkInput(rawNt, o));
    if (!failed.error.isEmpty())
        return failed;
    switch (o.model) {
    case ScalarModel::Offset:
        return fitModel<OffsetModel>(rawNt, o, o.model);
    case ScalarModel::Scale:
        return fitModel<ScaleModel>(rawNt, o, o.model);
    case ScalarModel::Paper9:
        return fitModel<Paper9Model>(rawNt, o, o.model);
    case ScalarModel::Affine12:
        return fitModel<Affine12Model>(rawNt, o, o.model);
    }
    return failed;
}

QJsonObject ScalarFitReport::toJson() const
{
    if (!ok)
        return {{"ok", false},
                {"model", scalarmodel::name(model)},
                {"error", errorEnglish.isEmpty() ? error : errorEnglish}};
    QJsonObject o = stats.toJson();
    o.insert("ok", true);
    o.insert("model", scalarmodel::name(model));
    o.insert("correction", correction.toJson());
    o.insert("field_nT", fieldNt);
    o.insert("field_known", fieldKnown);
    o.insert("residual_rms_nT", residualRms);
    o.insert("samples", samples);
    o.insert("iterations", iterations);
    if (robustScale > 0.0) {
        o.insert("robust_scale_nT", robustScale);
        o.insert("down_weighted_share", downWeightedShare);
    }
    return o;
}

} // namespace magbench
