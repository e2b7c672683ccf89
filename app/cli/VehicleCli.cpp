#include "VehicleCli.h"

#include "device/ParameterWriter.h"
#include "device/VehicleWritePlan.h"
#include "export/FirmwareExport.h"
#include "profile/CalibrationProfile.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QTimer>

#include <cmath>

namespace cli {

using namespace magbench;

namespace {

constexpr int kNotConfirmed = 4;
constexpr int kRefused = 5;
constexpr int kIdentifyMs = 20000; ///< how long a vehicle may take to be known

/// Runs the event loop until `done` says so or `ms` pass.
void waitFor(const std::function<bool()>& done, int ms)
{
    QEventLoop loop;
    QTimer poll, limit;
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        if (done())
            loop.quit();
    });
    QObject::connect(&limit, &QTimer::timeout, &loop, &QEventLoop::quit);
    poll.start(20);
    limit.setSingleShot(true);
    limit.start(ms);
    if (!done())
        loop.exec();
}

} // namespace

QList<QCommandLineOption> vehicleOptions()
{
    return {
        {"compass",
         QCoreApplication::translate(
             "cli::vehicle",
             "MAVLink: the vehicle's compass, 1…3 (SCALED_IMU, SCALED_IMU2, SCALED_IMU3); default "
             "1, or the profile's."),
         "N"},
        {"gcs-system-id",
         QCoreApplication::translate(
             "cli::vehicle",
             "MAVLink: MagBench's own system id as a ground station (default 255)."),
         "N", "255"},
        {"imu-rate",
         QCoreApplication::translate(
             "cli::vehicle", "MAVLink: the IMU message rate to ask the vehicle for (default 50)."),
         "HZ", "50"},
    };
}

std::optional<VehicleLinkOptions> readVehicleOptions(const QCommandLineParser& parser,
                                                     int profileCompass, QString* error)
{
    VehicleLinkOptions v;
    v.compass = static_cast<int>(
        numberOption(parser, "compass", profileCompass > 0 ? profileCompass : 1, error, 1, 3)
            .value_or(1));
    v.systemId = static_cast<std::uint8_t>(
        numberOption(parser, "gcs-system-id", 255, error, 1, 255).value_or(255));
    v.imuRateHz =
        static_cast<int>(numberOption(parser, "imu-rate", 50, error, 1, 1000).value_or(50));
    if (!error->isEmpty())
        return std::nullopt;
    if (parser.isSet("compass") &&
        std::round(parser.value("compass").toDouble()) != parser.value("compass").toDouble()) {
        *error = QCoreApplication::translate("cli::vehicle", "--compass must be 1, 2 or 3");
        return std::nullopt;
    }
    return v;
}

QString compassList(const VehicleLink& vehicle)
{
    QStringList items;
    for (const auto& c : vehicle.compasses())
        items << (c.deviceIdKnown && c.deviceId != 0
                      ? QCoreApplication::translate("cli::vehicle",
                                                    "compass %1 (device id %2, %3 frames)")
                            .arg(c.number)
                            .arg(c.deviceId)
                            .arg(c.frames)
                      : QCoreApplication::translate("cli::vehicle", "compass %1 (%2 frames)")
                            .arg(c.number)
                            .arg(c.frames));
    return items.isEmpty() ? QCoreApplication::translate("cli::vehicle", "none heard yet")
                           : items.join(QStringLiteral(", "));
}

void sayVehicle(VehicleLink& vehicle)
{
    QObject::connect(&vehicle, &VehicleLink::identified, [&vehicle](const QString& summary) {
        err() << "magbench-cli: " << summary << Qt::endl;
        err() << "magbench-cli: " << vehicle.unitsNote() << Qt::endl;
        QTimer::singleShot(1500, &vehicle, [&vehicle] {
            err() << "magbench-cli: "
                  << QCoreApplication::translate("cli::vehicle", "the vehicle's compasses: %1")
                         .arg(compassList(vehicle))
                  << Qt::endl;
        });
    });
    QObject::connect(&vehicle, &VehicleLink::problem,
                     [](const QString& m) { err() << "magbench-cli: " << m << Qt::endl; });
    QObject::connect(&vehicle, &VehicleLink::statusText, [](int severity, const QString& text) {
        if (severity <= 4) // MAV_SEVERITY_WARNING and worse
            err() << "magbench-cli: "
                  << QCoreApplication::translate("cli::vehicle", "the vehicle says: %1").arg(text)
                  << Qt::endl;
    });
}

