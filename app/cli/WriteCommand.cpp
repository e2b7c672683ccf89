#include "CliSupport.h"
#include "Commands.h"
#include "VehicleCli.h"

#include "device/CalibrationWriter.h"
#include "device/DeviceSession.h"
#include "export/FirmwareExport.h"
#include "profile/CalibrationProfile.h"

#include <QCoreApplication>
#include <QTimer>

namespace cli {

using namespace magbench;

namespace {
constexpr int kNotConfirmed = 4; ///< sent, but the device's echo never confirmed it
constexpr int kRefused = 5;      ///< a FAIL calibration, not sent (--force sends it)
} // namespace

int runWrite(const QStringList& args)
{
    Parser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "cli::write",
        "Writes a profile into a device running NXPMotionSense or Adafruit Sensor_Calibration "
        "firmware: the 68-byte MotionCal packet, confirmed by the firmware's Cal1:/Cal2: echo. "
        "It reads what the device echoes first: a device that holds this calibration already is "
        "not written again, and what it held otherwise is said; the accelerometer and gyro "
        "offsets it echoed are sent back unchanged (zero when it echoed none, and said so). The "
        "packet is sent once and sent again only when no matching echo came within --timeout-ms. "
        "Confirmed means the latest Cal1: and the latest Cal2: both repeat what was sent, and no "
        "line within --settle-ms after says otherwise. Exit 0 confirmed (or already held), 1 bad "
        "profile or a port that does not open, 2 usage, 4 sent (or perhaps sent) but not "
        "confirmed, also when the port is lost after sending, 5 refused: the calibration failed "
        "its quality gates (--force writes it anyway)."));
    parser.addPositionalArgument(
        "PROFILE.json", QCoreApplication::translate("cli::write", "The calibration profile."));
    parser.addOptions({
        {"port",
         QCoreApplication::translate("cli::write", "The device's port: /dev/ttyACM0, a pty, …"),
         QCoreApplication::translate("cli::write", "PATH")},
        {"baud", QCoreApplication::translate("cli::write", "Baud rate."), "N", "115200"},
        {"attempts",
         QCoreApplication::translate("cli::write", "How often to send before giving up."), "N",
         "3"},
        {"timeout-ms",
         QCoreApplication::translate(
             "cli::write",
             "How long to wait for a matching echo after each send. The default covers the "
             "slowest known firmware: the Adafruit calibration sketch reads one byte per loop "
             "pass and echoes in a cycle of its own, so a whole new echo can take 167 passes: 3.4 "
             "s at a "
             "20 ms pass, 5 s at 30 ms."),
         "MS", QString::number(CalibrationWriter::kDefaultTimeoutMs)},
        {"listen-ms",
         QCoreApplication::translate("cli::write",
                                     "How long to listen for what the device holds before "
                                     "sending (0: send at once, without asking)."),
         "MS", QString::number(CalibrationWriter::kDefaultListenMs)},
        {"settle-ms",
         QCoreApplication::translate("cli::write",
                                     "After a matching echo, how long a later line may still "
                                     "take it back (a reboot, a half stored); the next matching "
                                     "Cal1:/Cal2: pair ends it sooner. 0: confirm at once."),
         "MS", QString::number(CalibrationWriter::kDefaultSettleMs)},
        {"force", QCoreApplication::translate("cli::write",
                                              "Write a calibration whose quality gates failed.")},
        {"protocol",
         QCoreApplication::translate(
             "cli::write", "motioncal (the 68-byte packet) or mavlink (an ArduPilot or PX4 "
                           "flight controller's parameters, each confirmed by read-back). "
                           "Default: mavlink for a profile recorded from a vehicle's compass."),
         "P"},
        {"verify-seconds",
         QCoreApplication::translate("cli::write",
                                     "MAVLink: how long to watch the vehicle's own |B| before and "
                                     "after the write (0: not)."),
         "S", "5"},
        {"compass-unchecked",
         QCoreApplication::translate("cli::write",
                                     "MAVLink: write a profile that was not recorded from this "
                                     "vehicle's compass (nothing then says it is its own).")},
    });
    parser.addOptions(vehicleOptions());
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    const QStringList files = parser.positionalArguments();
    if (files.size() != 1 || !parser.isSet("port"))
        return fail(
            QCoreApplication::translate("cli::write", "write needs PROFILE.json and --port PATH"),
            kUsageError);
    QString error;
    SessionOptions o;
    o.serial.port = parser.value("port");
    o.serial.baud =
        static_cast<qint32>(numberOption(parser, "baud", 115200, &error, 50, 1e7).value_or(0));
    const int attempts =
        static_cast<int>(numberOption(parser, "attempts", 3, &error, 1, 100).value_or(0));
    const int timeoutMs = static_cast<int>(
        numberOption(parser, "timeout-ms", CalibrationWriter::kDefaultTimeoutMs, &error, 50, 600000)
            .value_or(0));
    const int listenMs = static_cast<int>(
        numberOption(parser, "listen-ms", CalibrationWriter::kDefaultListenMs, &error, 0, 600000)
            .value_or(0));
    const int settleMs = static_cast<int>(
        numberOption(parser, "settle-ms", CalibrationWriter::kDefaultSettleMs, &error, 0, 600000)
            .value_or(0));
    if (!error.isEmpty())
        return fail(error, kUsageError);

    const auto profile = CalibrationProfile::load(files[0], &error);
    if (!profile)
        return fail(error);
    // A calibration that failed its gates does not go into a device unless asked for by name.
    if (!profile->passed() && !parser.isSet("force"))
        return fail(QCoreApplication::translate(
                        "cli::write", "%1 (sensor %2) did not pass: %3. Nothing was sent; give "
                                      "--force to write it anyway.")
                        .arg(files[0],
                             profile->sensorId.isEmpty()
                                 ? QCoreApplication::translate("cli::write", "not named")
                                 : profile->sensorId,
                             profile->failedGates().join("; ")),
                    kRefused);
    if (!profile->passed())
        err() << "magbench-cli: "
              << QCoreApplication::translate(
                     "cli::write", "writing a calibration that did not pass (--force): %1")
                     .arg(profile->failedGates().join("; "))
              << Qt::endl;
    const QString protocolName = parser.value("protocol");
    if (!protocolName.isEmpty() && protocolName != QLatin1String("motioncal") &&
        protocolName != QLatin1String("mavlink"))
        return fail(
            QCoreApplication::translate("cli::write", "--protocol must be motioncal or mavlink"),
            kUsageError);
    if (protocolName == QLatin1String("mavlink") || (protocolName.isEmpty() && profile->vehicle))
        return writeToVehicle(*profile, files[0], parser, o);
    const ExportResult packetBytes = exportProfile(*profile, ExportFormat::MotionCal);
    if (!packetBytes.ok)
        return fail(QStringLiteral("%1: %2").arg(files[0], packetBytes.error));
    const auto packet = CalibrationPacket::fromBytes(packetBytes.bytes, &error);
    if (!packet)
        return fail(error);
    for (const QString& note : packetBytes.notes)
        out() << QCoreApplication::translate("cli::write", "note: %1").arg(note) << "\n";

    // The firmware streams Raw: lines and echoes Cal1:/Cal2:; both are MotionCal text.
    o.protocol = Protocol::MotionCal;
    DeviceSession session;
    CalibrationWriter writer(session);
    int exitCode = kNotConfirmed;
    bool started = false, done = false;
    QObject::connect(&session, &DeviceSession::stateChanged, [&](LinkState s, const QString& m) {
        if (done)
            return; // the writer has said how it ended (a port lost after a send: 4)
        if (s == LinkState::Failed) {
            err() << "magbench-cli: " << m << Qt::endl;
            exitCode = kDataError;
            QCoreApplication::quit();
        } else if (s == LinkState::Open && !started) {
            started = true;
            writer.write(*packet, attempts, timeoutMs, listenMs, settleMs);
        }
    });
    QObject::connect(&writer, &CalibrationWriter::progress,
                     [](const QString& m) { out() << m << Qt::endl; });
    QObject::connect(&writer, &CalibrationWriter::finished, [&](const WriteBackResult& r) {
        done = true;
        out() << r.message << Qt::endl;
        exitCode = r.confirmed ? 0 : kNotConfirmed;
        QCoreApplication::quit();
    });
    if (!session.start(o, &error))
        return fail(error);
    QCoreApplication::exec();
    session.stop();
    return exitCode;
}

} // namespace cli
