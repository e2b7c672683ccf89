#include "CliSupport.h"
#include "Commands.h"

#include "io/RecordingCsv.h"
#include "io/Units.h"
#include "profile/CalibrationProfile.h"

#include <cmath>

namespace cli {

using namespace magbench;

int runApply(const QStringList& args)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Corrects a recording with a calibration profile: writes t,x,y,z in nT."));
    parser.addPositionalArgument("PROFILE.json", "The calibration profile.");
    parser.addPositionalArgument("FILE.csv", "The raw recording (x,y,z in the device's units).");
    parser.addOptions({
        {"units", "The raw units, if not those the profile was made from.", "UNITS"},
        {"out", "The corrected CSV to write (never the profile or the recording).", "OUT.csv"},
    });
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    const QStringList pos = parser.positionalArguments();
    if (pos.size() != 2)
        return fail(QStringLiteral("apply needs PROFILE.json and FILE.csv"), kUsageError);
    if (!parser.isSet("out"))
        return fail(QStringLiteral("apply needs --out OUT.csv"), kUsageError);

    if (const QString same = outputIsInput("out", parser.value("out"), pos); !same.isEmpty())
        return fail(same, kUsageError);
    QString error;
    if (parser.isSet("units") && !units::valid(parser.value("units"), &error))
        return fail(QStringLiteral("--units: %1").arg(error), kUsageError);
    auto profile = CalibrationProfile::load(pos[0], &error);
    if (!profile)
        return fail(error);
    const auto rec = recordingcsv::read(pos[1], recordingcsv::Reference::Optional, &error);
    if (!rec)
        return fail(error);
    if (parser.isSet("units")) {
        const auto u = units::parse(parser.value("units"), rec->output, &error);
        if (!u)
            return fail(error, kUsageError);
        profile->inputUnits = u->name;
        profile->inputNtPerUnit = u->ntPerUnit;
    }
    Recording corrected;
    corrected.time = rec->time;
    double sum = 0.0, sum2 = 0.0;
    for (const auto& y : rec->output) {
        corrected.output.push_back(profile->apply(y));
        const double f = corrected.output.back().norm();
        sum += f;
        sum2 += (f - profile->referenceFieldNt) * (f - profile->referenceFieldNt);
    }
    if (!recordingcsv::write(parser.value("out"), corrected, &error))
        return fail(error);
    const double n = static_cast<double>(corrected.size());
    out() << "corrected " << corrected.size() << " samples to " << parser.value("out")
          << ": mean |B| " << QString::number(sum / n, 'f', 1) << " nT, rms against "
          << QString::number(profile->referenceFieldNt, 'f', 1) << " nT "
          << QString::number(std::sqrt(sum2 / n), 'f', 2) << " nT" << Qt::endl;
    return 0;
}

} // namespace cli
