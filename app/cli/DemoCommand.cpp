#include "CliSupport.h"
#include "Commands.h"

#include "calibration/BenchController.h"
#include "field/ReferenceField.h"
#include "io/OutputGuard.h"
#include "io/Units.h"
#include "profile/CalibrationProfile.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QTimer>

namespace cli {

using namespace magbench;

int runDemo(const QStringList& args)
{
    Parser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "cli::demo",
        "The main job without a window: the simulated magnetometer on a pty, a scripted operator "
        "who follows the guidance, the fit, the gates, a saved profile and a summary."));
    parser.addOptions({
        {"protocol",
         QCoreApplication::translate("cli::demo", "The simulated device's wire format."), "P",
         "motioncal"},
        {"rate", QCoreApplication::translate("cli::demo", "Samples per second."), "HZ", "200"},
        {"speed",
         QCoreApplication::translate("cli::demo",
                                     "How much faster than a hand the operator turns."),
         "X", "2"},
        {"seconds", QCoreApplication::translate("cli::demo", "Give up after this long."), "S",
         "120"},
        {"seed", QCoreApplication::translate("cli::demo", "Seed of the sensor's errors and noise."),
         "S", "7"},
        {"out",
         QCoreApplication::translate("cli::demo",
                                     "The profile to save (default: demo-profile.json, or the "
                                     "next free demo-profile_2.json … when it exists)."),
         "PROFILE.json"},
        replaceProfileOption(),
        {"sessions",
         QCoreApplication::translate("cli::demo", "Keep the session's raw data (every byte and "
                                                  "sample) in a folder of its own under DIR, as "
                                                  "the window does; the profile names it."),
         "DIR"},

    });
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    QString error;
    const auto protocol = protocol::fromName(parser.value("protocol"));
    if (!protocol)
        return fail(QCoreApplication::translate(
                        "cli::demo", "--protocol \"%1\" is not a wire format MagBench knows")
                        .arg(parser.value("protocol")),
                    kUsageError);
    const double rate = numberOption(parser, "rate", 200, &error, 10, 5000).value_or(1);
    const double speed = numberOption(parser, "speed", 2, &error, 0.1, 50).value_or(1);
    const double seconds = numberOption(parser, "seconds", 120, &error, 1, 3600).value_or(1);
    const auto seed =
        static_cast<std::uint64_t>(numberOption(parser, "seed", 7, &error, 0, 9e15).value_or(0));
    if (!error.isEmpty())
        return fail(error, kUsageError);
    // The default name never replaces an earlier demo's profile; a name given is guarded.
    const QString outPath =
        parser.isSet("out") ? parser.value("out") : unusedPath(QStringLiteral("demo-profile.json"));
    if (parser.isSet("out")) {
        if (const QString why = outputRefusal(parser, "out", {}); !why.isEmpty())
            return fail(why, kUsageError);
    }
    VirtualDeviceConfig c = BenchController::simulatedBench(rate, speed, seed);
    c.protocol = *protocol;

    CollectionOptions co;
    co.calibration.fit.fieldNt = c.sensor.field.magnitude;
    BenchController bench(co);
    if (parser.isSet("sessions"))
        bench.setSessionStore(parser.value("sessions"), 0);
    if (!bench.connectSimulated(c, &error))
        return fail(error);
    const QString path = bench.simulatedDevice()->path();
    out() << QCoreApplication::translate("cli::demo", "Simulated %1 magnetometer on %2 (errors "
                                                      "drawn from seed %3; reference field 50000 "
                                                      "nT)")
                 .arg(protocol::name(c.protocol), path, QString::number(seed))
          << Qt::endl;

    const CollectionSession& collection = bench.collection();
    QObject::connect(&bench.session(), &DeviceSession::protocolChosen,
                     [](Protocol p, const QString& why) {
                         out() << QCoreApplication::translate("cli::demo", "Decoding %1: %2")
                                      .arg(protocol::name(p), why)
                               << Qt::endl;
                     });
    QObject::connect(&bench, &BenchController::reconnecting,
                     [](const QString& m) { err() << "magbench-cli: " << m << Qt::endl; });
    QObject::connect(&bench, &BenchController::stepChanged, [&](int index) {
        const auto& step = CollectionSession::steps()[static_cast<std::size_t>(index)];
        out() << QCoreApplication::translate("cli::demo", "Step %1/%2: %3. %4")
                     .arg(QString::number(index + 1),
                          QString::number(CollectionSession::steps().size()), step.title,
                          step.instruction)
              << Qt::endl;
    });
    QObject::connect(&bench, &BenchController::finished, [] { QCoreApplication::quit(); });
    QTimer progress;
    QObject::connect(&progress, &QTimer::timeout, [&] {
        const MotionReading m = collection.motion();
        const auto& samples = bench.session().samples();
        out() << "  "
              << QCoreApplication::translate(
                     "cli::demo", "%1 s: coverage %2 %, %3 accepted of %4, turning %5°/s, jitter "
                                  "%6 nT%7")
                     .arg(samples.empty() ? 0.0 : samples.back().t, 5, 'f', 1)
                     .arg(100.0 * bench.work().coverage(), 0, 'f', 0)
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
        return fail(QCoreApplication::translate("cli::demo", "no calibration: %1 samples accepted")
                        .arg(collection.accepted()));
    bench.disconnectDevice();
    if (!collection.fit()->ok)
        return fail(QCoreApplication::translate("cli::demo", "no calibration: %1")
                        .arg(collection.fit()->error));
    const CalibrationResult& result = *collection.fit();
    out() << "\n"
          << (passed ? QCoreApplication::translate("cli::demo",
                                                   "Every gate passes after %1 accepted samples.")
                     : QCoreApplication::translate("cli::demo", "Gave up; the gates as they stand "
                                                                "after %1 accepted samples."))
                 .arg(collection.accepted())
          << "\n\n";
    InputUnits nt;
    out() << calibrationSummary(
        path, result, nt,
        QCoreApplication::translate("cli::demo", "given", "the source of the reference field"));
    // The paper's shake error of the session's samples, raw and with this calibration: of its
    // flight recording up to the finish when it was kept (as the window and the certificate
    // give it), else of the stream in memory.
    const long long recorded = bench.recordedNow();
    std::vector<Eigen::Vector3d> stream;
    if (const auto kept = bench.work().samples(recorded, &error)) {
        stream = kept->output;
        out() << QCoreApplication::translate("cli::demo", "Session kept in %1")
                     .arg(QFileInfo(bench.work().recordingPath()).absolutePath())
              << "\n";
    } else {
        for (const TimedSample& s : bench.session().samples())
            stream.push_back(s.sample.nt);
    }
    error.clear();
    out() << shakeText(shake::attitude(stream, result.fit.correction, 1.0), DisplayUnit::NanoTesla,
                       true)
          << "\n";
    auto profile = bench.work().profile(QStringLiteral("SIM-%1").arg(seed), QString(),
                                        simulatorGivenReferenceSource(), &error);
    if (!profile)
        return fail(error);
    if (!bench.work().sealRecording(&*profile, recorded, &error))
        return fail(error);
    if (!profile->save(outPath, &error))
        return fail(error);
    if (!bench.noteSaved(outPath, profile->sensorId, &error))
        err() << "magbench-cli: " << error << Qt::endl;
    const PaperParams truth = c.sensor.params;
    const auto num = streamed;
    out() << QCoreApplication::translate("cli::demo", "Profile written to %1").arg(outPath) << "\n"
          << QCoreApplication::translate("cli::demo", "The simulated sensor's true errors: kx %1, "
                                                      "ky %2, kz %3, offsets (%4, %5, %6) nT")
                 .arg(num(truth.kx), num(truth.ky), num(truth.kz), num(truth.offset.x()),
                      num(truth.offset.y()), num(truth.offset.z()))
          << Qt::endl;
    return result.passed ? 0 : kGatesFailed;
}

} // namespace cli
