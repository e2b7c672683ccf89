// The window's responsiveness while the simulated magnetometer streams: a 10 ms timer in the GUI
// thread measures how late the event loop serves it, with the plots refreshing at 30 Hz and the
// collection, decoding and refits going on. Offscreen; prints figures. Not a test.
//
//   QT_QPA_PLATFORM=offscreen bench_gui_latency [--rate 1000] [--seconds 30] [--span 30|0]
//
// --span is how much of the stream the plots show (s; 0: everything since the start).

#include "MainWindow.h"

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
    parser.addOptions({{"rate", "Samples per second.", "HZ", "1000"},
                       {"seconds", "How long.", "S", "30"},
                       {"span", "Seconds the plots show (0: everything).", "S", "30"}});
    parser.process(app);
    const double rate = parser.value("rate").toDouble();
    const double seconds = parser.value("seconds").toDouble();

    magbench::CollectionOptions o;
    o.calibration.fit.fieldNt = 50000.0;
    magbench::BenchController controller(o);
    magbench::MainWindow window(controller);
    window.resize(1280, 820);
    window.show();
    window.setPlotSpan(parser.value("span").toDouble());
    window.startSimulated(rate);

    std::vector<double> lateMs;
    QElapsedTimer clock;
    clock.start();
    qint64 expected = 10;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    QObject::connect(&probe, &QTimer::timeout, [&] {
        const qint64 now = clock.elapsed();
        lateMs.push_back(static_cast<double>(std::max<qint64>(0, now - expected)));
        expected = now + 10;
    });
    QTimer::singleShot(1000, [&] { // after the port opened
        clock.restart();
        probe.start(10);
    });
    QTimer::singleShot(static_cast<int>((seconds + 1) * 1000), &app, &QApplication::quit);
    app.exec();

    std::sort(lateMs.begin(), lateMs.end());
    auto pct = [&](double q) {
        return lateMs.empty() ? 0.0 : lateMs[static_cast<std::size_t>(q * (lateMs.size() - 1))];
    };
    std::printf("GUI event loop at %.0f samples/s for %.0f s: %zu samples received, %d kept\n",
                rate, seconds, controller.session().samples().size(),
                controller.collection().accepted());
    std::printf("lateness of a 10 ms timer: p50 %.1f ms, p99 %.1f ms, max %.1f ms\n", pct(0.5),
                pct(0.99), pct(1.0));
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("plots showing %s; peak resident memory %.0f MB\n",
                window.plotSpan() > 0 ? qPrintable(QString("the last %1 s").arg(window.plotSpan()))
                                      : "everything",
                static_cast<double>(usage.ru_maxrss) / 1024.0);
    return 0;
}
