// The window's responsiveness while the simulated magnetometer streams: a 10 ms timer in the GUI
// thread measures how late the event loop serves it, with the plots refreshing at 30 Hz and the
// collection, decoding and refits going on. Offscreen; prints figures. Not a test.
//
//   QT_QPA_PLATFORM=offscreen bench_gui_latency [--rate 1000] [--seconds 30] [--span 30|0]
//                                               [--report-every S]
//
// --span is how much of the stream the plots show (s; 0: everything since the start).

#include "StreamingBench.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QTimer>

#include <algorithm>
#include <cstdio>

#include <sys/resource.h>

int main(int argc, char* argv[])
{
    QApplication app(argc, argv);
    QCommandLineParser parser;
    parser.addOptions(
        {{"rate", "Samples per second.", "HZ", "1000"},
         {"seconds", "How long.", "S", "30"},
         {"span", "Seconds the plots show (0: everything).", "S", "30"},
         {"report-every", "Print a line every S seconds (0: at the end only).", "S", "0"}});
    parser.process(app);
    const double rate = parser.value("rate").toDouble();
    const double seconds = parser.value("seconds").toDouble();

    StreamingBench bench(rate, parser.value("span").toDouble());
    auto& controller = bench.controller;
    auto& window = bench.window;

    std::vector<double> lateMs, periodMs; // the whole run's, and since the last report
    QElapsedTimer clock;
    clock.start();
    qint64 expected = 10;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    QObject::connect(&probe, &QTimer::timeout, [&] {
        const qint64 now = clock.elapsed();
        const auto late = static_cast<double>(std::max<qint64>(0, now - expected));
        lateMs.push_back(late);
        periodMs.push_back(late);
        expected = now + 10;
    });
    QTimer::singleShot(1000, [&] { // after the port opened
        clock.restart();
        probe.start(10);
    });
    // Lateness p50/p99/max of the values, which it sorts.
    auto line = [](std::vector<double>& ms) {
        std::sort(ms.begin(), ms.end());
        auto pct = [&](double q) {
            return ms.empty() ? 0.0 : ms[static_cast<std::size_t>(q * (ms.size() - 1))];
        };
        return QString("p50 %1 ms, p99 %2 ms, max %3 ms")
            .arg(pct(0.5), 0, 'f', 1)
            .arg(pct(0.99), 0, 'f', 1)
            .arg(pct(1.0), 0, 'f', 1);
    };
    auto residentMb = [] {
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        return static_cast<double>(usage.ru_maxrss) / 1024.0;
    };
    QTimer report; // a line per period on long runs: is the last minute as smooth as the first?
    QObject::connect(&report, &QTimer::timeout, [&] {
        std::printf(
            "after %5.0f s: %8zu samples in the session; lateness %s; peak memory %.0f MB\n",
            clock.elapsed() / 1000.0, controller.session().sampleCount(),
            qPrintable(line(periodMs)), residentMb());
        std::fflush(stdout);
        periodMs.clear();
    });
    if (const double every = parser.value("report-every").toDouble(); every > 0.0)
        report.start(static_cast<int>(every * 1000));
    QTimer::singleShot(static_cast<int>((seconds + 1) * 1000), &app, &QApplication::quit);
    app.exec();

    std::printf("GUI event loop at %.0f samples/s for %.0f s: %zu samples received, %d kept\n",
                rate, seconds, controller.session().sampleCount(),
                controller.collection().accepted());
    std::printf("lateness of a 10 ms timer: %s\n", qPrintable(line(lateMs)));
    std::printf("plots showing %s; peak resident memory %.0f MB\n",
                window.plotSpan() > 0 ? qPrintable(QString("the last %1 s").arg(window.plotSpan()))
                                      : "everything",
                residentMb());
    return 0;
}
