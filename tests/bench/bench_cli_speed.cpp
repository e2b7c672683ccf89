// How close `magbench-cli calibrate` and `apply` come to the cost of reading their input: each
// timed as a whole command (best of a few runs, the process included) against a plain strtod
// parse of the same file by a 10-line C program (strtod_floor), the reference of issue 21; then
// recordings of up to 20 000 samples of every coverage, the large-offset low-coverage ones.
//   build/bin/bench_cli_speed [--samples N] [--runs R] [--cli PATH]   (PATH: another build's
//   magbench-cli, to measure it the same way)
#include "io/RecordingCsv.h"
#include "sim/Simulator.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace magbench;

namespace {

/// Best wall time of a whole command (ms); negative when it fails unexpectedly.
double commandMs(const QString& program, const QStringList& args, int runs, int okCode = 0)
{
    double best = 1e300;
    for (int i = 0; i < runs; ++i) {
        QProcess p;
        QElapsedTimer clock;
        clock.start();
        p.start(program, args);
        p.waitForFinished(600000);
        const double ms = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
        if (p.exitStatus() != QProcess::NormalExit ||
            (p.exitCode() != okCode && p.exitCode() != 3)) {
            std::fprintf(stderr, "%s %s: exit %d\n%s\n", qPrintable(program),
                         qPrintable(args.join(' ')), p.exitCode(),
                         p.readAllStandardError().constData());
            return -1.0;
        }
        best = std::min(best, ms);
    }
    return best;
}

bool writeRecording(const QString& path, const Trajectory& t, const PaperParams& params,
                    double noise, double rateHz)
{
    SimulatorConfig c;
    c.params = params;
    c.field = {50000.0, 60.0 * M_PI / 180.0, 0.0};
    c.noiseNt = noise;
    c.rateHz = rateHz;
    Recording r = Simulator(c).run(t);
    r.reference.clear(); // t,x,y,z as a device writes it
    QString error;
    return recordingcsv::write(path, r, &error);
}

} // namespace

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    int samples = 100000, runs = 5;
    QString cli = QStringLiteral(MAGBENCH_CLI);
    for (int i = 1; i + 1 < argc; ++i) {
        if (std::strcmp(argv[i], "--cli") == 0)
            cli = QString::fromLocal8Bit(argv[i + 1]);
        if (std::strcmp(argv[i], "--samples") == 0)
            samples = std::atoi(argv[i + 1]);
        if (std::strcmp(argv[i], "--runs") == 0)
            runs = std::atoi(argv[i + 1]);
    }
    QTemporaryDir dir;
    const QString big = dir.filePath("big.csv");
    if (!writeRecording(big, trajectory::sphere(samples, 3), PaperParams::random(3), 20.0, 10.0))
        return 1;
    // The floor is a separate process too (strtod_floor, beside this program), and the three
    // commands take turns, so that the machine's load weighs on each alike; best of the runs.
    const QString floorProgram =
        QFileInfo(QCoreApplication::applicationFilePath()).dir().filePath("strtod_floor");
    const QString profile = dir.filePath("p.json");
    double floor = 1e300, calibrate = 1e300, apply = 1e300;
    for (int i = 0; i < runs; ++i) {
        floor = std::min(floor, commandMs(floorProgram, {big}, 1));
        QFile::remove(profile); // calibrate never replaces a profile, and must not be --force'd
        calibrate = std::min(
            calibrate,
            commandMs(cli, {"calibrate", big, "--field", "50000", "--out", profile, "--no-history"},
                      1));
        apply = std::min(
            apply,
            commandMs(cli, {"apply", profile, big, "--out", dir.filePath("corrected.csv")}, 1));
    }
    if (floor < 0 || calibrate < 0 || apply < 0)
        return 1;
    std::printf("%d samples, %.1f MB (t,x,y,z); best of %d runs each, the commands in turn\n",
                samples, QFileInfo(big).size() / 1e6, runs);
    std::printf("| command | time | against the strtod floor |\n|---|---:|---:|\n");
    std::printf("| strtod floor (a C program) | %.0f ms | 1 |\n", floor);
    std::printf("| calibrate --field 50000 --out | %.0f ms | %.2f× |\n", calibrate,
                calibrate / floor);
    std::printf("| apply --out | %.0f ms | %.2f× |\n", apply, apply / floor);
    // The stages of one calibrate, as --json gives them.
    {
        QProcess p;
        p.start(cli, {"calibrate", big, "--field", "50000", "--json"});
        p.waitForFinished(600000);
        const QJsonObject timing = QJsonDocument::fromJson(p.readAllStandardOutput())
                                       .object()
                                       .value("timing_ms")
                                       .toObject();
        std::printf("\nStages of one calibrate (ms; the ladder's rungs run two at a time):\n\n");
        for (auto it = timing.begin(); it != timing.end(); ++it)
            std::printf("- %s: %.1f\n", qPrintable(it.key()), it.value().toDouble());
    }

    // Recordings of up to 20 000 samples at every coverage, large offsets and a yaw-only turn
    // among them: none may take longer than 0.2 s.
    PaperParams bigOffset = PaperParams::random(5);
    bigOffset.offset = {45000.0, -30000.0, 60000.0};
    struct Case
    {
        const char* name;
        Trajectory t;
        PaperParams params;
    };
    const Eigen::Vector3d field = EarthField{50000.0, 60.0 * M_PI / 180.0, 0.0}.worldVector();
    std::vector<Case> cases;
    cases.push_back(
        {"full sphere (hand), 20 000", trajectory::tumble(20000, 50.0, 1), PaperParams::random(1)});
    for (double c : {0.05, 0.12, 0.25, 0.5})
        cases.push_back({nullptr, trajectory::partial(20000, c, 50.0, 2, field), bigOffset});
    cases.push_back(
        {"a turn about one axis, large offsets, 12 000", trajectory::yaw(12000), bigOffset});
    std::printf("\n| recording | calibrate |\n|---|---|\n");
    const double coverages[] = {0.05, 0.12, 0.25, 0.5};
    int k = 0;
    for (const Case& c : cases) {
        const QString path = dir.filePath(QStringLiteral("case%1.csv").arg(k));
        if (!writeRecording(path, c.t, c.params, 5.0, 50.0))
            return 1;
        const double ms = commandMs(cli, {"calibrate", path, "--field", "50000"}, runs);
        const QString name =
            c.name
                ? QString::fromUtf8(c.name)
                : QStringLiteral("%1 of the sphere, large offsets, 20 000").arg(coverages[k - 1]);
        std::printf("| %s | %.0f ms |\n", qPrintable(name), ms);
        ++k;
    }
    return 0;
}
