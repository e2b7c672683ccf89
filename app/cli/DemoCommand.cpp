#include "CliSupport.h"
#include "Commands.h"

#include "calibration/BenchController.h"
#include "io/Units.h"
#include "profile/CalibrationProfile.h"

#include <QCoreApplication>
#include <QTimer>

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
    const double rate = numberOption(parser, "rate", 200, &error, 10, 5000).value_or(1);
    const double speed = numberOption(parser, "speed", 2, &error, 0.1, 50).value_or(1);
    const double seconds = numberOption(parser, "seconds", 120, &error, 1, 3600).value_or(1);
    const auto seed =
        static_cast<std::uint64_t>(numberOption(parser, "seed", 7, &error, 0, 9e15).value_or(0));
    if (!error.isEmpty())
        return fail(error, kUsageError);
    VirtualDeviceConfig c = BenchController::simulatedBench(rate, speed, seed);
    c.protocol = *protocol;

    CollectionOptions co;
    co.calibration.fit.fieldNt = c.sensor.field.magnitude;
    BenchController bench(co);
    if (!bench.connectSimulated(c, &error))
        return fail(error);
    const QString path = bench.simulatedDevice()->path();
    out() << "Simulated " << protocol::name(c.protocol) << " magnetometer on " << path
          << " (errors drawn from seed " << seed << "; reference field 50000 nT)" << Qt::endl;

    const CollectionSession& collection = bench.collection();
    QObject::connect(&bench.session(), &DeviceSession::protocolChosen,
                     [](Protocol p, const QString& why) {
                         out() << "Decoding " << protocol::name(p) << ": " << why << Qt::endl;
                     });
    QObject::connect(&bench, &BenchController::reconnecting,
                     [](const QString& m) { err() << "magbench-cli: " << m << Qt::endl; });
    QObject::connect(&bench, &BenchController::stepChanged, [&](int index) {
        const auto& step = CollectionSession::steps()[static_cast<std::size_t>(index)];
        out() << "Step " << index + 1 << "/" << CollectionSession::steps().size() << ": "
              << step.title << ". " << step.instruction << Qt::endl;
    });
    QObject::connect(&bench, &BenchController::finished, [] { QCoreApplication::quit(); });
    QTimer progress;
    QObject::connect(&progress, &QTimer::timeout, [&] {
        const MotionReading m = collection.motion();
        const auto& samples = bench.session().samples();
        out() << QStringLiteral("  %1 s: coverage %2 %, %3 accepted of %4, turning %5°/s, jitter "
                                "%6 nT%7")
                     .arg(samples.empty() ? 0.0 : samples.back().t, 5, 'f', 1)
                     .arg(100.0 * collection.coverage(), 0, 'f', 0)
                     .arg(collection.accepted())
                     .arg(collection.received())
                     .arg(m.rateDegPerS, 0, 'f', 0)
                     .arg(m.jitterNt, 0, 'f', 1)
                     .arg(m.hint.isEmpty() ? QString() : QStringLiteral(" — ") + m.hint)
              << Qt::endl;
    });
    progress.start(1000);
    QTimer::singleShot(static_cast<int>(seconds * 1000), [] { QCoreApplication::quit(); });
    QCoreApplication::exec();

    const bool passed = collection.finished();
    if (!passed && !bench.finishNow())
        return fail(
            QStringLiteral("no calibration: %1 samples accepted").arg(collection.accepted()));
    bench.disconnectDevice();
    if (!collection.fit()->ok)
        return fail(QStringLiteral("no calibration: %1").arg(collection.fit()->error));
    const CalibrationResult& result = *collection.fit();
    out() << "\n"
          << (passed ? "Every gate passes" : "Gave up; the gates as they stand") << " after "
          << collection.accepted() << " accepted samples.\n\n";
    InputUnits nt;
    out() << calibrationSummary(path, result, nt, QStringLiteral("given"));
    // The paper's shake error of the whole stream, raw and with this calibration.
    std::vector<Eigen::Vector3d> stream;
    for (const TimedSample& s : bench.session().samples())
        stream.push_back(s.sample.nt);
    out() << shakeText(shake::attitude(stream, result.fit.correction, 1.0), DisplayUnit::NanoTesla,
                       true)
          << "\n";
    const CalibrationProfile profile =
        CalibrationProfile::fromCalibration(result, nt, QStringLiteral("SIM-%1").arg(seed),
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
