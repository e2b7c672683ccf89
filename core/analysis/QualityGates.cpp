#include "QualityGates.h"

#include "fit/ScalarFit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <QJsonObject>

#include <cmath>

namespace magbench {
namespace {

Gate atLeast(QString name, QString label, double value, double threshold, QString unit,
             QString hint)
{
    Gate g{std::move(name), std::move(label),   value,          threshold, 0.0, Gate::Kind::AtLeast,
           std::move(unit), value >= threshold, std::move(hint)};
    return g;
}

Gate atMost(QString name, QString label, double value, double threshold, QString unit, QString hint)
{
    Gate g{std::move(name), std::move(label),   value,          threshold, 0.0, Gate::Kind::AtMost,
           std::move(unit), value <= threshold, std::move(hint)};
    return g;
}

QString figure(double v, const QString& unit)
{
    if (unit == "%")
        return QString::number(100.0 * v, 'f', 1) + " %";
    const QString n = std::abs(v) >= 100 ? QString::number(v, 'f', 0) : QString::number(v, 'g', 4);
    return unit.isEmpty() ? n : n + ' ' + unit;
}

/// The technician's name of a gate of the catalogue.
QString labelOf(const char* name)
{
    const GateInfo* info = gateInfo(QLatin1String(name));
    return info ? info->label : QString::fromLatin1(name);
}

} // namespace

const std::vector<GateInfo>& gateCatalogue()
{
    static const std::vector<GateInfo> gates = {
        {"coverage", "orientation coverage",
         "The share of the 100 equal-area cells of field directions that hold a sample: a fit "
         "sees the sensor's errors only in the directions it was turned into.",
         "Turn the sensor into the directions still empty on the map (follow the ring)."},
        {"residual_rms", "residual rms",
         "How far the corrected |B| scatters about the fitted field: noise, vibration and "
         "magnetic disturbances the model cannot explain.",
         "Move away from iron, steel benches, motors and electronics; hold the sensor steadier; "
         "or try the robust loss."},
        {"field", "field magnitude",
         "The fitted field strength must be one the Earth has (22–67 µT unless the bench says "
         "otherwise).",
         "Check the reference field in the bench settings and the input units of the sensor."},
        {"offset", "largest offset",
         "The hard-iron offset must lie within the sensor's range, or the samples saturate.",
         "Take magnets and magnetised tools away from the sensor, or check the units."},
        {"conditioning", "matrix condition",
         "The soft-iron correction must be a mild, positive definite matrix: a large ratio of "
         "its largest to its smallest stretch means the fit is unsure or the sensor is near "
         "magnetised parts.",
         "Cover more directions; look for a magnetised part near the sensor."},
        {"correlation", "largest parameter correlation",
         "No two fitted parameters may trade off against each other: a correlation near 1 "
         "means the samples cannot tell them apart.",
         "Turn the sensor through more directions, in all three steps."},
        {"stability", "stable across orientations",
         "Every parameter stays within 3σ when one orientation region is left out of the fit.",
         "Turn the sensor into the directions still missing, so that no region carries the "
         "fit alone."},
        {"samples", "samples used",
         "Enough samples, each in a new direction, carry the fit (those the robust loss "
         "down-weights do not count).",
         "Keep turning: a sample is kept only when its direction is new."},
    };
    return gates;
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
        rule = QStringLiteral("within ") + figure(threshold, unit) + QStringLiteral(" … ") +
               figure(threshold2, unit);
        break;
    }
    return QStringLiteral("%1: %2 (needs %3)").arg(label, figure(value, unit), rule);
}

