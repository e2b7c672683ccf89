#include "Calibration.h"

#include <QJsonArray>

#include <cmath>
#include <limits>

namespace magbench {
namespace {

double heldOutRms(const std::vector<Eigen::Vector3d>& y, const ScalarFitOptions& o, int every)
{
    std::vector<Eigen::Vector3d> train, test;
    std::vector<double> testField;
    ScalarFitOptions trainOptions = o;
    trainOptions.fieldSeriesNt.clear();
    for (std::size_t i = 0; i < y.size(); ++i) {
        const bool out = static_cast<int>(i % every) == every - 1;
        (out ? test : train).push_back(y[i]);
        if (!o.fieldSeriesNt.empty())
            (out ? testField : trainOptions.fieldSeriesNt).push_back(o.fieldSeriesNt[i]);
    }
    const ScalarFitReport f = fitScalar(train, trainOptions);
    if (!f.ok || test.empty())
        return std::numeric_limits<double>::quiet_NaN();
    double sum2 = 0.0;
    for (std::size_t i = 0; i < test.size(); ++i) {
        const double field = testField.empty() ? f.fieldNt : testField[i];
        const double r = f.correction.correct(test[i]).norm() - field;
        sum2 += r * r;
    }
    return std::sqrt(sum2 / static_cast<double>(test.size()));
}

LadderRow rowOf(const ScalarFitReport& f, const std::vector<Eigen::Vector3d>& y,
                const ScalarFitOptions& o, int every)
{
    LadderRow row;
    row.model = f.model;
    row.ok = f.ok;
    row.error = f.error;
    if (!f.ok)
        return row;
    const double n = static_cast<double>(f.samples);
    row.parameters = f.stats.identifiability.freeCount;
    row.residualRms = f.residualRms;
    const double rss = std::max(f.residualRms * f.residualRms * n, 1e-300);
    row.aic = n * std::log(rss / n) + 2.0 * row.parameters;
    row.bic = n * std::log(rss / n) + row.parameters * std::log(n);
    row.heldOutRms = heldOutRms(y, o, every);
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
constexpr const char* kPlausibility[] = {"field", "offset", "conditioning", "correlation"};

void judgePlausibility(LadderRow* row, const std::vector<Gate>& gates)
{
    QStringList failed;
    for (const Gate& g : gates) {
        for (const char* name : kPlausibility) {
            if (g.name == QLatin1String(name) && !g.pass)
                failed << g.label;
        }
    }
    row->plausible = failed.isEmpty();
    row->implausible = failed.join(", ");
}

/// The lowest BIC among the plausible models; a simpler model within 2 of it wins (the data
/// cannot tell them apart), and so does paper9 against affine12, which a scalar fit sees as the
/// same family up to a rotation. A model whose solution is implausible (a collapse onto a huge,
/// flat ellipsoid, typical of poor coverage) is never recommended while another is plausible.
std::pair<ScalarModel, QString> recommend(const std::vector<LadderRow>& ladder)
{
    const LadderRow* best = nullptr;
    bool onlyWeak = true;
    for (const auto& r : ladder) {
        if (r.ok && r.plausible)
            onlyWeak = false;
    }
    for (const auto& r : ladder) {
        if (!r.ok || !r.identifiable || (!onlyWeak && !r.plausible))
            continue;
        if (!best || r.bic < best->bic - 2.0)
            best = &r;
    }
    if (!best)
        return {ScalarModel::Paper9, QStringLiteral("no model is determined by these data; "
                                                    "showing paper9")};
    QString reason = QStringLiteral("%1: lowest BIC (%2)")
                         .arg(scalarmodel::name(best->model))
                         .arg(best->bic, 0, 'f', 0);
    for (const auto& r : ladder) {
        if (&r == best || !r.ok)
            continue;
        if (r.model == ScalarModel::Affine12 && best->model == ScalarModel::Paper9 &&
            std::abs(r.bic - best->bic) <= 2.0)
            reason += QStringLiteral("; affine12 fits the same, as a scalar fit cannot see the "
                                     "rotation between them, so the physical model is kept");
        else if (!r.plausible)
            reason += QStringLiteral("; %1 is implausible (%2)")
                          .arg(scalarmodel::name(r.model), r.implausible);
        else if (r.model < best->model)
            reason += QStringLiteral("; %1 leaves %2 nT rms against %3 nT")
                          .arg(scalarmodel::name(r.model))
                          .arg(r.residualRms, 0, 'g', 4)
                          .arg(best->residualRms, 0, 'g', 4);
    }
    if (onlyWeak)
        reason += QStringLiteral("; no model gives a plausible solution from these data");
    return {best->model, reason};
}

} // namespace

CalibrationResult calibrate(const std::vector<Eigen::Vector3d>& rawNt, const CalibrationOptions& o)
{
    CalibrationResult result;
    result.samplesTotal = static_cast<int>(rawNt.size());
    if (rawNt.size() < 20) {
        result.error = QStringLiteral("%1 samples is too few to calibrate (at least 20, and a few "
                                      "hundred over the whole sphere for a good result)")
                           .arg(rawNt.size());
        return result;
    }
    std::vector<ScalarFitReport> fits;
    for (ScalarModel m : scalarmodel::all()) {
        if (o.fit.cancel && o.fit.cancel()) {
            result.error = QStringLiteral("cancelled");
            return result;
        }
        if (o.progress)
            o.progress(1 + static_cast<int>(m), CalibrationOptions::kProgressSteps,
                       QStringLiteral("fitting the %1 model").arg(scalarmodel::name(m)));
        ScalarFitOptions fo = o.fit;
        fo.model = m;
        fits.push_back(fitScalar(rawNt, fo));
        LadderRow row = rowOf(fits.back(), rawNt, fo, std::max(2, o.holdOutEvery));
        if (row.ok) {
            row.coverage = coverageOf(fits.back(), rawNt, &result.cells);
            judgePlausibility(
                &row, evaluateGates(fits.back(), row.coverage, result.samplesTotal, o.gates));
        }
        result.ladder.push_back(row);
    }
    std::tie(result.recommended, result.recommendation) = recommend(result.ladder);
    const ScalarModel chosen = o.autoModel ? result.recommended : o.fit.model;
    result.fit = fits[static_cast<std::size_t>(chosen)];
    if (!result.fit.ok) {
        result.error = QStringLiteral("the %1 fit failed: %2")
                           .arg(scalarmodel::name(chosen), result.fit.error);
        return result;
    }
    result.coverage = coverageOf(result.fit, rawNt, &result.cells);
    result.gates = evaluateGates(result.fit, result.coverage, result.samplesTotal, o.gates);
    result.passed = allPass(result.gates);
    result.ok = true;
    return result;
}

QJsonObject CalibrationResult::ladderJson() const
{
    QJsonArray rows;
    auto number = [](double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); };
    for (const auto& r : ladder) {
        QJsonObject o{{"model", scalarmodel::name(r.model)}, {"ok", r.ok}};
        if (!r.ok) {
            o.insert("error", r.error);
        } else {
            o.insert("parameters", r.parameters);
            o.insert("residual_rms_nT", r.residualRms);
            o.insert("aic", r.aic);
            o.insert("bic", r.bic);
            o.insert("held_out_rms_nT", number(r.heldOutRms));
            o.insert("identifiable", r.identifiable);
            o.insert("well_determined", r.wellDetermined);
            o.insert("coverage", r.coverage);
            o.insert("plausible", r.plausible);
            if (!r.plausible)
                o.insert("implausible", r.implausible);
        }
        rows.append(o);
    }
    return {{"models", rows},
            {"recommended", scalarmodel::name(recommended)},
            {"reason", recommendation}};
}

} // namespace magbench
