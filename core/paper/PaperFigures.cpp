#include "PaperFigures.h"

#include "sim/Simulator.h"

#include <cmath>

#include <QCoreApplication>

namespace magbench {
namespace {

QString range(double lo, double hi, int decimals)
{
    return QStringLiteral("%1 … %2").arg(lo, 0, 'f', decimals).arg(hi, 0, 'f', decimals);
}

QString signedRange(double lo, double hi, int decimals)
{
    // Figures far below the printed decimals (MagBench's own estimates) keep their magnitude.
    auto sgn = [&](double v) {
        const bool tiny = v != 0.0 && std::abs(v) < 0.5 * std::pow(10.0, -decimals);
        return (v >= 0 ? QStringLiteral("+") : QString()) +
               (tiny ? QString::number(v, 'e', 1) : QString::number(v, 'f', decimals));
    };
    return sgn(lo) + QStringLiteral(" … ") + sgn(hi);
}

void corrected(std::vector<PaperFigure>& rows, const QString& section, const CorrectedScenario& c)
{
    for (int step : PaperReproduction::kSteps) {
        const auto& f = c.sweep.at(step);
        rows.push_back(
            {section,
             QCoreApplication::translate("paper", "total-field error, %1° sweep (nT)").arg(step),
             signedRange(f.errMin, f.errMax, 3),
             QCoreApplication::translate("paper", "within %1")
                 .arg(PaperPrinted::kCorrectedErrorBound)});
    }
    for (int step : PaperReproduction::kSteps) {
        rows.push_back(
            {section,
             QCoreApplication::translate("paper", "largest shake error, %1° step (nT)").arg(step),
             QString::number(c.sweep.at(step).shakeMax, 'g', 3),
             QCoreApplication::translate("paper", "within %1")
                 .arg(PaperPrinted::correctedShakeBound(step))});
    }
    rows.push_back({section,
                    QCoreApplication::translate("paper", "total-field error, dynamic shake (nT)"),
                    signedRange(c.dynamic.errMin, c.dynamic.errMax, 3),
                    QCoreApplication::translate("paper", "within %1")
                        .arg(PaperPrinted::kCorrectedErrorBound)});
}

} // namespace

std::vector<PaperFigure> paperFigures(const PaperReproduction& r)
{
    std::vector<PaperFigure> rows;
    const QString raw = QCoreApplication::translate("paper", "Raw output");
    const auto& s1 = r.rawSweep.at(1);
    rows.push_back({raw, QCoreApplication::translate("paper", "total field, 1° sweep (nT)"),
                    range(s1.min, s1.max, 1),
                    QCoreApplication::translate("paper", "%1 (read off a plot)")
                        .arg(range(PaperPrinted::kRawSweepMin, PaperPrinted::kRawSweepMax, 0))});
    for (int step : PaperReproduction::kSteps) {
        rows.push_back(
            {raw,
             QCoreApplication::translate("paper", "largest shake error, %1° step (nT)").arg(step),
             QString::number(r.rawSweep.at(step).shakeMax, 'f', 2),
             QString::number(PaperPrinted::rawShake(step))});
    }
    rows.push_back({raw,
                    QCoreApplication::translate("paper", "total field, dynamic shake 1°–2° (nT)"),
                    range(r.rawDynamic.min, r.rawDynamic.max, 1),
                    range(PaperPrinted::kRawDynamicMin, PaperPrinted::kRawDynamicMax, 0)});
    corrected(rows,
              QCoreApplication::translate("paper",
                                          "Corrected with the paper's rounded Table-1 estimates"),
              r.correctedPaper);
    corrected(rows, QCoreApplication::translate("paper", "Corrected with MagBench's own estimates"),
              r.correctedOwn);
    return rows;
}

PaperSweep paperSweep(const PaperParams& own)
{
    SimulatorConfig c;
    const Recording rec =
        Simulator(c).run(trajectory::sweep(PaperReproduction::kSweepStartDeg, 1.0));
    const PaperModel paper(PaperParams::paperTable1()), ours(own);
    PaperSweep s;
    for (int i = 0; i < rec.size(); ++i) {
        const Eigen::Vector3d& y = rec.output[static_cast<std::size_t>(i)];
        s.phiDeg.push_back(PaperReproduction::kSweepStartDeg + i);
        s.raw.push_back(y.norm());
        s.correctedPaper.push_back(paper.correct(y).norm());
        s.correctedOwn.push_back(ours.correct(y).norm());
    }
    return s;
}

} // namespace magbench
