#include "CliSupport.h"
#include "Commands.h"

#include <QCoreApplication>

#include <functional>
#include <map>

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("magbench-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(MAGBENCH_VERSION));

    const std::map<QString, std::function<int(const QStringList&)>> commands = {
        {"paper", cli::runPaper},
        {"simulate", cli::runSimulate},
        {"fit-reference", cli::runFitReference},
        {"calibrate", cli::runCalibrate},
        {"apply", cli::runApply},
        {"export", cli::runExport},
        {"history", cli::runHistory},
        {"serve-sim", cli::runServeSim},
        {"record", cli::runRecord},
        {"ports", cli::runPorts},
        {"demo", cli::runDemo},
        {"write", cli::runWrite},
    };
    const QString usage = QStringLiteral(
        "usage: magbench-cli COMMAND [options]\n"
        "commands:\n"
        "  paper          reproduce section 2 of the paper (--json for one JSON object)\n"
        "  simulate       write a simulated recording (t,x,y,z,ref_x,ref_y,ref_z in nT)\n"
        "  fit-reference  fit the paper's 9-parameter model to a recording with true field "
        "vectors\n"
        "'magbench-cli COMMAND --help' shows a command's options.");

    const QStringList args = app.arguments();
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
        return cli::fail(QStringLiteral("unknown command \"%1\"\n%2").arg(args[1], usage),
                         cli::kUsageError);
    // Each command sees "magbench-cli COMMAND" as its program name.
    QStringList rest = args.mid(2);
    rest.prepend(args[0] + QLatin1Char(' ') + args[1]);
    return it->second(rest);
}
