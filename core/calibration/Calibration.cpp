#include "Calibration.h"

#include "fit/EllipsoidFit.h"
#include "io/Language.h"

#include <QCoreApplication>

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

Text said(const char* source)
{
    return Text::of("calibration", source);
}

LadderRow rowOf(const ScalarFitReport& f)
{
    LadderRow row;
    row.model = f.model;
    row.ok = f.ok;
    row.error = f.error;
    row.errorEnglish = f.errorEnglish;
    if (!f.ok)
        return row;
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

void judgePlausibility(LadderRow* row, const std::vector<Gate>& gates)
{
    QStringList failed, english;
    for (const Gate& g : gates) {
        for (const char* name : kPlausibility) {
            if (g.name == QLatin1String(name) && !g.pass) {
                failed << g.label;
                english << (g.labelEnglish.isEmpty() ? g.label : g.labelEnglish);
            }
        }
    }
    row->plausible = failed.isEmpty();
    row->implausible = failed.join(", ");
    row->implausibleEnglish = english.join(", ");
}

/// The model that best predicts the orientations it was not fitted to (each orientation region
/// left out in turn), among the identifiable and plausible ones; a simpler model within 5 % of
/// that wins (the data cannot tell them apart), and paper9 wins against affine12, which a scalar
/// fit sees as the same family up to a rotation. A model whose solution is implausible (a
/// collapse onto a huge, flat ellipsoid, typical of poor coverage) is never recommended while
/// another is plausible. When no model can be checked by orientation (all samples in one region)
/// the simplest determined model is kept, and the reason says so.
std::pair<ScalarModel, Text> recommend(const std::vector<LadderRow>& ladder)
{
    bool onlyWeak = true;
    for (const auto& r : ladder) {
        if (r.ok && r.plausible)
            onlyWeak = false;
    }
    auto candidate = [&](const LadderRow& r) {
        return r.ok && r.identifiable && (onlyWeak || r.plausible);
    };
    const LadderRow* best = nullptr;
    for (const auto& r : ladder) {
        if (candidate(r) && std::isfinite(r.heldOutRms) &&
            (!best || r.heldOutRms < best->heldOutRms))
            best = &r;
    }
    const bool byOrientation = best != nullptr;
    if (byOrientation) {
        for (const auto& r : ladder) { // simplest first
            if (candidate(r) && std::isfinite(r.heldOutRms) &&
                r.heldOutRms <= 1.05 * best->heldOutRms) {
                best = &r;
                break;
            }
        }
    } else {
        // Nothing can show that a richer model predicts orientations it has not seen: the
        // simplest that the data determine is kept.
        for (const auto& r : ladder) {
            if (candidate(r)) {
                best = &r;
                break;
            }
        }
    }
    if (!best)
        return {ScalarModel::Paper9,
                said(QT_TRANSLATE_NOOP("calibration", "no model is determined by these "
                                                      "data; showing paper9"))};
    auto note = [](const LadderRow& r) {
        return Text{r.heldOutNote,
                    r.heldOutNoteEnglish.isEmpty() ? r.heldOutNote : r.heldOutNoteEnglish};
    };
    Text reason =
        byOrientation
            ? said(QT_TRANSLATE_NOOP("calibration",
                                     "%1: predicts the orientations left out best (%2 nT)"))
                  .arg(scalarmodel::name(best->model))
                  .arg(best->heldOutRms, 0, 'g', 4)
            : said(QT_TRANSLATE_NOOP("calibration",
                                     "%1: the simplest model the data determine, as no model can "
                                     "be checked by orientation (%2)"))
                  .arg(Text::same(scalarmodel::name(best->model)))
                  .arg(note(*best));
    for (const auto& r : ladder) {
        if (&r == best || !r.ok)
            continue;
        if (r.model == ScalarModel::Affine12 && best->model == ScalarModel::Paper9 &&
            (!byOrientation ? std::abs(r.bic - best->bic) <= 2.0
                            : r.heldOutRms >= best->heldOutRms / 1.05))
            reason += said(QT_TRANSLATE_NOOP("calibration",
                                             "; affine12 fits the same, as a scalar fit cannot "
                                             "see the rotation between them, so the physical "
                                             "model is kept"));
        else if (!r.plausible)
            reason += said(QT_TRANSLATE_NOOP("calibration", "; %1 is implausible (%2)"))
                          .arg(Text::same(scalarmodel::name(r.model)))
                          .arg(Text{r.implausible, r.implausibleEnglish.isEmpty()
                                                       ? r.implausible
                                                       : r.implausibleEnglish});
        else if (byOrientation && !std::isfinite(r.heldOutRms))
            reason += said(QT_TRANSLATE_NOOP("calibration", "; %1 cannot be checked (%2)"))
                          .arg(Text::same(scalarmodel::name(r.model)))
                          .arg(note(r));
        else if (byOrientation && r.model > best->model)
            reason += said(QT_TRANSLATE_NOOP("calibration", "; %1 predicts no better (%2 nT)"))
                          .arg(scalarmodel::name(r.model))
                          .arg(r.heldOutRms, 0, 'g', 4);
        else if (byOrientation)
            reason += said(QT_TRANSLATE_NOOP("calibration",
                                             "; %1 leaves %2 nT on the orientations left out"))
                          .arg(scalarmodel::name(r.model))
                          .arg(r.heldOutRms, 0, 'g', 4);
        else if (r.model > best->model)
            reason += said(QT_TRANSLATE_NOOP("calibration",
                                             "; %1 fits closer (%2 nT rms) but nothing shows it "
                                             "predicts the orientations not covered"))
                          .arg(scalarmodel::name(r.model))
                          .arg(r.residualRms, 0, 'g', 4);
    }
    if (onlyWeak)
        reason += said(QT_TRANSLATE_NOOP("calibration",
                                         "; no model gives a plausible solution from these data"));
    return {best->model, reason};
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

    // The ladder chooses the model on at most kLadderSamples of the samples (every k-th, so
    // every orientation stays), each model in a thread of its own; the chosen one is then fitted
    // to all of them. A long recording starts that fit of the likely choice at once, beside the
    // ladder.
    struct Timed
    {
        ScalarFitReport report;
        double ms = 0.0;
        LadderRow row; ///< the fit judged as a rung of the ladder (its coverage, plausibility)
    };
    // The likely model's fit to all samples is abandoned as soon as the ladder chooses another.
    auto abandon = std::make_shared<std::atomic<bool>>(false);
    auto launch = [&](const std::vector<Eigen::Vector3d>& y, ScalarModel m,
                      std::vector<double> fieldSeries, int maxIterations,
                      bool abandonable = false) {
        ScalarFitOptions fo = o.fit;
        fo.model = m;
        if (abandonable)
            fo.cancel = [abandon, user = o.fit.cancel] { return *abandon || (user && user()); };
        fo.maxIterations = std::min(fo.maxIterations, maxIterations);
        fo.start = start;
        fo.fieldSeriesNt = std::move(fieldSeries);
        return std::async(std::launch::async, [&y, fo, gates = o.gates,
                                               total = result.samplesTotal] {
            const auto began = Clock::now();
            Timed t{fitScalar(y, fo), 0.0, {}};
            t.row = rowOf(t.report);
            if (t.row.ok) {
                SphereCoverage cells;
                t.row.coverage = coverageOf(t.report, y, &cells);
                judgePlausibility(&t.row, evaluateGates(t.report, t.row.coverage, total, gates));
            }
            t.ms = msSince(began);
            return t;
        });
    };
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
    result.ladderSamples = static_cast<int>(ladderY.size());
    const ScalarModel likely = o.autoModel ? ScalarModel::Paper9 : o.fit.model;
    std::optional<std::future<Timed>> full;
    if (every > 1)
        full = launch(rawNt, likely, o.fit.fieldSeriesNt, o.fit.maxIterations, true);
    std::vector<std::future<Timed>> running;
    for (ScalarModel m : scalarmodel::all())
        running.push_back(launch(ladderY, m, every > 1 ? thinnedField : o.fit.fieldSeriesNt,
                                 CalibrationOptions::kLadderIterations));
    std::vector<ScalarFitReport> fits;
    double validation = 0.0;
    const QString of =
        every > 1 ? QStringLiteral(" (ladder, %1 samples)").arg(ladderY.size()) : QString(); // notr
    for (ScalarModel m : scalarmodel::all()) {
        if (o.progress)
            o.progress(1 + static_cast<int>(m), CalibrationOptions::kProgressSteps,
                       QCoreApplication::translate("calibration", "fitting the %1 model")
                           .arg(scalarmodel::name(m)));
        Timed t = running[static_cast<std::size_t>(m)].get();
        validation += t.report.validationMs;
        result.timings.push_back({QStringLiteral("fit %1%2").arg(scalarmodel::name(m), of),
                                  t.ms - t.report.validationMs});
        fits.push_back(std::move(t.report));
        result.ladder.push_back(t.row);
    }
    if (o.fit.cancel && o.fit.cancel()) {
        if (full)
            full->wait();
        result.error = QCoreApplication::translate("calibration", "cancelled");
        return result;
    }
    t0 = Clock::now();
    Text reason;
    std::tie(result.recommended, reason) = recommend(result.ladder);
    result.recommendation = reason.shown;
    result.recommendationEnglish = reason.english;
    const ScalarModel chosen = o.autoModel ? result.recommended : o.fit.model;
    double gatesMs = msSince(t0);
    // The chosen model fitted to all samples, to the end of its iterations: started beside the
    // ladder, or now when it is not the likely one or the ladder's own fit was cut short.
    const bool cutShort = !fits[static_cast<std::size_t>(chosen)].converged;
    if (every > 1 || cutShort) {
        if (full && likely != chosen)
            *abandon = true;
        Timed t = full ? full->get() : Timed{};
        if (!full || t.report.model != chosen)
            t = launch(rawNt, chosen, o.fit.fieldSeriesNt, o.fit.maxIterations).get();
        validation += t.report.validationMs;
        result.timings.push_back({QStringLiteral("fit %1 (all %2 samples)") // notr
                                      .arg(scalarmodel::name(chosen))
                                      .arg(rawNt.size()),
                                  t.ms - t.report.validationMs});
        result.fit = std::move(t.report);
    } else {
        result.fit = fits[static_cast<std::size_t>(chosen)];
    }
    result.timings.push_back({QStringLiteral("validation"), validation});
    t0 = Clock::now();
    if (!result.fit.ok) {
        result.error = QCoreApplication::translate("calibration", "the %1 fit failed: %2")
                           .arg(scalarmodel::name(chosen), result.fit.error);
        return result;
    }
    result.coverage = coverageOf(result.fit, rawNt, &result.cells);
    result.gates = evaluateGates(result.fit, result.coverage, result.samplesTotal, o.gates);
    result.passed = allPass(result.gates);
    result.ok = true;
    result.timings.push_back({QStringLiteral("gates"), gatesMs + msSince(t0)});
    return result;
}

QJsonObject CalibrationResult::ladderJson() const
{
    QJsonArray rows;
    auto number = [](double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); };
    for (const auto& r : ladder) {
        QJsonObject o{{"model", scalarmodel::name(r.model)}, {"ok", r.ok}};
        if (!r.ok) {
            o.insert("error", r.errorEnglish.isEmpty() ? r.error : r.errorEnglish);
        } else {
            o.insert("parameters", r.parameters);
            o.insert("residual_rms_nT", r.residualRms);
            o.insert("aic", r.aic);
            o.insert("bic", r.bic);
            o.insert("held_out_rms_nT", number(r.heldOutRms));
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
            {"reason", recommendationEnglish.isEmpty() ? recommendation : recommendationEnglish}};
}

} // namespace magbench
