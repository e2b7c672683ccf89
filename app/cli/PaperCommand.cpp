#include "CliSupport.h"
#include "Commands.h"

#include "paper/PaperFigures.h"

#include <cmath>

namespace cli {
namespace {

using namespace magbench;

void row(QTextStream& s, const QString& what, const QString& ours, const QString& paper)
{
    s.setFieldAlignment(QTextStream::AlignLeft);
    s << "  " << qSetFieldWidth(44) << what << qSetFieldWidth(26) << ours << qSetFieldWidth(0)
      << paper << "\n";
}

/// The rows of one section of paperFigures(), under a heading.
void section(QTextStream& s, const std::vector<PaperFigure>& rows, const QString& name)
{
    s << name << "\n";
    row(s, "", "MagBench", "paper");
    for (const auto& f : rows) {
        if (f.section == name)
            row(s, f.figure, f.ours, f.printed);
    }
}

QString humanReport(const PaperReproduction& r)
{
    QString text;
    QTextStream s(&text);
    const auto truth = PaperParams::paperTrue();
    const auto table1 = PaperParams::paperTable1();
    s << "MagBench reproduction of the paper's section 2\n"
         "(field 50 000 nT at 43° inclination, noise-free; sweep φ = 1° to 361°)\n\n";
    const auto rows = paperFigures(r);
    section(s, rows, "Raw output");
    s << "\nTable 1: reference-vector fit of the 1° sweep, offsets held at the zero-offset "
         "device's values\n";
    s << formatFit(r.fitKnownOffset, &truth, &table1);
    s << "\nThe same fit with the offsets free\n";
    s << formatFit(r.fitFreeOffset, &truth, &table1);

    s << "\n";
    section(s, rows, "Corrected with the paper's rounded Table-1 estimates");
    s << "\n";
    section(s, rows, "Corrected with MagBench's own estimates");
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
