#include "MainWindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

#include <cstdio>

int main(int argc, char* argv[])
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("magbench"));
    QApplication::setOrganizationName(QStringLiteral("MagBench"));
    QApplication::setApplicationVersion(QStringLiteral(MAGBENCH_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("MagBench, the magnetometer calibration workstation."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOptions({
        {"simulate", "Connect to the built-in simulated magnetometer."},
        {"screenshot", "Save a picture of the window when --quit-after runs out.", "FILE.png"},
        {"quit-after", "Quit after this many seconds.", "SECONDS"},
        {"field",
         "The reference field magnitude at the bench (nT); unknown by default, and "
         "50 000 with --simulate.",
         "NT"},
        {"tab", "Show this tab of the plots first (e.g. \"Fit result\").", "TITLE"},
        {"recording", "Calibrate this recording (CSV) on start.", "FILE.csv"},
    });
    parser.process(app);

    magbench::CollectionOptions options;
    if (parser.isSet("field")) {
        bool ok = false;
        const double f = parser.value("field").toDouble(&ok);
        if (!ok || !(f > 0.0)) {
            std::fprintf(stderr, "magbench: --field needs a positive number of nT\n");
            return 2;
        }
        options.calibration.fit.fieldNt = f;
    } else if (parser.isSet("simulate")) {
        options.calibration.fit.fieldNt = 50000.0; // the simulated magnetometer's field
    }
    magbench::BenchController controller(options);
    magbench::MainWindow window(controller);
    window.resize(1280, 820);
    window.show();
    if (parser.isSet("simulate"))
        window.startSimulated();
    if (parser.isSet("tab"))
        window.showTab(parser.value("tab"));
    if (parser.isSet("recording"))
        window.calibrateRecordingFile(parser.value("recording"));
    if (parser.isSet("quit-after")) {
        const int ms = static_cast<int>(parser.value("quit-after").toDouble() * 1000);
        QTimer::singleShot(ms, &app, [&] {
            if (parser.isSet("screenshot") && !window.grab().save(parser.value("screenshot")))
                std::fprintf(stderr, "magbench: cannot write %s\n",
                             qPrintable(parser.value("screenshot")));
            QApplication::quit();
        });
    }
    return QApplication::exec();
}
