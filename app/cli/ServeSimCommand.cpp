#include "CliSupport.h"
#include "Commands.h"

#include "io/RecordingCsv.h"
#include "sim/VirtualDevice.h"

#include <atomic>
#include <csignal>
#include <thread>

namespace cli {
namespace {

using namespace magbench;

std::atomic<bool> g_stop{false};

void onSignal(int)
{
    g_stop.store(true);
}

std::optional<DeviceMotion> motionFromName(const QString& n)
{
    if (n == "tumble")
        return DeviceMotion::Tumble;
    if (n == "sphere")
        return DeviceMotion::Sphere;
    if (n == "sweep")
        return DeviceMotion::Sweep;
    if (n == "shake")
        return DeviceMotion::Shake;
    if (n == "yaw")
        return DeviceMotion::Yaw;
    return std::nullopt;
}

std::optional<EchoModel> echoFromName(const QString& n)
{
    if (n == "immediate")
        return EchoModel::Immediate;
    if (n == "nxp")
        return EchoModel::Nxp;
    if (n == "adafruit")
        return EchoModel::Adafruit;
    if (n == "silent")
        return EchoModel::Silent;
    return std::nullopt;
}

std::optional<EchoFault> faultFromName(const QString& n)
{
    const std::pair<const char*, EchoFault> names[] = {
        {"none", EchoFault::None},   {"reboot", EchoFault::Reboot},
        {"stale", EchoFault::Stale}, {"split", EchoFault::Split},
        {"late", EchoFault::Late},   {"partial", EchoFault::Partial}};
    for (const auto& [name, fault] : names) {
        if (n == QLatin1String(name))
            return fault;
    }
    return std::nullopt;
}

std::optional<VehicleFault> vehicleFaultFromName(const QString& n)
{
    const std::pair<const char*, VehicleFault> names[] = {{"none", VehicleFault::None},
                                                          {"round", VehicleFault::Rounds},
                                                          {"refuse", VehicleFault::Refuses},
                                                          {"silent", VehicleFault::Silent},
                                                          {"flood", VehicleFault::Flood}};
    for (const auto& [name, fault] : names) {
        if (n == QLatin1String(name))
            return fault;
    }
    return std::nullopt;
}

std::optional<VehicleStart> vehicleStartFromName(const QString& n)
{
    if (n == "factory")
        return VehicleStart::Factory;
    if (n == "stale")
        return VehicleStart::Stale;
    return std::nullopt;
}

/// --protocol: a plain device's protocol, or a simulated flight controller.
struct ServedProtocol
{
    Protocol protocol = Protocol::MotionCal;
    std::optional<Autopilot> vehicle;
};
std::optional<ServedProtocol> servedFromName(const QString& n)
{
    if (n == "mavlink-ardupilot")
        return ServedProtocol{Protocol::Mavlink, Autopilot::ArduPilot};
    if (n == "mavlink-px4")
        return ServedProtocol{Protocol::Mavlink, Autopilot::Px4};
    if (const auto p = protocol::fromName(n))
        return ServedProtocol{*p, std::nullopt};
    return std::nullopt;
}

} // namespace

int runServeSim(const QStringList& args)
{
    Parser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "cli::serve-sim",
        "The simulated magnetometer: opens a pseudo-terminal, prints its path on the first line, "
        "and streams samples as the device's firmware would until stopped (Ctrl-C)."));
    parser.addOptions({
        {"protocol",
         QCoreApplication::translate(
             "cli::serve-sim",
             "motioncal, uni, hmr2300-ascii, hmr2300-binary, csv, mavlink (a bare SCALED_IMU "
             "stream), mavlink-ardupilot or mavlink-px4 (a simulated flight controller: "
             "parameters, two compasses, each corrected by the parameters it holds)."),
         "P", "motioncal"},
        {"rate", QCoreApplication::translate("cli::serve-sim", "Samples per second."), "HZ", "100"},
        {"trajectory",
         QCoreApplication::translate("cli::serve-sim",
                                     "tumble (a hand), sphere, sweep, shake or yaw."),
         "T", "tumble"},
        {"params",
         QCoreApplication::translate("cli::serve-sim",
                                     "Sensor errors: paper, random, or a JSON file."),
         "paper|random|FILE", "paper"},
        {"noise", QCoreApplication::translate("cli::serve-sim", "Gaussian noise per axis (nT)."),
         "NT", "20"},
        {"seed",
         QCoreApplication::translate("cli::serve-sim", "Seed of the motion, errors and noise."),
         "S", "1"},
        {"field", QCoreApplication::translate("cli::serve-sim", "Field magnitude (nT)."), "NT",
         "50000"},
        {"inclination",
         QCoreApplication::translate("cli::serve-sim", "Field inclination (degrees)."), "DEG",
         "60"},
        {"replay",
         QCoreApplication::translate("cli::serve-sim",
                                     "Stream this recording (x,y,z in nT) instead of simulating."),
         "FILE"},
        {"seconds",
         QCoreApplication::translate("cli::serve-sim",
                                     "Stop after this long (default: until stopped)."),
         "S"},
        {"samples", QCoreApplication::translate("cli::serve-sim", "Stop after this many samples."),
         "N"},
        {"garbage-every",
         QCoreApplication::translate("cli::serve-sim",
                                     "Fault: a burst of random bytes after every N-th sample."),
         "N"},
        {"lose-calibrations",
         QCoreApplication::translate("cli::serve-sim",
                                     "Fault: the first N calibration packets are lost (no echo)."),
         "N"},
        {"baud",
         QCoreApplication::translate(
             "cli::serve-sim", "The device's UART rate: a client at another rate reads garbage."),
         "BAUD"},
        {"echo",
         QCoreApplication::translate(
             "cli::serve-sim",
             "How the MotionCal firmware takes a calibration and echoes it: immediate (at once, "
             "nothing periodic), nxp (NXPMotionSense: one byte per loop pass, Cal1:/Cal2: in a "
             "cycle of about 100 passes, restarted by a write), adafruit (the Adafruit "
             "calibration sketch: the same, not restarted) or silent (stores, never echoes)."),
         "MODEL", "immediate"},
        {"loop-ms",
         QCoreApplication::translate("cli::serve-sim",
                                     "The firmware's loop pass with --echo nxp|adafruit|silent."),
         "MS", "20"},
        {"echo-phase",
         QCoreApplication::translate("cli::serve-sim",
                                     "Where in its echo cycle the firmware starts (pass 0–100)."),
         "N", "0"},
        {"fault",
         QCoreApplication::translate(
             "cli::serve-sim",
             "A firmware that echoes what it likes, for testing write-back: none, reboot (echoes "
             "the new Cal1:, then its old values: never stored), stale (new Cal1:, an old Cal1:, "
             "new Cal2:), split (stores only the Cal1 half of odd packets, only the Cal2 half of "
             "even ones), late (echoes --echo-delay-ms after storing) or partial (Cal1: only)."),
         "F", "none"},
        {"echo-delay-ms",
         QCoreApplication::translate("cli::serve-sim",
                                     "How late the echo comes with --fault late."),
         "MS", "7000"},
        {"speed",
         QCoreApplication::translate("cli::serve-sim",
                                     "How much faster than a hand the simulated operator turns."),
         "X", "1"},
        {"imu-offsets",
         QCoreApplication::translate("cli::serve-sim",
                                     "The device holds non-zero accelerometer and gyro offsets "
                                     "from an earlier calibration.")},
        {"vehicle-fault",
         QCoreApplication::translate(
             "cli::serve-sim",
             "A flight controller (--protocol mavlink-ardupilot|mavlink-px4) that misbehaves: "
             "none, round (stores and answers values rounded to 3 decimals), refuse (answers "
             "PARAM_SET with the old value and keeps it), silent (stores, never answers "
             "PARAM_SET) or flood (also sends ATTITUDE and GPS_RAW_INT at 50 Hz each)."),
         "F", "none"},
        {"vehicle-start",
         QCoreApplication::translate(
             "cli::serve-sim",
             "What the flight controller holds at start: factory (no calibration) or stale (an "
             "earlier calibration's offsets and matrix)."),
         "S", "factory"},
    });
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    const auto served = servedFromName(parser.value("protocol"));
    if (!served)
        return fail(QCoreApplication::translate(
                        "cli::serve-sim",
                        "--protocol \"%1\": use motioncal, uni, hmr2300-ascii, hmr2300-binary, "
                        "csv, mavlink, mavlink-ardupilot or mavlink-px4")
                        .arg(parser.value("protocol")),
                    kUsageError);
    const auto vehicleFault = vehicleFaultFromName(parser.value("vehicle-fault"));
    if (!vehicleFault)
        return fail(QCoreApplication::translate(
                        "cli::serve-sim",
                        "--vehicle-fault \"%1\": use none, round, refuse, silent or flood")
                        .arg(parser.value("vehicle-fault")),
                    kUsageError);
    const auto vehicleStart = vehicleStartFromName(parser.value("vehicle-start"));
    if (!vehicleStart)
        return fail(QCoreApplication::translate("cli::serve-sim",
                                                "--vehicle-start \"%1\": use factory or stale")
                        .arg(parser.value("vehicle-start")),
                    kUsageError);
    const auto motion = motionFromName(parser.value("trajectory"));
    if (!motion)
        return fail(
            QCoreApplication::translate(
                "cli::serve-sim", "--trajectory \"%1\": use tumble, sphere, sweep, shake or yaw")
                .arg(parser.value("trajectory")),
            kUsageError);
    const auto echo = echoFromName(parser.value("echo"));
    if (!echo)
        return fail(QCoreApplication::translate(
                        "cli::serve-sim", "--echo \"%1\": use immediate, nxp, adafruit or silent")
                        .arg(parser.value("echo")),
                    kUsageError);
    const auto fault = faultFromName(parser.value("fault"));
    if (!fault)
        return fail(
            QCoreApplication::translate(
                "cli::serve-sim", "--fault \"%1\": use none, reboot, stale, split, late or partial")
                .arg(parser.value("fault")),
            kUsageError);
    QString error;
    VirtualDeviceConfig c;
    c.firmware.model = *echo;
    c.firmware.fault = *fault;
    c.firmware.imuOffsets = parser.isSet("imu-offsets");
    c.firmware.echoDelayMs = static_cast<int>(
        numberOption(parser, "echo-delay-ms", 7000, &error, 0, 600000).value_or(0));
    c.firmware.passMs =
        static_cast<int>(numberOption(parser, "loop-ms", 20, &error, 1, 10000).value_or(1));
    c.firmware.startPass =
        static_cast<int>(numberOption(parser, "echo-phase", 0, &error, 0, 100).value_or(0));
    c.onCalibrationStored = [](const CalibrationPacket& p, int count) {
        err() << QCoreApplication::translate(
                     "cli::serve-sim",
                     "stored calibration packet %1: hard iron (%2, %3, %4) µT, field %5 µT; it "
                     "holds soft-iron diagonal (%6, %7, %8), accelerometer offsets (%9, %10, "
                     "%11), gyro offsets (%12, %13, %14)")
                     .arg(count)
                     .arg(p.hardIron[0])
                     .arg(p.hardIron[1])
                     .arg(p.hardIron[2])
                     .arg(p.field)
                     .arg(p.invW[0])
                     .arg(p.invW[1])
                     .arg(p.invW[2])
                     .arg(p.accelOffsets[0])
                     .arg(p.accelOffsets[1])
                     .arg(p.accelOffsets[2])
                     .arg(p.gyroOffsets[0])
                     .arg(p.gyroOffsets[1])
                     .arg(p.gyroOffsets[2])
              << Qt::endl;
    };
    c.protocol = served->protocol;
    std::atomic<int> parametersSet{0};
    if (served->vehicle) {
        VehicleConfig v;
        v.autopilot = *served->vehicle;
        v.fault = *vehicleFault;
        v.start = *vehicleStart;
        v.onParameterStored = [&parametersSet](const QByteArray& name, double value) {
            ++parametersSet;
            err() << QCoreApplication::translate("cli::serve-sim",
                                                 "the flight controller stored %1 = %2")
                         .arg(QString::fromLatin1(name))
                         .arg(value, 0, 'g', 9)
                  << Qt::endl;
        };
        c.vehicle = v;
    }
    c.motion = *motion;
    c.motionTimeScale = numberOption(parser, "speed", 1, &error, 0.1, 50).value_or(1);
    c.rateHz = numberOption(parser, "rate", 100, &error, 0.01, 100000).value_or(1);
    c.sensor.noiseNt = numberOption(parser, "noise", 20, &error, 0, 1e6).value_or(0);
    const double seed = numberOption(parser, "seed", 1, &error, 0, 9e15).value_or(0);
    c.sensor.seed = static_cast<std::uint64_t>(seed);
    c.sensor.field.magnitude = numberOption(parser, "field", 50000, &error, 1, 1e8).value_or(1);
    c.sensor.field.inclination =
        numberOption(parser, "inclination", 60, &error, -90, 90).value_or(0) * M_PI / 180.0;
    const double seconds = numberOption(parser, "seconds", 0, &error, 0, 1e7).value_or(0);
    c.maxSamples =
        static_cast<long long>(numberOption(parser, "samples", 0, &error, 0, 1e12).value_or(0));
    c.lostCalibrationPackets =
        static_cast<int>(numberOption(parser, "lose-calibrations", 0, &error, 0, 1e6).value_or(0));
    c.garbageEvery =
        static_cast<int>(numberOption(parser, "garbage-every", 0, &error, 0, 1e9).value_or(0));
    c.deviceBaud = static_cast<int>(numberOption(parser, "baud", 0, &error, 0, 1e7).value_or(0));
    if (!error.isEmpty())
        return fail(error, kUsageError);
    const auto params = loadParams(parser.value("params"), c.sensor.seed, &error);
    if (!params)
        return fail(error);
    c.sensor.params = *params;
    if (parser.isSet("replay")) {
        const auto rec =
            recordingcsv::read(parser.value("replay"), recordingcsv::Reference::Optional, &error);
        if (!rec)
            return fail(error);
        c.replay = rec->output;
    }

    VirtualDevice device(c);
    if (!device.isOpen())
        return fail(device.errorString());
    out() << device.path() << Qt::endl;
    const QString rate = streamed(c.rateHz);
    if (served->vehicle)
        err() << QCoreApplication::translate(
                     "cli::serve-sim",
                     "simulated %1 flight controller (MAVLink 2, system 1, component 1) on %2, "
                     "SCALED_IMU and SCALED_IMU2 at %3 messages/s; Ctrl-C stops it")
                     .arg(autopilot::displayName(*served->vehicle), device.path(), rate)
              << Qt::endl;
    else
        err() << QCoreApplication::translate("cli::serve-sim",
                                             "simulated %1 magnetometer on %2 at %3 samples/s; "
                                             "Ctrl-C stops it")
                     .arg(protocol::name(c.protocol), device.path(), rate)
              << Qt::endl;

    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::thread timer;
    if (seconds > 0.0) {
        timer = std::thread([seconds] {
            const auto end = std::chrono::steady_clock::now() +
                             std::chrono::milliseconds(static_cast<long long>(seconds * 1000));
            while (!g_stop.load() && std::chrono::steady_clock::now() < end)
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
            g_stop.store(true);
        });
    }
    device.run(g_stop);
    g_stop.store(true);
    if (timer.joinable())
        timer.join();
    if (served->vehicle)
        err() << QCoreApplication::translate("cli::serve-sim",
                                             "sent %1 samples; parameters stored: %2")
                     .arg(device.samplesSent())
                     .arg(parametersSet.load())
              << Qt::endl;
    else
        err() << QCoreApplication::translate("cli::serve-sim",
                                             "sent %1 samples; calibration packets stored: %2")
                     .arg(device.samplesSent())
                     .arg(device.calibrationsStored())
              << Qt::endl;
    return 0;
}

} // namespace cli
