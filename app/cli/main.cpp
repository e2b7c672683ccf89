#include "CliSupport.h"
#include "Commands.h"

#include "io/Language.h"

#include <QCoreApplication>

#include <functional>
#include <map>
#include <memory>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

int main(int argc, char* argv[])
{
#if defined(__GLIBC__)
    // A large block freed goes back to the heap, not to the system, so that the next one reuses
    // its pages: on a virtual machine each fresh page costs microseconds to fault in, and a
    // 100 000-sample recording passes through several arrays of megabytes (docs/benchmarks.md).
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
    const std::unique_ptr<QCoreApplication> app = cli::makeApplication(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("magbench-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(MAGBENCH_VERSION));

    const std::map<QString, std::function<int(const QStringList&)>> commands = {
        {"paper", cli::runPaper},
        {"simulate", cli::runSimulate},
        {"fit-reference", cli::runFitReference},
        {"calibrate", cli::runCalibrate},
        {"apply", cli::runApply},
        {"shake", cli::runShake},
        {"report", cli::runReport},
        {"history", cli::runHistory},
        {"export", cli::runExport},
        {"serve-sim", cli::runServeSim},
        {"record", cli::runRecord},
        {"ports", cli::runPorts},
        {"demo", cli::runDemo},
        {"write", cli::runWrite},
        {"line", cli::runLine},
    };

    // --lang en|zh_CN, anywhere on the line, for every command; else the system's language.
    QStringList args = app->arguments();
    bool langMissing = false;
    const QString asked = magbench::language::takeOption(args, &langMissing);
    const QString lang = magbench::language::normalise(asked);
    if (langMissing || (!asked.isNull() && lang.isEmpty())) {
        // Said in the system's language, as there is no other to say it in.
        magbench::language::install(magbench::language::choose({}, {}));
        return cli::fail(QCoreApplication::translate("cli::main", "--lang needs one of: %1")
                             .arg(magbench::language::available().join(QStringLiteral(", "))),
                         cli::kUsageError);
    }
    QString langError;
    if (!magbench::language::install(magbench::language::choose(lang, {}), &langError))
        cli::err() << "magbench-cli: "
                   << QCoreApplication::translate("cli::main", "%1; English it is").arg(langError)
                   << Qt::endl;
    // Built once the language is installed: it is said in that language.
    struct Line
    {
        const char* command;
        const char* text;
    };
    static const Line lines[] = {
        {"paper",
         QT_TRANSLATE_NOOP("cli::main",
                           "reproduce section 2 of the paper (--json for one JSON object)")},
        {"simulate", QT_TRANSLATE_NOOP("cli::main", "write a simulated recording "
                                                    "(t,x,y,z,ref_x,ref_y,ref_z in nT)")},
        {"fit-reference",
         QT_TRANSLATE_NOOP("cli::main",
                           "fit the paper's 9-parameter model to a recording with true field "
                           "vectors")},
        {"calibrate", QT_TRANSLATE_NOOP("cli::main", "calibrate a hand-rotated sensor from its "
                                                     "recording alone (a profile)")},
        {"apply", QT_TRANSLATE_NOOP("cli::main", "apply a profile to a recording")},
        {"shake", QT_TRANSLATE_NOOP("cli::main",
                                    "the paper's shake error of a recording, raw and corrected")},
        {"demo", QT_TRANSLATE_NOOP("cli::main",
                                   "the whole bench job on the simulated magnetometer, headless")},
        {"serve-sim", QT_TRANSLATE_NOOP("cli::main", "the simulated magnetometer on a pty, "
                                                     "speaking a real wire format")},
        {"record", QT_TRANSLATE_NOOP("cli::main", "record a serial port: samples and every byte")},
        {"ports", QT_TRANSLATE_NOOP("cli::main", "list the serial ports")},
        {"export", QT_TRANSLATE_NOOP("cli::main", "a profile for a firmware: motioncal, "
                                                  "ardupilot, px4, c-header, json")},
        {"write", QT_TRANSLATE_NOOP("cli::main", "write a profile into a MotionCal-protocol "
                                                 "device, confirmed by its echo")},
        {"line", QT_TRANSLATE_NOOP("cli::main", "the bench line: sensor ids on stdin, one "
                                                "calibration each, a JSON line per sensor")},
        {"report", QT_TRANSLATE_NOOP("cli::main", "the calibration certificate of a profile as "
                                                  "PDF (and page images)")},
        {"history", QT_TRANSLATE_NOOP("cli::main", "the calibration history database: sensors, "
                                                   "list, show, compare, drift, add")},
    };
    QString usage =
        QCoreApplication::translate("cli::main", "usage: magbench-cli COMMAND [options]") +
        QLatin1Char('\n') + QCoreApplication::translate("cli::main", "commands:") +
        QLatin1Char('\n');
    for (const Line& line : lines)
        usage += QStringLiteral("  %1 %2\n")
                     .arg(QLatin1String(line.command), -14)
                     .arg(QCoreApplication::translate("cli::main", line.text));
    usage += QCoreApplication::translate("cli::main", "every command takes --lang en|zh_CN: the "
                                                      "language of its text (default: the "
                                                      "system's)") +
             QLatin1Char('\n') +
             QCoreApplication::translate(
                 "cli::main", "'magbench-cli COMMAND --help' shows a command's options.");
    if (args.size() < 2) {
        cli::err() << usage << Qt::endl;
        return cli::kUsageError;
    }
    if (args[1] == "--help" || args[1] == "-h" || args[1] == "help") {
        cli::out() << usage << Qt::endl;
        return 0;
    }
    if (args[1] == "--version") {
        cli::out() << "magbench-cli " << MAGBENCH_VERSION << Qt::endl;
        return 0;
    }
    const auto it = commands.find(args[1]);
    if (it == commands.end())
        return cli::fail(QCoreApplication::translate("cli::main", "unknown command \"%1\"\n%2")
                             .arg(args[1], usage),
                         cli::kUsageError);
    // Each command sees "magbench-cli COMMAND" as its program name.
    QStringList rest = args.mid(2);
    rest.prepend(args[0] + QLatin1Char(' ') + args[1]);
    return it->second(rest);
}
