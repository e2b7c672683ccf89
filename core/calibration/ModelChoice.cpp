#include "ModelChoice.h"

#include "analysis/OrientationRegions.h"

#include <QCoreApplication>

#include <cmath>
#include <limits>

namespace magbench {
namespace {

using language::Text;

Text said(const char* source)
{
    return Text::of("calibration", source);
}

Text weightingWords(SampleWeighting w)
{
    return w == SampleWeighting::Balanced
               ? said(QT_TRANSLATE_NOOP("calibration", "orientation-balanced weights"))
               : said(QT_TRANSLATE_NOOP("calibration", "equal weights"));
}

Text noteOf(const QString& shown, const QString& english)
{
    return Text{shown, english.isEmpty() ? shown : english};
}

bool validated(const LadderRow& r)
{
    return std::isfinite(r.heldOutRms) && std::isfinite(balancedHeldOut(r));
}

} // namespace

double meanOfFinite(const std::vector<double>& values)
{
    double sum = 0.0;
    int count = 0;
    for (double e : values) {
        if (std::isfinite(e)) {
            sum += e;
            ++count;
        }
    }
    return count > 0 ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

/// A model as a person reads it: its name (what --model takes) in English; in another
/// language with what it is beside it (zh_CN: "论文九参数模型（paper9）").
Text modelWords(ScalarModel model)
{
    switch (model) {
    case ScalarModel::Offset:
        return Text::of("model", QT_TRANSLATE_NOOP("model", "offset"));
    case ScalarModel::Scale:
        return Text::of("model", QT_TRANSLATE_NOOP("model", "scale"));
    case ScalarModel::Paper9:
        return Text::of("model", QT_TRANSLATE_NOOP("model", "paper9"));
    case ScalarModel::Affine12:
        return Text::of("model", QT_TRANSLATE_NOOP("model", "affine12"));
    }
    return Text::same(scalarmodel::name(model));
}

Text rungText(ScalarModel model, SampleWeighting weighting)
{
    return said(QT_TRANSLATE_NOOP("calibration", "%1 with %2"))
        .arg(modelWords(model))
        .arg(weightingWords(weighting));
}

std::vector<int> emptyRegions(const ScalarFitReport& fit)
{
    std::vector<int> out;
    for (std::size_t k = 0; k < fit.heldOutRegionSamples.size(); ++k) {
        if (fit.heldOutRegionSamples[k] == 0)
            out.push_back(static_cast<int>(k));
    }
    return out;
}

double insideRms(const ScalarFitReport& fit)
{
    return fit.fieldNt * std::sqrt(meanOfFinite(fit.heldOutRegionMse));
}

Text orientationScope(const ScalarFitReport& fit)
{
    return orientationScope(emptyRegions(fit), insideRms(fit));
}

Text orientationScope(const std::vector<int>& empty, double insideNt)
{
    std::vector<Text> missing;
    for (int k : empty) {
        if (k >= 0 && k < orientationregion::kRegions)
            missing.push_back(orientationregion::describeText(k));
    }
    if (missing.empty())
        return {};
    const Text where = language::join(missing, QStringLiteral("; "));
    if (!std::isfinite(insideNt))
        return said(QT_TRANSLATE_NOOP("calibration",
                                      "Outside the orientations recorded it is undetermined: %1 "
                                      "of the %2 regions of field directions hold no sample (%3)."))
            .arg(static_cast<int>(missing.size()))
            .arg(orientationregion::kRegions)
            .arg(where);
    return said(QT_TRANSLATE_NOOP("calibration",
                                  "It predicts the orientations recorded to %1 nT (each region of "
                                  "them left out in turn); outside them it is undetermined: %2 of "
                                  "the %3 regions of field directions hold no sample (%4)."))
        .arg(insideNt, 0, 'f', insideNt >= 100.0 ? 0 : 1)
        .arg(static_cast<int>(missing.size()))
        .arg(orientationregion::kRegions)
        .arg(where);
}

Text weightingDescription(SampleWeighting weighting)
{
    return weighting == SampleWeighting::Balanced
               ? said(QT_TRANSLATE_NOOP("calibration",
                                        "balanced over orientations (each of the %1 equal-area "
                                        "cells of field directions alike)"))
                     .arg(sampleweighting::kCells)
               : said(QT_TRANSLATE_NOOP("calibration", "equal (every reading alike)"));
}

double balancedHeldOut(const LadderRow& row)
{
    return meanOfFinite(row.heldOutRegionMse);
}

PairedDifference pairedDifference(const LadderRow& a, const LadderRow& b)
{
    return pairedDifference(a.heldOutRegionMse, b.heldOutRegionMse);
}

PairedDifference pairedDifference(const std::vector<double>& a, const std::vector<double>& b)
{
    PairedDifference d;
    std::vector<double> diff;
    for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
        const double x = a[k], y = b[k];
        if (std::isfinite(x) && std::isfinite(y)) {
            diff.push_back(x - y);
            if (x < y)
                ++d.aBetter;
        }
    }
    d.regions = static_cast<int>(diff.size());
    if (diff.empty())
        return d;
    for (double v : diff)
        d.mean += v / static_cast<double>(diff.size());
    if (diff.size() >= 2) {
        double ss = 0.0;
        for (double v : diff)
            ss += (v - d.mean) * (v - d.mean);
        d.standardError =
            std::sqrt(ss / static_cast<double>(diff.size() - 1) / static_cast<double>(diff.size()));
    }
    return d;
}

ModelChoice chooseModel(const std::vector<LadderRow>& ladder)
{
    // When no rung the data determine is plausible, the determined ones are compared all the
    // same, and the reason says that none is plausible.
    bool onlyWeak = true;
    for (const auto& r : ladder) {
        if (r.ok && r.converged && r.identifiable && r.plausible)
            onlyWeak = false;
    }
    auto candidate = [&](const LadderRow& r) {
        return r.ok && r.converged && r.identifiable && (onlyWeak || r.plausible);
    };
    // affine12 is paper9 turned by a rotation a scalar fit cannot see: the two predict the same
    // field, and differ on the regions left out only by their one-step refits, which linearise
    // different parameters. The physical model of the same weighting stands for it whenever it
    // is a candidate.
    auto standsIn = [&](const LadderRow& r) {
        if (r.model != ScalarModel::Affine12)
            return false;
        for (const auto& p : ladder) {
            if (p.model == ScalarModel::Paper9 && p.weighting == r.weighting && candidate(p) &&
                validated(p))
                return true;
        }
        return false;
    };
    // The best predictor of the regions left out, each region alike: the cross-validated error
    // of predicting an orientation not recorded.
    const LadderRow* best = nullptr;
    for (const auto& r : ladder) {
        if (candidate(r) && validated(r) && !standsIn(r) &&
            (!best || balancedHeldOut(r) < balancedHeldOut(*best)))
            best = &r;
    }
    const bool byOrientation = best != nullptr;
    const LadderRow* chosen = best;
    // The weighting: every reading alike unless balanced weights predict the regions left out
    // better, region by region, by more than the standard error of the paired differences.
    const LadderRow* otherWeighting = nullptr;
    if (byOrientation) {
        for (const auto& r : ladder) {
            if (r.model == best->model && &r != best && candidate(r) && validated(r))
                otherWeighting = &r;
        }
    }
    if (otherWeighting) {
        const LadderRow* equal = best->weighting == SampleWeighting::Equal ? best : otherWeighting;
        const LadderRow* balanced = equal == best ? otherWeighting : best;
        const PairedDifference d = pairedDifference(*balanced, *equal);
        chosen = d.regions >= 2 && -d.mean > d.standardError ? balanced : equal;
    }
    if (!byOrientation) {
        // Nothing can show that a richer model predicts orientations it has not seen: the
        // simplest that the data determine is kept, weighted alike.
        for (const auto& r : ladder) {
            if (candidate(r) && r.weighting == SampleWeighting::Equal) {
                chosen = &r;
                break;
            }
        }
    }
    ModelChoice out;
    out.byOrientation = byOrientation;
    if (!chosen) {
        for (std::size_t i = 0; i < ladder.size(); ++i) {
            if (ladder[i].model == ScalarModel::Paper9 &&
                ladder[i].weighting == SampleWeighting::Equal)
                out.row = i;
        }
        out.reason = said(QT_TRANSLATE_NOOP("calibration", "no model is determined by these "
                                                           "data; showing paper9"));
        return out;
    }
    out.row = static_cast<std::size_t>(chosen - ladder.data());
    if (!byOrientation) {
        out.reason = said(QT_TRANSLATE_NOOP("calibration",
                                            "%1: the simplest model the data determine, as no "
                                            "model can be checked by orientation (%2)"))
                         .arg(Text::same(scalarmodel::name(chosen->model)))
                         .arg(noteOf(chosen->heldOutNote, chosen->heldOutNoteEnglish));
    } else {
        out.reason = said(QT_TRANSLATE_NOOP("calibration", "%1: predicts the orientations left "
                                                           "out best (%2 nT, each region alike)"))
                         .arg(rungText(chosen->model, chosen->weighting))
                         .arg(chosen->heldOutBalancedRms, 0, 'g', 4);
    }
    // The other weighting of the chosen model, with the paired regions.
    for (const auto& r : ladder) {
        if (r.model != chosen->model || &r == chosen)
            continue;
        if (r.ok && !r.plausible) {
            out.reason += said(QT_TRANSLATE_NOOP("calibration", "; %1 is implausible (%2)"))
                              .arg(rungText(r.model, r.weighting))
                              .arg(noteOf(r.implausible, r.implausibleEnglish));
            continue;
        }
        if (!byOrientation || !validated(r) || !candidate(r))
            continue;
        const PairedDifference d = pairedDifference(r, *chosen);
        out.reason +=
            (&r == best
                 ? said(QT_TRANSLATE_NOOP("calibration",
                                          "; with %1 it predicts %2 nT, better in %3 of %4 regions "
                                          "but not by more than their standard error"))
                 : said(QT_TRANSLATE_NOOP("calibration", "; with %1 it predicts %2 nT (better "
                                                         "in %3 of %4 regions)")))
                .arg(weightingWords(r.weighting))
                .arg(r.heldOutBalancedRms, 0, 'g', 4)
                .arg(d.aBetter)
                .arg(d.regions);
    }
    // Each other model once, by its better weighting.
    for (ScalarModel m : scalarmodel::all()) {
        if (m == chosen->model)
            continue;
        const LadderRow* shown = nullptr;
        for (const auto& r : ladder) {
            if (r.model != m || !r.ok)
                continue;
            if (!shown || (validated(r) &&
                           (!validated(*shown) || balancedHeldOut(r) < balancedHeldOut(*shown))))
                shown = &r;
        }
        if (!shown) {
            for (const auto& r : ladder) {
                if (r.model == m && !shown) {
                    out.reason += said(QT_TRANSLATE_NOOP("calibration", "; %1 failed (%2)"))
                                      .arg(Text::same(scalarmodel::name(m)))
                                      .arg(noteOf(r.error, r.errorEnglish));
                    shown = &r;
                }
            }
            continue;
        }
        const LadderRow& r = *shown;
        // A collapse (a huge, flat ellipsoid, typical of poor coverage) of the other weighting is
        // named too: it fits closely and must not look like a choice passed over in silence.
        for (const auto& other : ladder) {
            if (other.model == m && &other != shown && other.ok && !other.plausible)
                out.reason += said(QT_TRANSLATE_NOOP("calibration", "; %1 is implausible (%2)"))
                                  .arg(rungText(other.model, other.weighting))
                                  .arg(noteOf(other.implausible, other.implausibleEnglish));
        }
        if (m == ScalarModel::Affine12 && chosen->model == ScalarModel::Paper9)
            out.reason += said(QT_TRANSLATE_NOOP("calibration",
                                                 "; affine12 fits the same, as a scalar fit "
                                                 "cannot see the rotation between them, so the "
                                                 "physical model is kept"));
        else if (!r.converged)
            // The note says "not converged …" itself.
            out.reason += said(QT_TRANSLATE_NOOP("calibration", "; %1: %2"))
                              .arg(Text::same(scalarmodel::name(m)))
                              .arg(noteOf(r.convergenceNote, r.convergenceNoteEnglish));
        else if (!r.plausible)
            out.reason += said(QT_TRANSLATE_NOOP("calibration", "; %1 is implausible (%2)"))
                              .arg(Text::same(scalarmodel::name(m)))
                              .arg(noteOf(r.implausible, r.implausibleEnglish));
        else if (byOrientation && !validated(r))
            out.reason += said(QT_TRANSLATE_NOOP("calibration", "; %1 cannot be checked (%2)"))
                              .arg(Text::same(scalarmodel::name(m)))
                              .arg(noteOf(r.heldOutNote, r.heldOutNoteEnglish));
        else if (byOrientation && r.residualRms < chosen->residualRms)
            out.reason +=
                said(QT_TRANSLATE_NOOP("calibration",
                                       "; %1 fits the orientations recorded closer (%2 nT against "
                                       "%3 nT) but predicts those left out worse (%4 nT)"))
                    .arg(scalarmodel::name(m))
                    .arg(r.residualRms, 0, 'g', 4)
                    .arg(chosen->residualRms, 0, 'g', 4)
                    .arg(r.heldOutBalancedRms, 0, 'g', 4);
        else if (byOrientation && m > chosen->model)
            out.reason += said(QT_TRANSLATE_NOOP("calibration", "; %1 predicts no better (%2 nT)"))
                              .arg(scalarmodel::name(m))
                              .arg(r.heldOutBalancedRms, 0, 'g', 4);
        else if (byOrientation)
            out.reason += said(QT_TRANSLATE_NOOP("calibration",
                                                 "; %1 leaves %2 nT on the orientations left out"))
                              .arg(scalarmodel::name(m))
                              .arg(r.heldOutBalancedRms, 0, 'g', 4);
        else if (m > chosen->model)
            out.reason += said(QT_TRANSLATE_NOOP("calibration",
                                                 "; %1 fits closer (%2 nT rms) but nothing "
                                                 "shows it predicts the orientations not covered"))
                              .arg(scalarmodel::name(m))
                              .arg(r.residualRms, 0, 'g', 4);
    }
    if (onlyWeak)
        out.reason += said(QT_TRANSLATE_NOOP("calibration",
                                             "; no model gives a plausible solution from these "
                                             "data"));
    return out;
}

} // namespace magbench