int writeToVehicle(const CalibrationProfile& profile, const QString& file,
                   const QCommandLineParser& parser, SessionOptions o)
{
    QString error;
    const auto v =
        readVehicleOptions(parser, profile.vehicle ? profile.vehicle->compass : 0, &error);
    if (!v)
        return fail(error, kUsageError);
    // --timeout-ms is the MotionCal echo's by default (6 s); a parameter's answer is quicker.
    const double timeoutMs =
        parser.isSet("timeout-ms")
            ? numberOption(parser, "timeout-ms", 0, &error, 50, 600000).value_or(0)
            : ParameterWriter::kDefaultTimeoutMs;
    const double verifySeconds =
        numberOption(parser, "verify-seconds", 5, &error, 0, 600).value_or(0);
    if (!error.isEmpty())
        return fail(error, kUsageError);
    o.protocol = Protocol::Mavlink;
    VehicleLink::prepare(o, v->compass);
    DeviceSession session;
    VehicleLink vehicle(session, *v);
    sayVehicle(vehicle);
    QString linkFailure;
    QObject::connect(&session, &DeviceSession::stateChanged, [&](LinkState s, const QString& m) {
        if (s == LinkState::Failed) {
            linkFailure = m;
            err() << "magbench-cli: " << m << Qt::endl;
        }
    });
    bool identified = false;
    QObject::connect(&vehicle, &VehicleLink::identified, [&] { identified = true; });
    if (!session.start(o, &error))
        return fail(error);
    waitFor([&] { return identified || !linkFailure.isEmpty(); }, kIdentifyMs);
    if (!identified || !vehicle.compass()) {
        session.stop();
        return fail(!linkFailure.isEmpty()
                        ? linkFailure
                        : QCoreApplication::translate(
                              "cli::vehicle",
                              "No ArduPilot or PX4 vehicle answered on %1 within %2 s (%3). "
                              "Nothing was sent.")
                              .arg(o.serial.port)
                              .arg(kIdentifyMs / 1000)
                              .arg(vehicle.summary()));
    }
    const VehicleCompass here = *vehicle.compass();
    const VehicleWritePlan plan =
        planVehicleWrite(profile, file, here, parser.isSet("compass-unchecked"));
    if (!plan.ok) {
        session.stop();
        return fail(plan.refusal, kRefused);
    }
    const std::vector<FirmwareParameter>& params = plan.parameters;
    for (const QString& note : plan.notes)
        out() << QCoreApplication::translate("cli::vehicle", "note: %1").arg(note) << "\n";
    out() << QCoreApplication::translate("cli::vehicle", "writing %1 parameters into %2")
                 .arg(params.size())
                 .arg(vehicle.summary())
          << Qt::endl;

    const double field = profile.referenceFieldNt;
    if (verifySeconds > 0)
        out() << QCoreApplication::translate(
                     "cli::vehicle", "the vehicle's own |B| for %1 s before (turn it meanwhile)…")
                     .arg(verifySeconds)
              << Qt::endl;
    const std::size_t beforeFrom = session.sampleCount();
    waitFor([] { return false; }, static_cast<int>(verifySeconds * 1000));
    const OwnField before = ownField(session, beforeFrom, field);

    ParameterWriter writer(vehicle);
    std::optional<ParameterWriteResult> result;
    QObject::connect(&writer, &ParameterWriter::progress,
                     [](const QString& m) { out() << m << Qt::endl; });
    QObject::connect(&writer, &ParameterWriter::finished,
                     [&](const ParameterWriteResult& w) { result = w; });
    writer.write(params, static_cast<int>(timeoutMs));
    waitFor([&] { return result.has_value(); }, 600000);
    if (!result) {
        session.stop();
        return fail(QCoreApplication::translate("cli::vehicle", "the write did not end"),
                    kNotConfirmed);
    }
    for (const VehicleParameterChange& c : result->changes) {
        const auto num = [&](double x) {
            // A REAL32 as the float that goes on the wire, which is what comes back.
            return c.type == 9 ? QString::number(double(float(x)), 'g', 9)
                               : QString::number(qint64(x));
        };
        out() << padded(c.name, 16) << "  "
              << (c.before ? num(*c.before)
                           : QCoreApplication::translate("cli::vehicle", "(not read)"))
              << " → " << num(c.sent) << "  "
              << (c.readBack ? QCoreApplication::translate("cli::vehicle", "read back %1")
                                   .arg(num(*c.readBack))
                             : QCoreApplication::translate("cli::vehicle", "no read-back"))
              << "  "
              << (c.confirmed  ? QCoreApplication::translate("cli::vehicle", "confirmed")
                  : c.restored ? QCoreApplication::translate("cli::vehicle", "put back")
                               : QCoreApplication::translate("cli::vehicle", "NOT confirmed"))
              << "\n";
    }
    out() << result->message << Qt::endl;
    if (result->confirmed && verifySeconds > 0) {
        waitFor([] { return false; }, 300); // the new calibration in what the vehicle sends
        const std::size_t afterFrom = session.sampleCount();
        waitFor([] { return false; }, static_cast<int>(verifySeconds * 1000));
        const OwnField after = ownField(session, afterFrom, field);
        out() << QCoreApplication::translate("cli::vehicle", "the vehicle's own |B| before: %1")
                     .arg(before.text())
              << "\n"
              << QCoreApplication::translate("cli::vehicle", "the vehicle's own |B| after:  %1")
                     .arg(after.text())
              << Qt::endl;
    }
    session.stop();
    if (result->refused)
        return kRefused;
    return result->confirmed ? 0 : kNotConfirmed;
}

} // namespace cli
