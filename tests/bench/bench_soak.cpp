// A bench left streaming: the real window (offscreen), its controller, collection and plots, fed
// by the simulated magnetometer over its pty faster than real time. Prints the resident memory at
// every simulated hour of a 1 000 samples/s stream (simulated time = samples / 1 000), so that a
// day of streaming is measured in minutes. Not a test.
//
//   QT_QPA_PLATFORM=offscreen bench_soak [--hours 24] [--rate 60000] [--span 30|0]
//
// --rate is what the simulator sends per second of wall time; --span what the plots show.

#include "StreamingBench.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFile>
#include <QTimer>

#include <cstdio>

namespace {

double residentMb()
{
    QFile f("/proc/self/status");
    if (!f.open(QIODevice::ReadOnly))
        return 0.0;
    for (const QByteArray& line : f.readAll().split('\n')) {
        if (line.startsWith("VmRSS:"))
            return line.mid(6).trimmed().split(' ').value(0).toDouble() / 1024.0;
    }
    return 0.0;
}

} // namespace

int main(int argc, char* argv[])
{
    QApplication app(argc, argv);
    QCommandLineParser parser;
    parser.addOptions({{"hours", "Simulated hours at 1 000 samples/s.", "H", "24"},
                       {"rate", "Samples per second of wall time.", "HZ", "60000"},
                       {"span", "Seconds the plots show (0: everything).", "S", "30"}});
    parser.process(app);
    const double hours = parser.value("hours").toDouble();
    const double rate = parser.value("rate").toDouble();
    constexpr double kSimulatedRate = 1000.0;

    StreamingBench bench(rate, parser.value("span").toDouble());
    auto& controller = bench.controller;

    std::printf("simulated h  samples      resident MB  wall s\n");
    QElapsedTimer wall;
    wall.start();
    int reported = -1;
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, [&] {
        const double simulatedHours =
            static_cast<double>(controller.session().sampleCount()) / kSimulatedRate / 3600.0;
        const int hour = static_cast<int>(simulatedHours);
        if (hour > reported && (hour == 0 || hour >= 1)) {
            reported = hour;
            std::printf("%11d  %11zu  %11.0f  %6.0f\n", hour, controller.session().sampleCount(),
                        residentMb(), wall.elapsed() / 1000.0);
            std::fflush(stdout);
        }
        if (simulatedHours >= hours)
            app.quit();
    });
    poll.start(200);
    app.exec();
    std::printf("%zu samples (%.1f simulated hours at 1 000/s) in %.0f s of wall time; %d kept by "
                "the collection; resident %.0f MB\n",
                controller.session().sampleCount(),
                controller.session().sampleCount() / kSimulatedRate / 3600.0,
                wall.elapsed() / 1000.0, controller.collection().accepted(), residentMb());
    return 0;
}
