#include "CliSupport.h"
#include "Commands.h"

#include "export/FirmwareExport.h"
#include "profile/CalibrationProfile.h"

#include "io/AtomicFile.h"

#include <limits>

namespace cli {

using namespace magbench;

int runExport(const QStringList& args)
{
    Parser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "cli::export", "Writes a calibration profile in a firmware's own format."));
    parser.addPositionalArgument(
        "PROFILE.json", QCoreApplication::translate("cli::export", "The calibration profile."));
    parser.addOptions({
        {"format",
         QCoreApplication::translate(
             "cli::export",
             "motioncal (68-byte packet), ardupilot (.param), px4 (.params), c-header or json."),
         QCoreApplication::translate("cli::export", "FORMAT")},
        {"out",
         QCoreApplication::translate("cli::export",
                                     "The file to write (never the profile itself)."),
         "FILE"},
        replaceProfileOption(),
        {"instance",
         QCoreApplication::translate(
             "cli::export",
             "ArduPilot compass 1..3 (default 1), PX4 magnetometer 0..3 (default 0)."),
         "N"},
        {"device-id",
         QCoreApplication::translate("cli::export",
                                     "The compass's device id: PX4's CAL_MAGn_ID (needed for "
                                     "px4), ArduPilot's COMPASS_DEV_ID line. Default: the "
                                     "vehicle compass the profile was recorded from."),
         "ID"},

    });
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    const QStringList pos = parser.positionalArguments();
    if (pos.size() != 1)
        return fail(QCoreApplication::translate("cli::export", "export needs one PROFILE.json"),
                    kUsageError);
    if (!parser.isSet("out"))
        return fail(QCoreApplication::translate("cli::export", "export needs --out FILE"),
                    kUsageError);
    if (const QString why = outputRefusal(parser, "out", pos); !why.isEmpty())
        return fail(why, kUsageError);
    const auto format = formatFromName(parser.value("format"));
    if (!format)
        return fail(QCoreApplication::translate("cli::export", "--format must be one of %1")
                        .arg(formatNames().join(", ")),
                    kUsageError);
    ExportOptions options;
    bool ok = true;
    if (parser.isSet("instance")) {
        options.instance = parser.value("instance").toInt(&ok);
        if (!ok)
            return fail(
                QCoreApplication::translate("cli::export", "--instance must be a whole number"),
                kUsageError);
    }
    if (parser.isSet("device-id")) {
        const qulonglong id = parser.value("device-id").toULongLong(&ok, 0);
        if (!ok || id > std::numeric_limits<std::uint32_t>::max())
            return fail(QCoreApplication::translate(
                            "cli::export", "--device-id must be an unsigned 32-bit number"),
                        kUsageError);
        options.deviceId = static_cast<std::uint32_t>(id);
    }
    const QString optionsProblem = optionsError(*format, options);
    if (!optionsProblem.isEmpty())
        return fail(optionsProblem, kUsageError);

    QString error;
    const auto profile = CalibrationProfile::load(pos[0], &error);
    if (!profile)
        return fail(error);
    const ExportResult result = exportProfile(*profile, *format, options);
    if (!result.ok)
        return fail(QStringLiteral("%1: %2").arg(pos[0], result.error));

    const QString path = parser.value("out");
    if (!writeFileAtomically(path, result.bytes, &error))
        return fail(error);
    for (const QString& note : result.notes)
        out() << note << Qt::endl;
    out() << QCoreApplication::translate("cli::export", "Written %1 (%2 bytes)")
                 .arg(path, QString::number(result.bytes.size()))
          << Qt::endl;
    return 0;
}

} // namespace cli
