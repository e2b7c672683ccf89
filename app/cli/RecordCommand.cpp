#include "CliSupport.h"
#include "Commands.h"
#include "VehicleCli.h"

#include "device/DeviceSession.h"

#include <QCoreApplication>
#include <QElapsedTimer>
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
    Parser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "cli::record",
        "Records from a serial port: decoded samples to FILE.csv (t,x,y,z in nT, then the raw "
        "numbers) and every byte to FILE.csv.bytes, flushed as they arrive. Exit 0 with samples, "
        "1 when none were recorded (the reason is said), 2 usage."));
    parser.addOptions({
        {"port",
         QCoreApplication::translate(
             "cli::record", "The port: /dev/ttyUSB0, a pty, … (magbench-cli ports lists them)"),
         QCoreApplication::translate("cli::record", "PATH")},
        {"protocol",
         QCoreApplication::translate("cli::record",
                                     "auto, motioncal, uni, hmr2300-ascii, hmr2300-binary, "
                                     "mavlink or csv."),
         "P", "auto"},
        {"baud",
         QCoreApplication::translate(
             "cli::record",
             "Baud rate, or auto (try the usual rates until the format is recognised)."),
         "N", "115200"},
        {"seconds",
         QCoreApplication::translate(
             "cli::record", "Stop after this long, up to 2 000 000 s (default: until Ctrl-C)."),
         "S"},
        {"out", QCoreApplication::translate("cli::record", "The recording to write."), "FILE.csv"},
        replaceProfileOption(),
    });
    parser.addOptions(vehicleOptions());
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    if (!parser.isSet("port") || !parser.isSet("out"))
        return fail(QCoreApplication::translate("cli::record",
                                                "record needs --port PATH and --out FILE.csv"),
                    kUsageError);
    if (const QString why = outputRefusal(parser, "out", {}); !why.isEmpty())
        return fail(why, kUsageError);
    SessionOptions o;
    o.serial.port = parser.value("port");
    QString error;
    o.autoBaud = parser.value("baud") == QLatin1String("auto");
    if (!o.autoBaud)
        o.serial.baud =
            static_cast<qint32>(numberOption(parser, "baud", 115200, &error, 50, 1e7).value_or(0));
    const double seconds = numberOption(parser, "seconds", 0, &error, 0, 2e6).value_or(0);
    if (!error.isEmpty())
        return fail(error, kUsageError);
    if (parser.value("protocol") != "auto") {
        o.protocol = protocol::fromName(parser.value("protocol"));
        if (!o.protocol)
            return fail(QCoreApplication::translate(
                            "cli::record", "--protocol \"%1\": use auto or one of motioncal, uni, "
                                           "hmr2300-ascii, hmr2300-binary, mavlink, csv")
                            .arg(parser.value("protocol")),
                        kUsageError);
    }
    o.recordPath = parser.value("out");
    // A flight controller over MAVLink: MagBench asks it as a ground station (inert otherwise).
    const auto vehicleOptions = readVehicleOptions(parser, 0, &error);
    if (!vehicleOptions)
        return fail(error, kUsageError);
    VehicleLink::prepare(o, vehicleOptions->compass);

    DeviceSession session;
    VehicleLink vehicle(session, *vehicleOptions);
    sayVehicle(vehicle);
    QString failure; ///< why the port failed, when it did
    LinkState last = LinkState::Closed;
    QElapsedTimer silenceSaid;
    QObject::connect(&session, &DeviceSession::stateChanged, [&](LinkState s, const QString& m) {
        // A silence is said when it begins and then every ten seconds, not every second.
        const bool again = s == LinkState::NoData && last == LinkState::NoData;
        last = s;
        if (again && silenceSaid.isValid() && silenceSaid.elapsed() < 10000)
            return;
        if (s == LinkState::NoData)
            silenceSaid.start();
        QString line = m;
        if (s == LinkState::Failed && session.link().failure() == LinkFailure::NoSuchPort)
            line = QCoreApplication::translate("cli::record",
                                               "%1 (magbench-cli ports lists the ports there are)")
                       .arg(m);
        err() << "magbench-cli: " << line << Qt::endl;
        if (s == LinkState::Failed) {
            failure = line;
            QCoreApplication::quit();
        }
    });
    QObject::connect(&session, &DeviceSession::formatFoundChanged, [](const QString& summary) {
        err() << "magbench-cli: "
              << QCoreApplication::translate("cli::record", "receiving %1").arg(summary)
              << Qt::endl;
    });
    QObject::connect(&session, &DeviceSession::probing,
                     [](const QString& m) { err() << "magbench-cli: " << m << Qt::endl; });
    QString lastWarning;
    QObject::connect(&session, &DeviceSession::undecodable, [&](const QString& m) {
        if (m.section(QLatin1Char('('), 0, 0) != lastWarning.section(QLatin1Char('('), 0, 0))
            err() << "magbench-cli: " << m << Qt::endl; // said once, not every second
        lastWarning = m;
    });
    // A recording that cannot be written is stopped at once and said: never "recorded 774
    // samples" into a full disk.
    QObject::connect(&session, &DeviceSession::recordingFailed, [&](const QString& m) {
        err() << "magbench-cli: " << m << Qt::endl;
        failure = m;
        QCoreApplication::quit();
    });
    QObject::connect(&session, &DeviceSession::protocolChosen, [](Protocol p, const QString& why) {
        err() << "magbench-cli: "
              << QCoreApplication::translate("cli::record", "decoding %1 (%2)")
                     .arg(protocol::name(p), why)
              << Qt::endl;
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
    const auto samples = session.sampleCount();
    if (!session.recordingError().isEmpty()) {
        out() << QCoreApplication::translate("cli::record",
                                             "received %1 samples, but %2 could not be written: %3")
                     .arg(QString::number(samples), o.recordPath, session.recordingError())
              << Qt::endl;
        return kDataError;
    }
    if (vehicle.active())
        out() << QCoreApplication::translate("cli::record", "%1; the vehicle's compasses: %2")
                     .arg(vehicle.summary(), compassList(vehicle))
              << Qt::endl;
    const QString format =
        session.protocol() ? protocol::name(*session.protocol())
                           : QCoreApplication::translate("cli::record", "format not recognised");
    if (session.link().failure() == LinkFailure::None || samples > 0)
        out() << QCoreApplication::translate("cli::record",
                                             "recorded %1 samples (%2) from %3 bytes to %4; %5")
                     .arg(QString::number(samples), format,
                          QString::number(session.bytesReceived()), o.recordPath, rejects.summary())
              << Qt::endl;
    else
        out() << QCoreApplication::translate("cli::record",
                                             "recorded %1 samples (%2) from %3 bytes; %4")
                     .arg(QString::number(samples), format,
                          QString::number(session.bytesReceived()), rejects.summary())
              << Qt::endl;
    if (!failure.isEmpty())
        return kDataError;
    if (samples > 0)
        return 0;
    // Nothing recorded is a failure, with its reason.
    if (session.bytesReceived() == 0)
        return fail(QCoreApplication::translate(
                        "cli::record", "no sample: nothing arrived from %1. Is the device on and "
                                       "sending? Check the cable and the baud rate (--baud).")
                        .arg(o.serial.port));
    return fail(
        QCoreApplication::translate("cli::record", "no sample: %1")
            .arg(!session.undecodableMessage().isEmpty()
                     ? session.undecodableMessage()
                     : QCoreApplication::translate(
                           "cli::record", "%1 bytes arrived but none decoded. Check the baud "
                                          "rate (--baud) and the format (--protocol).")
                           .arg(session.bytesReceived())));
}

} // namespace cli
