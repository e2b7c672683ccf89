#include "CliSupport.h"
#include "Commands.h"

#include "device/DeviceSession.h"

#include <QCoreApplication>
#include <QTimer>

#include <csignal>

namespace cli {
namespace {

using namespace magbench;

void quitOnSignal(int)
{
    QMetaObject::invokeMethod(QCoreApplication::instance(), &QCoreApplication::quit,
                              Qt::QueuedConnection);
}

} // namespace

int runRecord(const QStringList& args)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Records from a serial port: decoded samples to FILE.csv (t,x,y,z in nT, then the raw "
        "numbers) and every byte to FILE.csv.bytes, flushed as they arrive."));
    parser.addOptions({
        {"port", "The port: /dev/ttyUSB0, a pty, …", "PATH"},
        {"protocol", "auto, motioncal, uni, hmr2300-ascii, hmr2300-binary or csv.", "P", "auto"},
        {"baud", "Baud rate.", "N", "115200"},
        {"seconds", "Stop after this long (default: until Ctrl-C).", "S"},
        {"out", "The recording to write.", "FILE.csv"},
    });
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    if (!parser.isSet("port") || !parser.isSet("out"))
        return fail(QStringLiteral("record needs --port PATH and --out FILE.csv"), kUsageError);
    SessionOptions o;
    o.serial.port = parser.value("port");
    QString error;
    o.serial.baud =
        static_cast<qint32>(numberOption(parser, "baud", 115200, &error, 50, 1e7).value_or(0));
    const double seconds = numberOption(parser, "seconds", 0, &error, 0, 1e7).value_or(0);
    if (!error.isEmpty())
        return fail(error, kUsageError);
    if (parser.value("protocol") != "auto") {
        o.protocol = protocol::fromName(parser.value("protocol"));
        if (!o.protocol)
            return fail(QStringLiteral("--protocol \"%1\": use auto or one of motioncal, uni, "
                                       "hmr2300-ascii, hmr2300-binary, csv")
                            .arg(parser.value("protocol")),
                        kUsageError);
    }
    o.recordPath = parser.value("out");

    DeviceSession session;
    int exitCode = 0;
    QObject::connect(&session, &DeviceSession::stateChanged, [&](LinkState s, const QString& m) {
        err() << "magbench-cli: " << m << Qt::endl;
        if (s == LinkState::Failed) {
            exitCode = kDataError;
            QCoreApplication::quit();
        }
    });
    QObject::connect(&session, &DeviceSession::protocolChosen, [](Protocol p, const QString& why) {
        err() << "magbench-cli: decoding " << protocol::name(p) << " (" << why << ")" << Qt::endl;
    });
    if (!session.start(o, &error))
        return fail(error);
    std::signal(SIGINT, quitOnSignal);
    std::signal(SIGTERM, quitOnSignal);
    if (seconds > 0.0)
        QTimer::singleShot(static_cast<int>(seconds * 1000), QCoreApplication::instance(),
                           &QCoreApplication::quit);
    QCoreApplication::exec();
    session.stop();
    const RejectCounts rejects = session.rejects();
    out() << "recorded " << session.samples().size() << " samples ("
          << (session.protocol() ? protocol::name(*session.protocol())
                                 : QStringLiteral("format not recognised"))
          << ") from " << session.bytesReceived() << " bytes to " << o.recordPath
          << "; rejected: " << (rejects.total() ? rejects.summary() : QStringLiteral("nothing"))
          << Qt::endl;
    return exitCode;
}

} // namespace cli
