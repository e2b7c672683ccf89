#include "CliSupport.h"
#include "Commands.h"

#include "paper/PaperReproduction.h"

#include <cmath>

namespace cli {
namespace {

using namespace magbench;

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

void row(QTextStream& s, const QString& what, const QString& ours, const QString& paper)
{
    s.setFieldAlignment(QTextStream::AlignLeft);
    s << "  " << qSetFieldWidth(44) << what << qSetFieldWidth(26) << ours << qSetFieldWidth(0)
      << paper << "\n";
}

void correctedRows(QTextStream& s, const CorrectedScenario& c)
{
    row(s, "", "MagBench", "paper");
    for (int step : PaperReproduction::kSteps) {
        const auto& f = c.sweep.at(step);
        row(s, QStringLiteral("total-field error, %1° sweep (nT)").arg(step),
            signedRange(f.errMin, f.errMax, 3),
            QStringLiteral("within %1").arg(PaperPrinted::kCorrectedErrorBound));
    }
    for (int step : PaperReproduction::kSteps) {
        row(s, QStringLiteral("largest shake error, %1° step (nT)").arg(step),
            QString::number(c.sweep.at(step).shakeMax, 'g', 3),
            QStringLiteral("within %1").arg(PaperPrinted::correctedShakeBound(step)));
    }
    row(s, "total-field error, dynamic shake (nT)",
        signedRange(c.dynamic.errMin, c.dynamic.errMax, 3),
        QStringLiteral("within %1").arg(PaperPrinted::kCorrectedErrorBound));
}

QString humanReport(const PaperReproduction& r)
{
    QString text;
    QTextStream s(&text);
    const auto truth = PaperParams::paperTrue();
    const auto table1 = PaperParams::paperTable1();
    s << "MagBench reproduction of the paper's section 2\n"
         "(field 50 000 nT at 43° inclination, noise-free; sweep φ = 1° to 361°)\n\n";
    s << "Raw output\n";
    row(s, "", "MagBench", "paper");
    const auto& s1 = r.rawSweep.at(1);
    row(s, "total field, 1° sweep (nT)", range(s1.min, s1.max, 1),
        range(PaperPrinted::kRawSweepMin, PaperPrinted::kRawSweepMax, 0) + " (read off a plot)");
    for (int step : PaperReproduction::kSteps) {
        row(s, QStringLiteral("largest shake error, %1° step (nT)").arg(step),
            QString::number(r.rawSweep.at(step).shakeMax, 'f', 2),
            QString::number(PaperPrinted::rawShake(step)));
    }
    row(s, "total field, dynamic shake 1°–2° (nT)", range(r.rawDynamic.min, r.rawDynamic.max, 1),
        range(PaperPrinted::kRawDynamicMin, PaperPrinted::kRawDynamicMax, 0));

    s << "\nTable 1: reference-vector fit of the 1° sweep, offsets held at the zero-offset "
         "device's values\n";
    s << formatFit(r.fitKnownOffset, &truth, &table1);
    s << "\nThe same fit with the offsets free\n";
    s << formatFit(r.fitFreeOffset, &truth, &table1);

    s << "\nCorrected with the paper's rounded Table-1 estimates\n";
    correctedRows(s, r.correctedPaper);
    s << "\nCorrected with MagBench's own estimates\n";
    correctedRows(s, r.correctedOwn);
    return text;
}

} // namespace

int runPaper(const QStringList& args)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Reproduces section 2 of the paper: raw and corrected sweeps, shake error, "
                       "the Table-1 fit and its identifiability."));
    parser.addOption({QStringLiteral("json"), QStringLiteral("Print one JSON object.")});
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    if (!parser.positionalArguments().isEmpty())
        return fail(QStringLiteral("paper takes no file arguments"), kUsageError);

    const PaperReproduction r = reproducePaper();
    if (!r.fitKnownOffset.ok)
        return fail(QStringLiteral("the Table-1 fit failed: %1").arg(r.fitKnownOffset.error));
    if (parser.isSet(QStringLiteral("json")))
        printJson(r.toJson());
    else
        out() << humanReport(r) << Qt::flush;
    return 0;
}

} // namespace cli
