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
    Parser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "cli::apply", "Corrects a recording with a calibration profile: writes t,x,y,z in nT."));
    parser.addPositionalArgument(
        "PROFILE.json", QCoreApplication::translate("cli::apply", "The calibration profile."));
    parser.addPositionalArgument(
        "FILE.csv", QCoreApplication::translate(
                        "cli::apply", "The raw recording (x,y,z in the device's units)."));
    parser.addOptions({
        {"units",
         QCoreApplication::translate("cli::apply",
                                     "The raw units, if not those the profile was made from."),
         QCoreApplication::translate("cli::apply", "UNITS")},
        {"out",
         QCoreApplication::translate(
             "cli::apply", "The corrected CSV to write (never the profile or the recording)."),
         "OUT.csv"},
        replaceProfileOption(),

    });
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    const QStringList pos = parser.positionalArguments();
    if (pos.size() != 2)
        return fail(
            QCoreApplication::translate("cli::apply", "apply needs PROFILE.json and FILE.csv"),
            kUsageError);
    if (!parser.isSet("out"))
        return fail(QCoreApplication::translate("cli::apply", "apply needs --out OUT.csv"),
                    kUsageError);

    if (const QString why = outputRefusal(parser, "out", pos); !why.isEmpty())
        return fail(why, kUsageError);
    QString error;
    if (parser.isSet("units") && !units::valid(parser.value("units"), &error))
        return fail(QStringLiteral("--units: %1").arg(error), kUsageError);
    auto profile = CalibrationProfile::load(pos[0], &error);
    if (!profile)
        return fail(error);
    auto rec = recordingcsv::read(pos[1], recordingcsv::Reference::Optional, &error);
    if (!rec)
        return fail(error);
    if (parser.isSet("units")) {
        const auto u = units::parse(parser.value("units"), rec->output, &error);
        if (!u)
            return fail(error, kUsageError);
        profile->inputUnits = u->name;
        profile->inputNtPerUnit = u->ntPerUnit;
    }
    // The units check of every reader of samples, on the raw samples in nT.
    {
        InputUnits u;
        u.name = profile->inputUnits;
        u.ntPerUnit = profile->inputNtPerUnit;
        if (const QString bad = units::implausibleMagnitude(pos[1], u, u.toNt(rec->output));
            !bad.isEmpty())
            return fail(bad);
    }
    // Corrected in place: the raw samples are not needed once corrected.
    Recording corrected;
    corrected.time = std::move(rec->time);
    corrected.output = std::move(rec->output);
    double sum = 0.0, sum2 = 0.0;
    for (auto& y : corrected.output) {
        y = profile->apply(y);
        const double f = y.norm();
        sum += f;
        sum2 += (f - profile->referenceFieldNt) * (f - profile->referenceFieldNt);
    }
    if (!recordingcsv::write(parser.value("out"), corrected, &error))
        return fail(error);
    const double n = static_cast<double>(corrected.size());
    out() << QCoreApplication::translate("cli::apply",
                                         "corrected %1 samples to %2: mean |B| %3 nT, rms "
                                         "against %4 nT %5 nT")
                 .arg(corrected.size())
                 .arg(parser.value("out"), QString::number(sum / n, 'f', 1),
                      QString::number(profile->referenceFieldNt, 'f', 1),
                      QString::number(std::sqrt(sum2 / n), 'f', 2))
          << Qt::endl;
    return 0;
}

} // namespace cli
