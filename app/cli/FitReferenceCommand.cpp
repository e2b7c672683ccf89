#include "CliSupport.h"
#include "Commands.h"

#include "io/RecordingCsv.h"

namespace cli {

using namespace magbench;

int runFitReference(const QStringList& args)
{
    Parser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "cli::fit-reference",
        "Fits the paper's 9-parameter model to a recording that holds the true "
        "field vectors (columns x,y,z,ref_x,ref_y,ref_z, nT)."));
    parser.addPositionalArgument(
        "FILE.csv", QCoreApplication::translate("cli::fit-reference", "The recording."));
    parser.addOptions({
        {"fix-offset",
         QCoreApplication::translate("cli::fit-reference",
                                     "Hold the offsets at these values (nT)."),
         "X,Y,Z"},
        {"exact-angle", QCoreApplication::translate(
                            "cli::fit-reference", "Fit the exact-angle projection (paper eq. 1).")},
        {"json", QCoreApplication::translate("cli::fit-reference", "Print one JSON object.")},

    });
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    const QStringList files = parser.positionalArguments();
    if (files.size() != 1)
        return fail(QCoreApplication::translate("cli::fit-reference",
                                                "fit-reference needs exactly one FILE.csv"),
                    kUsageError);

    ReferenceFitOptions options;
    QString error;
    if (parser.isSet("fix-offset")) {
        const auto q = parseTriple(parser.value("fix-offset"), &error);
        if (!q)
            return fail(
                QCoreApplication::translate("cli::fit-reference", "--fix-offset: %1").arg(error),
                kUsageError);
        options.holdOffsets(*q);
    }
    if (parser.isSet("exact-angle"))
        options.projection = Projection::ExactAngle;

    const auto rec = recordingcsv::read(files[0], recordingcsv::Reference::Required, &error);
    if (!rec)
        return fail(error);
    const ReferenceFitReport report = fitReference(rec->output, rec->reference, options);
    if (!report.ok)
        return fail(QStringLiteral("%1: %2").arg(files[0], report.error));
    if (parser.isSet("json"))
        printJson(report.toJson());
    else
        out() << QCoreApplication::translate("cli::fit-reference", "Reference-vector fit of %1")
                     .arg(files[0])
              << "\n"
              << formatFit(report) << Qt::flush;
    return 0;
}

} // namespace cli