std::vector<Gate> evaluateGates(const ScalarFitReport& fit, double coverage, int samplesTotal,
                                const GateThresholds& t)
{
    std::vector<Gate> gates;
    gates.push_back(atLeast("coverage", labelOf("coverage"), coverage, t.minCoverage, "%",
                            "turn the sensor into the directions still missing"));
    gates.push_back(atMost("residual_rms", labelOf("residual_rms"), fit.residualRms,
                           t.maxResidualNt.value_or(t.maxResidualRelative * fit.fieldNt), "nT",
                           "move the sensor away from iron and electronics, hold it steadier, or "
                           "try the robust loss"));
    Gate field{"field",
               labelOf("field"),
               fit.fieldNt,
               t.fieldMinNt,
               t.fieldMaxNt,
               Gate::Kind::Within,
               "nT",
               fit.fieldNt >= t.fieldMinNt && fit.fieldNt <= t.fieldMaxNt,
               fit.fieldKnown ? "check the reference field" : "check the units (--units)"};
    gates.push_back(field);
    const double offset = fit.correction.offset().cwiseAbs().maxCoeff();
    gates.push_back(atMost("offset", labelOf("offset"), offset, t.sensorRangeNt, "nT",
                           "the offset exceeds the sensor's range: a magnet nearby, or wrong "
                           "units"));

    // Positive definite and well conditioned: the singular values of the correction matrix.
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(fit.correction.matrix());
    const double smin = svd.singularValues().minCoeff();
    const double cond = smin > 0.0 ? svd.singularValues().maxCoeff() / smin
                                   : std::numeric_limits<double>::infinity();
    const double det = fit.correction.matrix().determinant();
    Gate conditioning = atMost("conditioning", labelOf("conditioning"), cond, t.maxCondition, "",
                               "the soft-iron correction is extreme: check the coverage, or a "
                               "magnetised part near the sensor");
    if (!(det > 0.0)) {
        conditioning.pass = false;
        conditioning.hint = QStringLiteral("the correction matrix is not positive definite "
                                           "(determinant %1): the fit collapsed")
                                .arg(det, 0, 'g', 3);
    }
    gates.push_back(conditioning);
    Gate determined =
        atMost("correlation", labelOf("correlation"), fit.stats.maxAbsCorrelation, t.maxCorrelation,
               "", "parameters trade off: turn through more directions");
    if (!fit.stats.identifiability.identifiable) {
        determined.pass = false;
        determined.hint =
            QStringLiteral("undetermined: %1").arg(fit.stats.undeterminedNames.join(", "));
    }
    gates.push_back(determined);
    // The parameters the covered orientations pin down: none moves by more than it may when
    // one orientation region is left out (docs/uncertainty.md).
    const ParameterAssessment& a = fit.stats;
    Gate stable = atMost("stability", labelOf("stability"), a.largestRegionShiftSigmas,
                         ParameterAssessment::kStableSigmas, "σ",
                         QStringLiteral("poorly determined: %1 — turn the sensor into the "
                                        "directions still missing")
                             .arg(a.poorlyDeterminedNames().join(", ")));
    if (a.validationRegions < 2) {
        stable.pass = false;
        stable.hint = QStringLiteral("the samples lie in fewer than two orientation regions: "
                                     "nothing to check the parameters against");
    }
    gates.push_back(stable);
    const double used = fit.samples * (1.0 - fit.downWeightedShare);
    Gate samples = atLeast("samples", labelOf("samples"), used, t.minSamples, "",
                           "record more samples while turning");
    samples.hint += QStringLiteral(" (%1 of %2 recorded)").arg(used, 0, 'f', 0).arg(samplesTotal);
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
        QJsonObject o{{"name", g.name},           {"label", g.label}, {"value", g.value},
                      {"threshold", g.threshold}, {"pass", g.pass},   {"unit", g.unit}};
        if (g.kind == Gate::Kind::Within)
            o.insert("threshold_max", g.threshold2);
        o.insert("rule", g.kind == Gate::Kind::AtLeast  ? ">="
                         : g.kind == Gate::Kind::AtMost ? "<="
                                                        : "within");
        if (!g.pass)
            o.insert("hint", g.hint);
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
        g.label = o.value("label").toString(g.name);
        g.value = o.value("value").toDouble();
        g.threshold = o.value("threshold").toDouble();
        g.threshold2 = o.value("threshold_max").toDouble();
        const QString rule = o.value("rule").toString();
        g.kind = rule == QLatin1String("<=")       ? Gate::Kind::AtMost
                 : rule == QLatin1String("within") ? Gate::Kind::Within
                                                   : Gate::Kind::AtLeast;
        g.unit = o.value("unit").toString();
        g.pass = o.value("pass").toBool();
        g.hint = o.value("hint").toString();
        gates.push_back(g);
    }
    return gates;
}

} // namespace magbench
