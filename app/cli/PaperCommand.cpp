#include "CliSupport.h"
#include "Commands.h"

#include "paper/PaperFigures.h"

#include <cmath>

namespace cli {
namespace {

using namespace magbench;

void row(QString& s, const QString& what, const QString& ours, const QString& paper)
{
    s += QStringLiteral("  ") + padded(what, 44) + padded(ours, 26) + paper + QLatin1Char('\n');
}

/// The rows of one section of paperFigures(), under its heading.
void section(QString& s, const std::vector<PaperFigure>& rows, const QString& name)
{
    s += name + QLatin1Char('\n');
    row(s, QString(), QStringLiteral("MagBench"),
        QCoreApplication::translate("cli::paper", "paper", "the column of the paper's figures"));
    for (const auto& f : rows) {
        if (f.section == name)
            row(s, f.figure, f.ours, f.printed);
    }
}

QString humanReport(const PaperReproduction& r)
{
    QString s;
    const auto truth = PaperParams::paperTrue();
    const auto table1 = PaperParams::paperTable1();
    s += QCoreApplication::translate("cli::paper",
                                     "MagBench reproduction of the paper's section 2") +
         QLatin1Char('\n') +
         QCoreApplication::translate("cli::paper", "(field 50 000 nT at 43° inclination, "
                                                   "noise-free; sweep φ = 1° to 361°)") +
         QStringLiteral("\n\n");
    const auto rows = paperFigures(r);
    // The sections in their order (raw, corrected with the paper's estimates, with ours),
    // whatever their names.
    QStringList sections;
    for (const auto& f : rows) {
        if (!sections.contains(f.section))
            sections << f.section;
    }
    if (!sections.isEmpty())
        section(s, rows, sections[0]);
    s += QLatin1Char('\n') +
         QCoreApplication::translate("cli::paper", "Table 1: reference-vector fit of the 1° "
                                                   "sweep, offsets held at the zero-offset "
                                                   "device's values") +
         QLatin1Char('\n');
    s += formatFit(r.fitKnownOffset, &truth, &table1);
    s += QLatin1Char('\n') +
         QCoreApplication::translate("cli::paper", "The same fit with the offsets free") +
         QLatin1Char('\n');
    s += formatFit(r.fitFreeOffset, &truth, &table1);
    for (int i = 1; i < sections.size(); ++i) {
        s += QLatin1Char('\n');
        section(s, rows, sections[i]);
    }
    return s;
}

} // namespace

int runPaper(const QStringList& args)
{
    Parser parser;
    parser.setApplicationDescription(
        QCoreApplication::translate("cli::paper", "Reproduces section 2 of the paper: raw and "
                                                  "corrected sweeps, shake error, the Table-1 fit "
                                                  "and its identifiability."));
    parser.addOption({QStringLiteral("json"),
                      QCoreApplication::translate("cli::paper", "Print one JSON object.")});
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    if (!parser.positionalArguments().isEmpty())
        return fail(QCoreApplication::translate("cli::paper", "paper takes no file arguments"),
                    kUsageError);

    const PaperReproduction r = reproducePaper();
    if (!r.fitKnownOffset.ok)
        return fail(QCoreApplication::translate("cli::paper", "the Table-1 fit failed: %1")
                        .arg(r.fitKnownOffset.error));
    if (parser.isSet(QStringLiteral("json")))
        printJson(r.toJson());
    else
        out() << humanReport(r) << Qt::flush;
    return 0;
}

} // namespace cli
