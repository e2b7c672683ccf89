#include "QualityGates.h"

#include "fit/ScalarFit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "io/Language.h"

#include <QCoreApplication>
#include <QJsonObject>

#include <cmath>

namespace magbench {
namespace {

using language::Text;

Text said(const char* source)
{
    return Text::of("gates", source);
}

/// A one-sided gate: passes when `value` is at least (or at most) `threshold`.
Gate oneSided(Gate::Kind kind, QString name, Text label, double value, double threshold,
              QString unit, Text hint)
{
    const bool pass = kind == Gate::Kind::AtLeast ? value >= threshold : value <= threshold;
    return Gate{std::move(name), label.shown, value,      threshold,     0.0,         kind,
                std::move(unit), pass,        hint.shown, label.english, hint.english};
}

Gate atLeast(QString name, Text label, double value, double threshold, QString unit, Text hint)
{
    return oneSided(Gate::Kind::AtLeast, std::move(name), std::move(label), value, threshold,
                    std::move(unit), std::move(hint));
}

Gate atMost(QString name, Text label, double value, double threshold, QString unit, Text hint)
{
    return oneSided(Gate::Kind::AtMost, std::move(name), std::move(label), value, threshold,
                    std::move(unit), std::move(hint));
}

QString figure(double v, const QString& unit)
{
    if (unit == "%")
        return QString::number(100.0 * v, 'f', 1) + " %";
    const QString n = std::abs(v) >= 100 ? QString::number(v, 'f', 0) : QString::number(v, 'g', 4);
    return unit.isEmpty() ? n : n + ' ' + unit;
}

struct GateSource
{
    const char* name;
    const char* label;
    const char* meaning;
    const char* remedy;
};

const GateSource kGates[] = {
    {"coverage", QT_TRANSLATE_NOOP("gates", "orientation coverage"),
     QT_TRANSLATE_NOOP("gates",
                       "The share of the 100 equal-area cells of field directions that hold a "
                       "sample: a fit sees the sensor's errors only in the directions it was "
                       "turned into."),
     QT_TRANSLATE_NOOP("gates",
                       "Turn the sensor into the directions still empty on the map (follow the "
                       "ring).")},
    {"residual_rms", QT_TRANSLATE_NOOP("gates", "residual rms"),
     QT_TRANSLATE_NOOP("gates", "How far the corrected |B| scatters about the fitted field: noise, "
                                "vibration and magnetic disturbances the model cannot explain."),
     QT_TRANSLATE_NOOP("gates",
                       "Move away from iron, steel benches, motors and electronics; hold the "
                       "sensor steadier; or try the robust loss.")},
    {"field", QT_TRANSLATE_NOOP("gates", "field magnitude"),
     QT_TRANSLATE_NOOP("gates",
                       "The fitted field strength must be one the Earth has (22–67 µT unless the "
                       "bench says otherwise)."),
     QT_TRANSLATE_NOOP("gates",
                       "Check the reference field in the bench settings and the input units of "
                       "the sensor.")},
    {"offset", QT_TRANSLATE_NOOP("gates", "largest offset"),
     QT_TRANSLATE_NOOP("gates",
                       "The hard-iron offset must lie within the sensor's range, or the samples "
                       "saturate."),
     QT_TRANSLATE_NOOP("gates",
                       "Take magnets and magnetised tools away from the sensor, or check the "
                       "units.")},
    {"conditioning", QT_TRANSLATE_NOOP("gates", "matrix condition"),
     QT_TRANSLATE_NOOP("gates",
                       "The soft-iron correction must be a mild, positive definite matrix: a "
                       "large ratio of its largest to its smallest stretch means the fit is unsure "
                       "or the sensor is near magnetised parts."),
     QT_TRANSLATE_NOOP("gates",
                       "Cover more directions; look for a magnetised part near the sensor.")},
    {"correlation", QT_TRANSLATE_NOOP("gates", "largest parameter correlation"),
     QT_TRANSLATE_NOOP("gates",
                       "No two fitted parameters may trade off against each other: a correlation "
                       "near 1 means the samples cannot tell them apart."),
     QT_TRANSLATE_NOOP("gates", "Turn the sensor through more directions, in all three steps.")},
    {"stability", QT_TRANSLATE_NOOP("gates", "stable across orientations"),
     QT_TRANSLATE_NOOP("gates",
                       "Every parameter stays within 3σ when one orientation region is left out "
                       "of the fit."),
     QT_TRANSLATE_NOOP("gates",
                       "Turn the sensor into the directions still missing, so that no region "
                       "carries the fit alone.")},
    {"samples", QT_TRANSLATE_NOOP("gates", "samples used"),
     QT_TRANSLATE_NOOP("gates",
                       "Enough samples, each in a new direction, carry the fit (those the robust "
                       "loss down-weights do not count)."),
     QT_TRANSLATE_NOOP("gates", "Keep turning: a sample is kept only when its direction is new.")},
};

// What to do when a gate fails: every hint evaluateGates() can give, so that one a profile kept
// in English is shown translated.
const char* const kTurnMissing =
    QT_TRANSLATE_NOOP("gates", "turn the sensor into the directions still missing");
const char* const kMoveAway = QT_TRANSLATE_NOOP(
    "gates", "move the sensor away from iron and electronics, hold it steadier, or try the "
             "robust loss");
const char* const kCheckReference = QT_TRANSLATE_NOOP("gates", "check the reference field");
const char* const kCheckUnits = QT_TRANSLATE_NOOP("gates", "check the units (--units)");
const char* const kOffsetRange = QT_TRANSLATE_NOOP(
    "gates", "the offset exceeds the sensor's range: a magnet nearby, or wrong units");
const char* const kExtreme =
    QT_TRANSLATE_NOOP("gates", "the soft-iron correction is extreme: check the coverage, or a "
                               "magnetised part near the sensor");
const char* const kNotPositive =
    QT_TRANSLATE_NOOP("gates", "the correction matrix is not positive definite (determinant "
                               "%1): the fit collapsed");
const char* const kImplausibleScale =
    QT_TRANSLATE_NOOP("gates", "the correction scales the samples by %1, outside 1/%2 to %2 for "
                               "any sensor: the input units are wrong (a guess?) or the reference "
                               "field is; give the units");
const char* const kTradeOff =
    QT_TRANSLATE_NOOP("gates", "parameters trade off: turn through more directions");
const char* const kUndetermined = QT_TRANSLATE_NOOP("gates", "undetermined: %1");
const char* const kPoorly = QT_TRANSLATE_NOOP(
    "gates", "poorly determined: %1 — turn the sensor into the directions still missing");
const char* const kFewRegions =
    QT_TRANSLATE_NOOP("gates", "the samples lie in fewer than two orientation regions: nothing "
                               "to check the parameters against");
const char* const kMoreSamples =
    QT_TRANSLATE_NOOP("gates", "record more samples while turning (%1 of %2 recorded)");

/// The technician's name of a gate of the catalogue, in both languages.
Text labelOf(const char* name)
{
    for (const GateSource& g : kGates) {
        if (qstrcmp(g.name, name) == 0)
            return said(g.label);
    }
    return Text::same(QString::fromLatin1(name));
}

} // namespace

const std::vector<GateInfo>& gateCatalogue()
{
    // A GateInfo* stays valid whatever language is shown later.
    return language::perLanguage<std::vector<GateInfo>>([] {
        std::vector<GateInfo> gates;
        for (const GateSource& g : kGates)
            gates.push_back(
                {QString::fromLatin1(g.name), QCoreApplication::translate("gates", g.label),
                 QCoreApplication::translate("gates", g.meaning),
                 QCoreApplication::translate("gates", g.remedy), QString::fromUtf8(g.label)});
        return gates;
    });
}

const GateInfo* gateInfo(const QString& name)
{
    for (const GateInfo& g : gateCatalogue()) {
        if (g.name == name)
            return &g;
    }
    return nullptr;
}

QString Gate::describe() const
{
    QString text = brief();
    if (!pass && !hint.isEmpty())
        text += QStringLiteral(" — ") + hint;
    return text;
}

QString Gate::brief() const
{
    QString rule;
    switch (kind) {
    case Kind::AtLeast:
        rule = QStringLiteral("≥ ") + figure(threshold, unit);
        break;
    case Kind::AtMost:
        rule = QStringLiteral("≤ ") + figure(threshold, unit);
        break;
    case Kind::Within:
        //: a range of a gate: "22000 nT to 67000 nT" (no ellipsis: it read as text cut off)
        rule = QCoreApplication::translate("gates", "%1 to %2")
                   .arg(figure(threshold, unit), figure(threshold2, unit));
        break;
    }
    //: "orientation coverage: 56.0 % (needs ≥ 70.0 %)"
    return QCoreApplication::translate("gates", "%1: %2 (needs %3)")
        .arg(label, figure(value, unit), rule);
}

std::optional<double> implausibleGain(const ScalarFitReport& fit)
{
    const double gain = std::cbrt(std::abs(fit.correction.matrix().determinant()));
    if (!fit.fieldKnown || (gain >= 1.0 / kMostGain && gain <= kMostGain))
        return std::nullopt;
    return gain;
}

std::vector<Gate> evaluateGates(const ScalarFitReport& fit, double coverage, int samplesTotal,
                                const GateThresholds& t)
{
    std::vector<Gate> gates;
    gates.push_back(
        atLeast("coverage", labelOf("coverage"), coverage, t.minCoverage, "%", said(kTurnMissing)));
    gates.push_back(atMost("residual_rms", labelOf("residual_rms"), fit.residualRms,
                           t.maxResidualNt.value_or(t.maxResidualRelative * fit.fieldNt), "nT",
                           said(kMoveAway)));
    const Text fieldLabel = labelOf("field");
    const Text fieldHint = said(fit.fieldKnown ? kCheckReference : kCheckUnits);
    Gate field{"field",
               fieldLabel.shown,
               fit.fieldNt,
               t.fieldMinNt,
               t.fieldMaxNt,
               Gate::Kind::Within,
               "nT",
               fit.fieldNt >= t.fieldMinNt && fit.fieldNt <= t.fieldMaxNt,
               fieldHint.shown,
               fieldLabel.english,
               fieldHint.english};
    gates.push_back(field);
    const double offset = fit.correction.offset().cwiseAbs().maxCoeff();
    gates.push_back(
        atMost("offset", labelOf("offset"), offset, t.sensorRangeNt, "nT", said(kOffsetRange)));

    // Positive definite and well conditioned: the singular values of the correction matrix.
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(fit.correction.matrix());
    const double smin = svd.singularValues().minCoeff();
    const double cond = smin > 0.0 ? svd.singularValues().maxCoeff() / smin
                                   : std::numeric_limits<double>::infinity();
    const double det = fit.correction.matrix().determinant();
    Gate conditioning =
        atMost("conditioning", labelOf("conditioning"), cond, t.maxCondition, "", said(kExtreme));
    auto setHint = [](Gate* g, const Text& hint) {
        g->hint = hint.shown;
        g->hintEnglish = hint.english;
    };
    if (!(det > 0.0)) {
        conditioning.pass = false;
        setHint(&conditioning, said(kNotPositive).arg(det, 0, 'g', 3));
    } else if (const auto gain = implausibleGain(fit)) {
        conditioning.pass = false;
        setHint(&conditioning,
                said(kImplausibleScale).arg(*gain, 0, 'g', 3).arg(kMostGain, 0, 'g', 2));
    }
    gates.push_back(conditioning);
    Gate determined = atMost("correlation", labelOf("correlation"), fit.stats.maxAbsCorrelation,
                             t.maxCorrelation, "", said(kTradeOff));
    if (!fit.stats.identifiability.identifiable) {
        determined.pass = false;
        setHint(&determined, said(kUndetermined).arg(fit.stats.undeterminedNames.join(", ")));
    }
    gates.push_back(determined);
    // The parameters the covered orientations pin down: none moves by more than it may when
    // one orientation region is left out (docs/uncertainty.md).
    const ParameterAssessment& a = fit.stats;
    Gate stable = atMost("stability", labelOf("stability"), a.largestRegionShiftSigmas,
                         ParameterAssessment::kStableSigmas, "σ",
                         said(kPoorly).arg(a.poorlyDeterminedNames().join(", ")));
    if (a.validationRegions < 2) {
        stable.pass = false;
        setHint(&stable, said(kFewRegions));
    }
    gates.push_back(stable);
    const double used = fit.samples * (1.0 - fit.downWeightedShare);
    Gate samples = atLeast("samples", labelOf("samples"), used, t.minSamples, "",
                           said(kMoreSamples).arg(used, 0, 'f', 0).arg(samplesTotal));
    gates.push_back(samples);
    return gates;
}

bool allPass(const std::vector<Gate>& gates)
{
    for (const Gate& g : gates) {
        if (!g.pass)
            return false;
    }
    return true;
}

QJsonArray gatesToJson(const std::vector<Gate>& gates)
{
    QJsonArray a;
    for (const Gate& g : gates) {
        const QString label = g.labelEnglish.isEmpty() ? g.label : g.labelEnglish;
        QJsonObject o{{"name", g.name},           {"label", label}, {"value", g.value},
                      {"threshold", g.threshold}, {"pass", g.pass}, {"unit", g.unit}};
        if (g.kind == Gate::Kind::Within)
            o.insert("threshold_max", g.threshold2);
        o.insert("rule", g.kind == Gate::Kind::AtLeast  ? ">="
                         : g.kind == Gate::Kind::AtMost ? "<="
                                                        : "within");
        if (!g.pass)
            o.insert("hint", g.hintEnglish.isEmpty() ? g.hint : g.hintEnglish);
        a.append(o);
    }
    return a;
}

std::vector<Gate> gatesFromJson(const QJsonArray& array)
{
    std::vector<Gate> gates;
    for (const QJsonValue& v : array) {
        if (!v.isObject())
            continue;
        const QJsonObject o = v.toObject();
        Gate g;
        g.name = o.value("name").toString();
        g.labelEnglish = o.value("label").toString(g.name);
        const GateInfo* info = gateInfo(g.name);
        g.label = info && info->labelEnglish == g.labelEnglish ? info->label : g.labelEnglish;
        g.value = o.value("value").toDouble();
        g.threshold = o.value("threshold").toDouble();
        g.threshold2 = o.value("threshold_max").toDouble();
        const QString rule = o.value("rule").toString();
        g.kind = rule == QLatin1String("<=")       ? Gate::Kind::AtMost
                 : rule == QLatin1String("within") ? Gate::Kind::Within
                                                   : Gate::Kind::AtLeast;
        g.unit = o.value("unit").toString();
        g.pass = o.value("pass").toBool();
        g.hintEnglish = o.value("hint").toString();
        g.hint = language::shownFromEnglish("gates", g.hintEnglish,
                                            {kTurnMissing, kMoveAway, kCheckReference, kCheckUnits,
                                             kOffsetRange, kExtreme, kNotPositive,
                                             kImplausibleScale, kTradeOff, kUndetermined, kPoorly,
                                             kFewRegions, kMoreSamples});
        gates.push_back(g);
    }
    return gates;
}

} // namespace magbench
