#include "PaperReproduction.h"

#include "analysis/ShakeAnalysis.h"
#include "sim/Simulator.h"

#include <QJsonArray>

#include <algorithm>

namespace magbench {
namespace {

SimulatorConfig paperConfig()
{
    SimulatorConfig c;
    c.field = EarthField::paper();
    c.params = PaperParams::paperTrue();
    return c;
}

Recording sweepRecording(int step)
{
    return Simulator(paperConfig()).run(trajectory::sweep(PaperReproduction::kSweepStartDeg, step));
}

Recording dynamicRecording()
{
    return Simulator(paperConfig())
        .run(trajectory::shake(PaperReproduction::kShakeFirstDeg,
                               PaperReproduction::kShakeSecondDeg,
                               PaperReproduction::kShakeSamples));
}

FieldFigures fieldFigures(const std::vector<Eigen::Vector3d>& v)
{
    const ShakeStats s = shake::analyze(v);
    return {s.fieldMin, s.fieldMax, s.shakeMax};
}

CorrectedFigures correctedFigures(const PaperModel& model, const std::vector<Eigen::Vector3d>& y)
{
    std::vector<Eigen::Vector3d> b;
    b.reserve(y.size());
    for (const auto& v : y)
        b.push_back(model.correct(v));
    const ShakeStats s = shake::analyze(b);
    const double f = EarthField::paper().magnitude;
    return {s.fieldMin - f, s.fieldMax - f, s.shakeMax};
}

QJsonObject toJson(const FieldFigures& f)
{
    return {{"min_nT", f.min}, {"max_nT", f.max}, {"shake_max_nT", f.shakeMax}};
}

QJsonObject toJson(const CorrectedFigures& f)
{
    return {{"err_min_nT", f.errMin}, {"err_max_nT", f.errMax}, {"shake_max_nT", f.shakeMax}};
}

QJsonObject toJson(const CorrectedScenario& c)
{
    QJsonObject sweep;
    for (const auto& [step, f] : c.sweep)
        sweep.insert(QString::number(step), toJson(f));
    return {{"sweep", sweep}, {"dynamic", toJson(c.dynamic)}};
}

} // namespace

double PaperPrinted::rawShake(int stepDeg)
{
    return stepDeg == 1 ? 109.5 : stepDeg == 2 ? 219.0 : 546.9;
}

double PaperPrinted::correctedShakeBound(int stepDeg)
{
    return stepDeg == 1 ? 0.003 : stepDeg == 2 ? 0.006 : 0.015;
}

CorrectedScenario correctPaperScenario(const PaperParams& estimates)
{
    const PaperModel model(estimates);
    CorrectedScenario c;
    for (int step : PaperReproduction::kSteps)
        c.sweep[step] = correctedFigures(model, sweepRecording(step).output);
    c.dynamic = correctedFigures(model, dynamicRecording().output);
    return c;
}

PaperReproduction reproducePaper()
{
    PaperReproduction r;
    for (int step : PaperReproduction::kSteps)
        r.rawSweep[step] = fieldFigures(sweepRecording(step).output);
    r.rawDynamic = fieldFigures(dynamicRecording().output);

    // The paper fits the 1° sweep with the offsets from its zero-offset device.
    const Recording sweep1 = sweepRecording(1);
    ReferenceFitOptions known;
    known.holdOffsets(PaperParams::paperTrue().offset);
    r.fitKnownOffset = fitReference(sweep1.output, sweep1.reference, known);
    r.fitFreeOffset = fitReference(sweep1.output, sweep1.reference);

    r.correctedPaper = correctPaperScenario(PaperParams::paperTable1());
    r.correctedOwn = correctPaperScenario(r.fitKnownOffset.params);
    return r;
}

QJsonObject PaperReproduction::toJson() const
{
    QJsonObject sweep;
    for (const auto& [step, f] : rawSweep)
        sweep.insert(QString::number(step), magbench::toJson(f));
    QJsonObject dynamic = magbench::toJson(rawDynamic);
    QJsonObject raw{{"sweep", sweep}, {"dynamic", dynamic}};
    return {{"raw", raw},
            {"fit_known_offset", fitKnownOffset.toJson()},
            {"fit_free_offset", fitFreeOffset.toJson()},
            {"corrected_paper_estimates", magbench::toJson(correctedPaper)},
            {"corrected_own_estimates", magbench::toJson(correctedOwn)}};
}

} // namespace magbench
