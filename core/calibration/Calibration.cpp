#include "Calibration.h"

#include "ModelChoice.h"
#include "fit/EllipsoidFit.h"
#include "io/Language.h"

#include <QCoreApplication>

#include <Eigen/LU>

#include <QJsonArray>

#include <atomic>
#include <chrono>
#include <future>
#include <memory>

#include <cmath>
#include <limits>

namespace magbench {
namespace {

using language::Text;

LadderRow rowOf(const ScalarFitReport& f)
{
    LadderRow row;
    row.model = f.model;
    row.weighting = f.weighting;
    row.ok = f.ok;
    row.error = f.error;
    row.errorEnglish = f.errorEnglish;
    row.iterations = f.iterations;
    if (!f.ok)
        return row;
    row.converged = f.converged;
    row.convergenceNote = f.convergenceNote;
    row.convergenceNoteEnglish = f.convergenceNoteEnglish;
    row.correction = f.correction;
    row.fieldNt = f.fieldNt;
    row.heldOutRegionMse = f.heldOutRegionMse;
    row.heldOutStretchMse = f.heldOutStretchMse;
    const double n = static_cast<double>(f.samples);
    row.parameters = f.stats.identifiability.freeCount;
    row.residualRms = f.residualRms;
    const double rss = std::max(f.residualRms * f.residualRms * n, 1e-300);
    row.aic = n * std::log(rss / n) + 2.0 * row.parameters;
    row.bic = n * std::log(rss / n) + row.parameters * std::log(n);
    row.heldOutRms = f.heldOutRms;
    row.heldOutNote = f.heldOutNote;
    row.heldOutNoteEnglish = f.heldOutNoteEnglish;
    row.identifiable = f.stats.identifiability.identifiable;
    row.wellDetermined = f.stats.wellDetermined;
    return row;
}

double coverageOf(const ScalarFitReport& f, const std::vector<Eigen::Vector3d>& y,
                  SphereCoverage* cells)
{
    cells->clear();
    for (const auto& v : y)
        cells->add(f.correction.correct(v));
    return cells->coverage();
}

/// The gates that say whether a solution makes physical sense at all, whatever the coverage.
constexpr const char* kPlausibility[] = {"field", "offset", "conditioning"};

void judgePlausibility(LadderRow* row, const std::vector<Gate>& gates, const ScalarFitReport& f)
{
    QStringList failed, english;
    const auto gain = implausibleGain(f);
    for (const Gate& g : gates) {
        // A matrix condition that fails for its gain only is named by its gain, below.
        if (gain && g.name == QLatin1String("conditioning") && g.value <= g.threshold)
            continue;
        for (const char* name : kPlausibility) {
            if (g.name == QLatin1String(name) && !g.pass) {
                failed << g.label;
                english << (g.labelEnglish.isEmpty() ? g.label : g.labelEnglish);
            }
        }
    }
    // The gate's own rule (implausibleGain), named here as the ladder always has.
    if (gain) {
        const Text g =
            Text::of("calibration", QT_TRANSLATE_NOOP("calibration", "a gain of %1, outside 1/%2 … "
                                                                     "%2 of the units"))
                .arg(*gain, 0, 'g', 3)
                .arg(kMostGain, 0, 'g', 2);
        failed << g.shown;
        english << g.english;
    }
    row->plausible = failed.isEmpty();
    row->implausible = failed.join(", ");
    row->implausibleEnglish = english.join(", ");
}

double msSince(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

CalibrationResult calibrate(const std::vector<Eigen::Vector3d>& rawNt, const CalibrationOptions& o)
{
    using Clock = std::chrono::steady_clock;
    CalibrationResult result;
    result.samplesTotal = static_cast<int>(rawNt.size());
    if (rawNt.size() < 20) {
        result.error = QCoreApplication::translate(
                           "calibration", "%1 samples is too few to calibrate (at least 20, and "
                                          "a few hundred over the whole sphere for a good result)")
                           .arg(rawNt.size());
        return result;
    }
    // One algebraic start for every model (each fit checks the samples and says what is wrong).
    auto t0 = Clock::now();
    bool finite = true;
    for (const auto& y : rawNt)
        finite = finite && y.allFinite();
    const std::optional<Ellipsoid> start = finite ? fitEllipsoid(rawNt) : std::nullopt;
    result.timings.push_back({QStringLiteral("start"), msSince(t0)}); // JSON keys: not translated

    // The ladder compares the rungs on at most kLadderSamples of the samples (every k-th, so
    // every orientation stays): each weighting in a thread of its own, its models one after the
    // other, each started from the one below where that is the better start.
    const std::size_t every = (rawNt.size() + CalibrationOptions::kLadderSamples - 1) /
                              CalibrationOptions::kLadderSamples;
    std::vector<Eigen::Vector3d> thinned;
    std::vector<double> thinnedField;
    if (every > 1) {
        for (std::size_t i = 0; i < rawNt.size(); i += every) {
            thinned.push_back(rawNt[i]);
            if (!o.fit.fieldSeriesNt.empty())
                thinnedField.push_back(o.fit.fieldSeriesNt[i]);
        }
    }
    const std::vector<Eigen::Vector3d>& ladderY = every > 1 ? thinned : rawNt;
    const std::vector<double>& ladderField = every > 1 ? thinnedField : o.fit.fieldSeriesNt;
    result.ladderSamples = static_cast<int>(ladderY.size());
    struct Rung
    {
        ScalarFitReport report;
        LadderRow row;
        double ms = 0.0;
    };
    // One set of balanced weights for every balanced rung, so that their residuals compare:
    // the cells of the field directions the algebraic start sees. The rung chosen is then
    // re-weighted from its own directions when it is refitted below.
    std::vector<double> ladderWeights;
    if (start)
        ladderWeights =
            sampleweighting::balanced(ladderY, AffineModel(start->sphereMap(1.0), start->center));
    auto fitOne = [&, total = result.samplesTotal](
                      const std::vector<Eigen::Vector3d>& y, const std::vector<double>& field,
                      ScalarModel m, SampleWeighting w, const std::optional<Ellipsoid>& warm,
                      const std::vector<double>& weights) {
        const auto began = Clock::now();
        ScalarFitOptions fo = o.fit;
        fo.model = m;
        fo.weighting = w;
        fo.weights = weights;
        fo.start = start;
        fo.warmStart = warm;
        fo.fieldSeriesNt = field;
        Rung rung{fitScalar(y, fo), {}, 0.0};
        rung.row = rowOf(rung.report);
        if (rung.row.ok) {
            SphereCoverage cells;
            rung.row.coverage = coverageOf(rung.report, y, &cells);
            judgePlausibility(&rung.row,
                              evaluateGates(rung.report, rung.row.coverage, total, o.gates),
                              rung.report);
        }
        rung.ms = msSince(began);
        return rung;
    };
    auto climb = [&](SampleWeighting w) {
        std::vector<Rung> rungs;
        std::optional<Ellipsoid> warm;
        for (ScalarModel m : scalarmodel::all()) {
            if (o.fit.cancel && o.fit.cancel())
                break;
            rungs.push_back(
                fitOne(ladderY, ladderField, m, w, warm,
                       w == SampleWeighting::Balanced ? ladderWeights : std::vector<double>{}));
            if (rungs.back().report.ok && rungs.back().report.converged)
                warm = rungs.back().report.asEllipsoid();
        }
        return rungs;
    };
    if (o.progress)
        o.progress(1, CalibrationOptions::kProgressSteps,
                   QCoreApplication::translate("calibration", "fitting the model ladder"));
    auto balanced = std::async(std::launch::async, climb, SampleWeighting::Balanced);
    std::vector<Rung> rungs = climb(SampleWeighting::Equal);
    std::vector<Rung> other = balanced.get();
    if (o.fit.cancel && o.fit.cancel()) {
        result.error = QCoreApplication::translate("calibration", "cancelled");
        return result;
    }
    // By model, each model's weightings beside it.
    std::vector<Rung> all;
    for (std::size_t k = 0; k < std::max(rungs.size(), other.size()); ++k) {
        if (k < rungs.size())
            all.push_back(std::move(rungs[k]));
        if (k < other.size())
            all.push_back(std::move(other[k]));
    }
    // The held-out figures in nT at one field for every rung (the given one, else the algebraic
    // ellipsoid's): a rung without a known field fits its own scale, and the rule compares them
    // as shares of their field.
    const double commonField = o.fit.fieldNt ? *o.fit.fieldNt
                               : start       ? std::pow(start->shape.determinant(), -1.0 / 6.0)
                                             : std::numeric_limits<double>::quiet_NaN();
    for (Rung& r : all) {
        if (const double e = balancedHeldOut(r.row); std::isfinite(e))
            r.row.heldOutBalancedRms = commonField * std::sqrt(e);
    }
    double validation = 0.0;
    const QString of =
        every > 1 ? QStringLiteral(" (ladder, %1 samples)").arg(ladderY.size()) : QString(); // notr
    for (Rung& r : all) {
        validation += r.report.validationMs;
        result.timings.push_back(
            {QStringLiteral("fit %1/%2%3")
                 .arg(scalarmodel::name(r.row.model), sampleweighting::name(r.row.weighting), of),
             r.ms - r.report.validationMs});
        result.ladder.push_back(r.row);
    }
    if (o.progress)
        o.progress(4, CalibrationOptions::kProgressSteps,
                   QCoreApplication::translate("calibration", "choosing the model"));
    t0 = Clock::now();
    const ModelChoice choice = chooseModel(result.ladder);
    result.recommended = result.ladder[choice.row].model;
    result.recommendedWeighting = result.ladder[choice.row].weighting;
    result.recommendation = choice.reason.shown;
    result.recommendationEnglish = choice.reason.english;
    const ScalarModel model = o.autoModel ? result.recommended : o.fit.model;
    const SampleWeighting weighting =
        o.autoWeighting ? result.recommendedWeighting : o.fit.weighting;
    double gatesMs = msSince(t0);
    std::size_t chosen = 0;
    for (std::size_t k = 0; k < all.size(); ++k) {
        if (all[k].row.model == model && all[k].row.weighting == weighting)
            chosen = k;
    }
    // Refitted on every sample from the ladder's solution (polished), balanced weights found
    // again from its field directions; a short recording with equal weights is the ladder's fit.
    if (every > 1 || weighting == SampleWeighting::Balanced) {
        const auto& rung = all[chosen].report;
        const std::optional<Ellipsoid> warm =
            rung.ok ? std::optional<Ellipsoid>(rung.asEllipsoid()) : std::nullopt;
        Rung full = fitOne(rawNt, o.fit.fieldSeriesNt, model, weighting, warm, {});
        validation += full.report.validationMs;
        result.timings.push_back(
            {QStringLiteral("fit %1/%2 (all %3 samples)") // notr
                 .arg(scalarmodel::name(model), sampleweighting::name(weighting))
                 .arg(rawNt.size()),
             full.ms - full.report.validationMs});
        result.fit = std::move(full.report);
    } else {
        result.fit = std::move(all[chosen].report);
    }
    result.timings.push_back({QStringLiteral("validation"), validation});
    t0 = Clock::now();
    if (!result.fit.ok) {
        result.error = QCoreApplication::translate("calibration", "the %1 fit failed: %2")
                           .arg(scalarmodel::name(model), result.fit.error);
        return result;
    }
    const Text scope = orientationScope(result.fit);
    result.scope = scope.shown;
    result.scopeEnglish = scope.english;
    result.coverage = coverageOf(result.fit, rawNt, &result.cells);
    result.gates = evaluateGates(result.fit, result.coverage, result.samplesTotal, o.gates);
    result.passed = allPass(result.gates);
    result.ok = true;
    result.timings.push_back({QStringLiteral("gates"), gatesMs + msSince(t0)});
    return result;
}

const LadderRow* CalibrationResult::row(ScalarModel model, SampleWeighting weighting) const
{
    for (const LadderRow& r : ladder) {
        if (r.model == model && r.weighting == weighting)
            return &r;
    }
    return nullptr;
}

QJsonObject CalibrationResult::ladderJson() const
{
    QJsonArray rows;
    auto number = [](double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); };
    for (const auto& r : ladder) {
        QJsonObject o{{"model", scalarmodel::name(r.model)},
                      {"weighting", sampleweighting::name(r.weighting)},
                      {"ok", r.ok}};
        if (!r.ok) {
            o.insert("error", r.errorEnglish.isEmpty() ? r.error : r.errorEnglish);
        } else {
            o.insert("parameters", r.parameters);
            o.insert("residual_rms_nT", r.residualRms);
            o.insert("aic", r.aic);
            o.insert("bic", r.bic);
            o.insert("held_out_rms_nT", number(r.heldOutRms));
            o.insert("held_out_balanced_rms_nT", number(r.heldOutBalancedRms));
            QJsonArray regions;
            for (double e : r.heldOutRegionMse)
                regions.append(number(r.fieldNt * std::sqrt(e)));
            o.insert("held_out_regions_rms_nT", regions);
            o.insert("converged", r.converged);
            if (!r.converged)
                o.insert("convergence_note", r.convergenceNoteEnglish);
            o.insert("iterations", r.iterations);
            if (!r.heldOutNote.isEmpty())
                o.insert("held_out_note",
                         r.heldOutNoteEnglish.isEmpty() ? r.heldOutNote : r.heldOutNoteEnglish);
            o.insert("identifiable", r.identifiable);
            o.insert("well_determined", r.wellDetermined);
            o.insert("coverage", r.coverage);
            o.insert("plausible", r.plausible);
            if (!r.plausible)
                o.insert("implausible", r.implausibleEnglish);
        }
        rows.append(o);
    }
    return {{"models", rows},
            {"recommended", scalarmodel::name(recommended)},
            {"recommended_weighting", sampleweighting::name(recommendedWeighting)},
            {"reason", recommendationEnglish.isEmpty() ? recommendation : recommendationEnglish}};
}

} // namespace magbench
