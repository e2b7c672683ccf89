#include "ScalarFit.h"

#include "EllipsoidFit.h"
#include "GroupedRefits.h"
#include "ScalarModels.h"
#include "ScalarSolver.h"
#include "analysis/OrientationRegions.h"
#include "io/Limits.h"

#include <QCoreApplication>

#include <Eigen/Cholesky>

#include <QJsonArray>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace magbench {
namespace {

using scalarsolver::pointOf;

double median(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

/// A model's parameters from an ellipsoid scaled to the field; nothing when its shape is not
/// positive definite.
template <class Model>
std::optional<std::vector<double>> startFrom(const Ellipsoid& e, double field)
{
    const Eigen::Matrix3d scaled = field * field * e.shape;
    const Eigen::LLT<Eigen::Matrix3d> llt(scaled);
    if (llt.info() != Eigen::Success || !e.center.allFinite())
        return std::nullopt;
    const Eigen::Matrix3d u = llt.matrixU();
    std::vector<double> p = Model::start(e.center, u, e.sphereMap(field));
    for (double v : p) {
        if (!std::isfinite(v))
            return std::nullopt;
    }
    return p;
}

/// The free parameters' normal equations of each group, from those in the 13 coordinates.
template <class D>
std::vector<GroupNormals> inParameters(const std::vector<AffineNormals>& groups, const D& d,
                                       const std::vector<int>& free)
{
    std::vector<GroupNormals> out;
    for (const AffineNormals& n : groups) {
        GroupNormals g;
        scalarsolver::project(n, d, free, &g.h, &g.g);
        g.samples = static_cast<int>(n.count);
        out.push_back(std::move(g));
    }
    return out;
}

template <class Model>
ScalarFitReport fitModel(const std::vector<Eigen::Vector3d>& y, const ScalarFitOptions& o,
                         ScalarModel which)
{
    constexpr int P = Model::kParams;
    const std::size_t n = y.size();
    ScalarFitReport report;
    report.model = which;
    report.samples = static_cast<int>(n);
    report.weighting = o.weighting;

    language::Text why;
    const auto ellipsoid = o.start ? o.start : fitEllipsoid(y, &why.shown, &why.english);
    if (!ellipsoid) {
        report.setError(
            language::Text::of("fit", QT_TRANSLATE_NOOP("fit", "no starting point: %1")).arg(why));
        return report;
    }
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

    std::vector<bool> held(P + 1, false);
    held[P] = !fieldFree;
    auto holdOffsets = [&](std::vector<double>* p) {
        if (!o.heldOffset)
            return;
        for (int a = 0; a < 3; ++a) {
            (*p)[static_cast<std::size_t>(Model::kOffset + a)] = (*o.heldOffset)[a];
            held[static_cast<std::size_t>(Model::kOffset + a)] = true;
        }
    };
    const auto first = startFrom<Model>(*ellipsoid, field);
    if (!first) {
        report.setError(language::Text::of(
            "fit", QT_TRANSLATE_NOOP("fit", "no starting point: the samples do not describe an "
                                            "ellipsoid")));
        return report;
    }
    std::vector<double> p = *first;
    holdOffsets(&p);

    const bool balanced = o.weighting == SampleWeighting::Balanced;
    // Equal weights are equal per reading: a run of repeated readings counts once.
    std::vector<double> weights = balanced ? o.weights : sampleweighting::repeats(y);
    const bool ownWeights = balanced && weights.size() != n;
    // The cells are those of the field directions seen from the start's centre: the warm
    // start's (a fit already), else the algebraic one's, re-weighted once the fit has moved it.
    const Ellipsoid& basis = o.warmStart ? *o.warmStart : *ellipsoid;
    if (ownWeights)
        weights = sampleweighting::balanced(y, AffineModel(basis.sphereMap(1.0), basis.center));
    const ScalarSamples s{&y, weights.empty() ? nullptr : &weights,
                          share.empty() ? nullptr : &share};
    const RobustKernel plain;
    if (o.warmStart) {
        // The solution of the model below, when it is the better start.
        if (auto q = startFrom<Model>(*o.warmStart, field)) {
            holdOffsets(&*q);
            double fq = field;
            if (fieldFree)
                fq = o.warmStart->meanRadius(y);
            if (affineCost(s, pointOf<Model>(*q, fq, o.projection), plain) <
                affineCost(s, pointOf<Model>(p, field, o.projection), plain)) {
                p = std::move(*q);
                field = fq;
            }
        }
    }
    auto run = [&](const RobustKernel& kernel) {
        const scalarsolver::Outcome step = scalarsolver::solve<Model>(
            s, kernel, held, o.projection, o.cancel, o.maxIterations, &p, &field);
        report.iterations += step.iterations;
        if (!step.ok) {
            report.setError(step.error);
            return false;
        }
        report.converged = step.converged;
        report.convergenceNote = step.note.shown;
        report.convergenceNoteEnglish = step.note.english;
        return true;
    };
    if (!run(plain))
        return report;
    if (ownWeights && !o.warmStart) {
        // Re-weighted once the centre has moved: the cells of the fit's own field directions.
        const AffinePoint x = pointOf<Model>(p, field, o.projection);
        weights = sampleweighting::balanced(y, AffineModel(x.a, x.b));
        if (!run(plain))
            return report;
    }

    auto residualsOf = [&](const AffinePoint& x) {
        std::vector<double> r(n);
        for (std::size_t i = 0; i < n; ++i)
            r[i] = x.residual(y[i], s.shareAt(i));
        return r;
    };
    RobustKernel kernel;
    if (o.robust != RobustLoss::None) {
        // δ from a robust spread of the plain fit's residuals (1.5 σ, as MagComPy's Huber).
        const auto r = residualsOf(pointOf<Model>(p, field, o.projection));
        const double med = median(r);
        std::vector<double> dev(r.size());
        for (std::size_t i = 0; i < r.size(); ++i)
            dev[i] = std::abs(r[i] - med);
        kernel = {o.robust, std::max(1.5 * 1.4826 * median(dev), 1e-9 * field)};
        report.robustScale = kernel.scale;
        if (!run(kernel))
            return report;
    }
    const AffinePoint x = pointOf<Model>(p, field, o.projection);
    report.residuals = residualsOf(x);
    report.fieldNt = field;
    double sum2 = 0.0, weighted2 = 0.0, balanced2 = 0.0, weightSum = 0.0;
    int down = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double r = report.residuals[i], w = s.weightAt(i);
        sum2 += r * r;
        balanced2 += w * r * r;
        weightSum += w;
        if (o.robust != RobustLoss::None && std::abs(r) > kernel.scale)
            ++down;
        weighted2 += w * kernel.weight(r) * r * r;
    }
    report.residualRms = std::sqrt(sum2 / static_cast<double>(n));
    report.residualRmsWeighted = std::sqrt(balanced2 / std::max(weightSum, 1e-300));
    report.downWeightedShare = static_cast<double>(down) / static_cast<double>(n);

    // The Jacobian of the free parameters (model, then field) as its triangular factor, found
    // from the 13 affine coordinates: J = G·D, so R = qr(R_G·D).
    const std::vector<int> free = scalarsolver::freeColumns(held);
    const auto d = scalarsolver::coordinateJacobian<Model>(p, o.projection);
    Eigen::MatrixXd df(AffineNormals::kDim, static_cast<Eigen::Index>(free.size()));
    for (std::size_t c = 0; c < free.size(); ++c)
        df.col(static_cast<Eigen::Index>(c)) = d.col(free[c]);
    AssessmentInput in;
    in.compressed = identifiability::compress(affineFactor(s, x, kernel) * df);
    in.compressed->rows = static_cast<Eigen::Index>(n);
    // Directions for the advice (a turn about one axis): a few thousand are as good as all.
    const std::size_t every = std::max<std::size_t>(1, n / 4096);
    for (std::size_t i = 0; i < n; i += every)
        in.directions.push_back(x.a * (y[i] - x.b));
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
    // One pass gathers the normal equations of every region in every stretch.
    const auto validationStart = std::chrono::steady_clock::now();
    const std::vector<int> regions = orientationregion::ofSamples(y, ellipsoid->center);
    constexpr int kRegions = orientationregion::kRegions;
    const int minRegion = std::max(10, static_cast<int>(n / 200));
    const int blocks = o.timeBlocks;
    const bool blocked =
        blocks >= 2 && static_cast<int>(n) >= 4 * blocks * static_cast<int>(free.size());
    const int stretches = blocked ? blocks : 1;
    const auto stretchOf = [&](std::size_t i) {
        return static_cast<int>(static_cast<long long>(i) * stretches / static_cast<long long>(n));
    };
    std::vector<int> cellOf(n);
    for (std::size_t i = 0; i < n; ++i) {
        const int region = regions[i] < 0 ? kRegions : regions[i];
        cellOf[i] = region * stretches + stretchOf(i);
    }
    const int cells = (kRegions + 1) * stretches;
    const std::vector<AffineNormals> byCell = affineNormals(s, x, kernel, &cellOf, cells);
    std::vector<AffineNormals> byRegion(kRegions), byStretch(static_cast<std::size_t>(stretches));
    for (int c = 0; c < cells; ++c) {
        const int region = c / stretches, stretch = c % stretches;
        if (region < kRegions)
            byRegion[static_cast<std::size_t>(region)] += byCell[static_cast<std::size_t>(c)];
        byStretch[static_cast<std::size_t>(stretch)] += byCell[static_cast<std::size_t>(c)];
    }
    Eigen::MatrixXd total;
    Eigen::VectorXd ignored;
    scalarsolver::project(totalOf(byCell), d, free, &total, &ignored);
    in.regionRefits = leaveGroupsOut(total, inParameters(byRegion, d, free), minRegion);
    report.heldOutRegions = static_cast<int>(in.regionRefits.size());
    report.heldOutRegionMse.assign(kRegions, std::numeric_limits<double>::quiet_NaN());
    report.heldOutRegionSamples.assign(kRegions, 0);
    for (int k = 0; k < kRegions; ++k)
        report.heldOutRegionSamples[static_cast<std::size_t>(k)] =
            static_cast<int>(byRegion[static_cast<std::size_t>(k)].count);
    // The parameters of the fit without a group of samples (its one Gauss–Newton step).
    const auto without = [&](const GroupRefit& fold) {
        std::vector<double> pk = p;
        double fk = field;
        for (std::size_t c = 0; c < free.size(); ++c) {
            const double step = fold.delta(static_cast<Eigen::Index>(c));
            if (free[c] == P)
                fk += step;
            else
                pk[static_cast<std::size_t>(free[c])] += step;
        }
        return std::pair<AffinePoint, double>(pointOf<Model>(pk, fk, o.projection), fk);
    };
    if (report.heldOutRegions >= 2) {
        std::vector<std::vector<std::size_t>> members(kRegions);
        for (std::size_t i = 0; i < n; ++i) {
            if (regions[i] >= 0)
                members[static_cast<std::size_t>(regions[i])].push_back(i);
        }
        double sumSquares = 0.0;
        long long count = 0;
        for (const GroupRefit& fold : in.regionRefits) {
            if (!fold.determined) {
                sumSquares = std::numeric_limits<double>::infinity();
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
            // The fit without the region, and its prediction of the region.
            const auto [xk, fk] = without(fold);
            double regionSquares = 0.0, relative = 0.0;
            const auto& idx = members[static_cast<std::size_t>(fold.group)];
            for (std::size_t i : idx) {
                const double r = xk.residual(y[i], s.shareAt(i));
                regionSquares += r * r;
                const double rel = r / (fk * s.shareAt(i));
                relative += rel * rel;
            }
            sumSquares += regionSquares;
            count += static_cast<long long>(idx.size());
            report.heldOutRegionMse[static_cast<std::size_t>(fold.group)] =
                relative / static_cast<double>(std::max<std::size_t>(idx.size(), 1));
        }
        report.heldOutRms =
            count > 0 ? std::sqrt(sumSquares / static_cast<double>(count)) : sumSquares;
    } else {
        const language::Text note = language::Text::of(
            "fit", QT_TRANSLATE_NOOP("fit", "the samples lie in fewer than two orientation "
                                            "regions, so no region can be left out"));
        report.heldOutNote = note.shown;
        report.heldOutNoteEnglish = note.english;
    }
    if (blocked) {
        const std::vector<GroupRefit> stretchRefits =
            leaveGroupsOut(total, inParameters(byStretch, d, free), 1);
        in.blockVariance = jackknifeVariance(stretchRefits);
        in.blocks = blocks;
        // Each stretch as the fit without it predicts it, every sample alike.
        std::vector<std::optional<std::pair<AffinePoint, double>>> fits(
            static_cast<std::size_t>(blocks));
        for (const GroupRefit& fold : stretchRefits) {
            if (fold.determined)
                fits[static_cast<std::size_t>(fold.group)] = without(fold);
        }
        std::vector<double> relative(static_cast<std::size_t>(blocks), 0.0);
        std::vector<long long> count(static_cast<std::size_t>(blocks), 0);
        for (std::size_t i = 0; i < n; ++i) {
            const auto k = static_cast<std::size_t>(stretchOf(i));
            if (!fits[k])
                continue;
            const auto& [xk, fk] = *fits[k];
            const double rel = xk.residual(y[i], s.shareAt(i)) / (fk * s.shareAt(i));
            relative[k] += rel * rel;
            ++count[k];
        }
        report.heldOutStretchMse.assign(static_cast<std::size_t>(blocks),
                                        std::numeric_limits<double>::quiet_NaN());
        for (std::size_t k = 0; k < fits.size(); ++k) {
            if (fits[k] && count[k] > 0)
                report.heldOutStretchMse[k] = relative[k] / static_cast<double>(count[k]);
        }
    }
    report.validationMs = std::chrono::duration<double, std::milli>(
                              std::chrono::steady_clock::now() - validationStart)
                              .count();
    report.stats = assessParameters(std::move(in));

    report.correction = AffineModel(x.a, x.b);
    report.ok = report.correction.matrix().allFinite() && x.b.allFinite();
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

Ellipsoid ScalarFitReport::asEllipsoid() const
{
    Ellipsoid e;
    e.center = correction.offset();
    e.shape = correction.matrix().transpose() * correction.matrix() / (fieldNt * fieldNt);
    return e;
}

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
        return fitModel<scalarmodels::Offset>(rawNt, o, o.model);
    case ScalarModel::Scale:
        return fitModel<scalarmodels::Scale>(rawNt, o, o.model);
    case ScalarModel::Paper9:
        return fitModel<scalarmodels::Paper9>(rawNt, o, o.model);
    case ScalarModel::Affine12:
        return fitModel<scalarmodels::Affine12>(rawNt, o, o.model);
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
    o.insert("converged", converged);
    if (!converged)
        o.insert("convergence_note", convergenceNoteEnglish);
    o.insert("weighting", sampleweighting::name(weighting));
    o.insert("residual_rms_weighted_nT", residualRmsWeighted);
    if (robustScale > 0.0) {
        o.insert("robust_scale_nT", robustScale);
        o.insert("down_weighted_share", downWeightedShare);
    }
    return o;
}

} // namespace magbench
