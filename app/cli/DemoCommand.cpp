#include "CliSupport.h"
#include "Commands.h"

#include "calibration/CollectionSession.h"
#include "device/DeviceSession.h"
#include "io/Units.h"
#include "profile/CalibrationProfile.h"
#include "sim/VirtualDevice.h"

#include <QCoreApplication>
#include <QTimer>

#include <thread>

namespace cli {

using namespace magbench;

int runDemo(const QStringList& args)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "The main job without a window: the simulated magnetometer on a pty, a scripted operator "
        "who follows the guidance, the fit, the gates, a saved profile and a summary."));
    parser.addOptions({
        {"protocol", "The simulated device's wire format.", "P", "motioncal"},
        {"rate", "Samples per second.", "HZ", "200"},
        {"speed", "How much faster than a hand the operator turns.", "X", "2"},
        {"seconds", "Give up after this long.", "S", "120"},
        {"seed", "Seed of the sensor's errors and noise.", "S", "7"},
        {"out", "The profile to save.", "PROFILE.json", "demo-profile.json"},
    });
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    QString error;
    const auto protocol = protocol::fromName(parser.value("protocol"));
    if (!protocol)
        return fail(QStringLiteral("--protocol \"%1\" is not a wire format MagBench knows")
                        .arg(parser.value("protocol")),
                    kUsageError);
    VirtualDeviceConfig c;
    c.protocol = *protocol;
    c.motion = DeviceMotion::Guided;
    c.rateHz = numberOption(parser, "rate", 200, &error, 10, 5000).value_or(1);
    c.motionTimeScale = numberOption(parser, "speed", 2, &error, 0.1, 50).value_or(1);
    const double seconds = numberOption(parser, "seconds", 120, &error, 1, 3600).value_or(1);
    c.sensor.seed =
        static_cast<std::uint64_t>(numberOption(parser, "seed", 7, &error, 0, 9e15).value_or(0));
    if (!error.isEmpty())
        return fail(error, kUsageError);
    c.sensor.params = PaperParams::random(c.sensor.seed);
    c.sensor.noiseNt = 30.0;
    c.sensor.field = {50000.0, 60.0 * M_PI / 180.0, 0.0};

    VirtualDevice device(c);
    if (!device.isOpen())
        return fail(device.errorString());
    out() << "Simulated " << protocol::name(c.protocol) << " magnetometer on " << device.path()
          << " (errors drawn from seed " << c.sensor.seed << "; reference field 50000 nT)"
          << Qt::endl;

    CollectionOptions co;
    co.calibration.fit.fieldNt = c.sensor.field.magnitude;
    CollectionSession collection(co);
    DeviceSession session;
    SessionOptions so;
    so.serial.port = device.path();
    if (!session.start(so, &error))
        return fail(error);

    std::atomic<bool> stop{false};
    std::thread streamer([&] { device.run(stop); });
    int lastStep = -1;
    std::size_t taken = 0;
    QObject::connect(&session, &DeviceSession::protocolChosen, [](Protocol p, const QString& why) {
        out() << "Decoding " << protocol::name(p) << ": " << why << Qt::endl;
    });
    QObject::connect(&session, &DeviceSession::stateChanged, [&](LinkState s, const QString& m) {
        if (s == LinkState::Failed) {
            err() << "magbench-cli: " << m << Qt::endl;
            QCoreApplication::exit(kDataError);
        }
    });
    QObject::connect(&session, &DeviceSession::samplesAdded, [&](int) {
        for (; taken < session.samples().size(); ++taken) {
            const auto& s = session.samples()[taken];
            collection.addSample(s.t, s.sample.nt);
        }
        if (collection.stepIndex() != lastStep) {
            lastStep = collection.stepIndex();
            const auto& step = collection.step();
            out() << "Step " << lastStep + 1 << "/" << CollectionSession::steps().size() << ": "
                  << step.title << ". " << step.instruction << Qt::endl;
        }
        if (collection.refitDue()) {
            collection.refit();
            if (collection.finished())
                QCoreApplication::quit();
        }
    });
    QTimer operatorEyes; // the scripted operator looks at the hint ten times a second
    QObject::connect(&operatorEyes, &QTimer::timeout, [&] {
        if (const auto next = collection.nextDirection())
            device.setOperatorTarget(*next);
    });
    operatorEyes.start(100);
    QTimer progress;
    QObject::connect(&progress, &QTimer::timeout, [&] {
        const MotionReading m = collection.motion();
        out() << QStringLiteral("  %1 s: coverage %2 %, %3 accepted of %4, turning %5°/s, shake "
                                "%6 nT%7")
                     .arg(session.samples().empty() ? 0.0 : session.samples().back().t, 5, 'f', 1)
                     .arg(100.0 * collection.coverage(), 0, 'f', 0)
                     .arg(collection.accepted())
                     .arg(collection.received())
                     .arg(m.rateDegPerS, 0, 'f', 0)
                     .arg(m.shakeNt, 0, 'f', 1)
                     .arg(m.hint.isEmpty() ? QString() : QStringLiteral(" — ") + m.hint)
              << Qt::endl;
    });
    progress.start(1000);
    QTimer::singleShot(static_cast<int>(seconds * 1000),
                       [] { QCoreApplication::exit(kGatesFailed); });
    const int loop = QCoreApplication::exec();
    stop.store(true);
    streamer.join();
    session.stop();
    if (loop == kDataError)
        return kDataError;

    if (!collection.fit() || !collection.fit()->ok) {
        if (collection.accepted() >= 20)
            collection.refit();
        if (!collection.fit() || !collection.fit()->ok)
            return fail(
                QStringLiteral("no calibration: %1 samples accepted").arg(collection.accepted()));
    }
    const CalibrationResult& result = *collection.fit();
    out() << "\n"
          << (collection.finished() ? "Every gate passes" : "Gave up; the gates as they stand")
          << " after " << collection.accepted() << " accepted samples.\n\n";
    InputUnits nt;
    out() << calibrationSummary(device.path(), result, nt, QStringLiteral("given"));
    const CalibrationProfile profile =
        CalibrationProfile::fromCalibration(result, nt, QStringLiteral("SIM-%1").arg(c.sensor.seed),
                                            QStringLiteral("given (the simulator's field)"));
    if (!profile.save(parser.value("out"), &error))
        return fail(error);
    const PaperParams truth = c.sensor.params;
    out() << "Profile written to " << parser.value("out")
          << "\nThe simulated sensor's true errors: "
          << "kx " << truth.kx << ", ky " << truth.ky << ", kz " << truth.kz << ", offsets ("
          << truth.offset.x() << ", " << truth.offset.y() << ", " << truth.offset.z() << ") nT"
          << Qt::endl;
    return result.passed ? 0 : kGatesFailed;
}

} // namespace cli
