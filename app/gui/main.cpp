#include "ConnectionPanel.h"
#include "HelpDialog.h"
#include "MainWindow.h"
#include "io/Language.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDialog>
#include <QIcon>
#include <QRegularExpression>
#include <QSettings>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace {

void nameApplication()
{
    QCoreApplication::setApplicationName(QStringLiteral("magbench"));
    QCoreApplication::setOrganizationName(QStringLiteral("MagBench"));
    QCoreApplication::setApplicationVersion(QStringLiteral(MAGBENCH_VERSION));
}

/// Installs the language of --lang, else the one chosen in View → Language, else the system's.
/// False (after saying why) when --lang names none MagBench speaks.
bool chooseLanguage(const QCoreApplication& app)
{
    QStringList args = app.arguments();
    bool missing = false;
    const QString asked = magbench::language::takeOption(args, &missing);
    const QString lang = magbench::language::normalise(asked);
    if (missing || (!asked.isNull() && lang.isEmpty())) {
        std::fprintf(stderr, "magbench: --lang needs one of: %s\n",
                     qPrintable(magbench::language::available().join(QStringLiteral(", "))));
        return false;
    }
    const QString remembered =
        magbench::language::normalise(QSettings().value("view/language").toString());
    QString error;
    if (!magbench::language::install(magbench::language::choose(lang, remembered), &error))
        std::fprintf(stderr, "magbench: %s; English it is\n", qPrintable(error));
    return true;
}

void describe(QCommandLineParser& parser)
{
    parser.setApplicationDescription(
        QStringLiteral("MagBench, the magnetometer calibration workstation."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOptions({
        {"simulate", "Connect to the built-in simulated magnetometer."},
        {"screenshot", "Save a picture of the window when --quit-after runs out.", "FILE.png"},
        {"quit-after", "Quit after this many seconds.", "SECONDS"},
        {"field",
         "The reference field magnitude at the bench (nT) for this run; otherwise the bench "
         "settings' reference (fitted from the data unless set).",
         "NT"},
        {"size", "The window's size, e.g. 1024x640 (for screenshots and tests).", "WxH"},
        {"tab", "Show this tab of the plots first (e.g. \"Fit result\").", "TITLE"},
        {"recording", "Calibrate this recording (CSV) on start.", "FILE.csv"},
        {"sensor-id", "The sensor id of this session (as typed in the connection panel).", "ID"},
        {"lang", "The language of the window: en or zh_CN (default: as chosen in View → Language, "
                 "else the system's).",
         "LANGUAGE"},
        {"dialog",
         "Open this dialog a second before --quit-after runs out, and save it as the "
         "--screenshot: guide, gates, shortcuts, about or export.",
         "NAME"},
    });
}

/// --help and --version are answered without a display: a QApplication would abort first.
bool asksOnlyForText(int argc, char* argv[])
{
    for (int i = 1; i < argc; ++i) {
        for (const char* flag : {"-h", "--help", "-?", "--help-all", "-v", "--version"}) {
            if (std::strcmp(argv[i], flag) == 0)
                return true;
        }
    }
    return false;
}

} // namespace

int main(int argc, char* argv[])
{
    if (asksOnlyForText(argc, argv)) {
        QCoreApplication app(argc, argv);
        nameApplication();
        if (!chooseLanguage(app))
            return 2;
        QCommandLineParser parser;
        describe(parser);
        parser.process(app); // prints and exits
        return 0;
    }
    QApplication app(argc, argv);
    nameApplication();
    // The installed desktop entry and icon (packaging/): Wayland's app id, the task bar's icon.
    QGuiApplication::setDesktopFileName(QStringLiteral("org.magbench.MagBench"));
    QApplication::setWindowIcon(QIcon::fromTheme(QStringLiteral("org.magbench.MagBench")));
    if (!chooseLanguage(app))
        return 2;
    QCommandLineParser parser;
    describe(parser);
    parser.process(app);

    QSize size(1280, 820);
    if (parser.isSet("size")) {
        const auto m =
            QRegularExpression(QStringLiteral("^(\\d+)[x×](\\d+)$")).match(parser.value("size"));
        if (!m.hasMatch()) {
            std::fprintf(stderr, "magbench: --size needs WIDTHxHEIGHT, e.g. 1024x640\n");
            return 2;
        }
        size = QSize(m.captured(1).toInt(), m.captured(2).toInt());
    }
    magbench::BenchController controller;
    magbench::MainWindow window(controller);
    if (parser.isSet("field")) {
        bool ok = false;
        const double f = parser.value("field").toDouble(&ok);
        magbench::BenchSettings bench = window.benchSettings();
        bench.reference.kind = magbench::BenchReference::Kind::Value;
        bench.reference.valueNt = f;
        QString error;
        if (!ok || !(f > 0.0) || !window.setBenchSettings(bench, false, &error)) {
            std::fprintf(stderr, "magbench: --field needs a positive number of nT\n");
            return 2;
        }
    }
    if (parser.isSet("tab") && !window.showTab(parser.value("tab"))) {
        std::fprintf(stderr, "magbench: no tab \"%s\"; the tabs are: %s\n",
                     qPrintable(parser.value("tab")),
                     qPrintable(window.tabTitles().join(QStringLiteral(", "))));
        return 2;
    }
    if (parser.isSet("size") || !QSettings().contains("window/geometry"))
        window.resize(size);
    window.show();
    if (parser.isSet("simulate"))
        window.startSimulated();
    if (parser.isSet("recording"))
        window.calibrateRecordingFile(parser.value("recording"));
    if (parser.isSet("sensor-id"))
        window.connectionPanel()->setSensorId(parser.value("sensor-id"));
    const QString dialog = parser.value("dialog");
    const QStringList dialogs{"guide", "gates", "shortcuts", "about", "export"};
    if (parser.isSet("dialog") && !dialogs.contains(dialog)) {
        std::fprintf(stderr, "magbench: no dialog \"%s\"; the dialogs are: %s\n",
                     qPrintable(dialog), qPrintable(dialogs.join(QStringLiteral(", "))));
        return 2;
    }
    if (parser.isSet("quit-after")) {
        const int ms = static_cast<int>(parser.value("quit-after").toDouble() * 1000);
        if (parser.isSet("dialog")) {
            QTimer::singleShot(std::max(0, ms - 1000), &window, [&window, dialog] {
                if (dialog == QLatin1String("export")) {
                    window.exportDialog(); // modal: the quit below comes inside it
                    return;
                }
                const auto page = dialog == QLatin1String("gates") ? magbench::HelpDialog::Gates
                                  : dialog == QLatin1String("shortcuts")
                                      ? magbench::HelpDialog::Shortcuts
                                  : dialog == QLatin1String("about") ? magbench::HelpDialog::About
                                                                     : magbench::HelpDialog::Guide;
                auto* d = new magbench::HelpDialog(&window, page, &window);
                d->setAttribute(Qt::WA_DeleteOnClose);
                d->open();
            });
        }
        QTimer::singleShot(ms, &app, [&] {
            // The dialog asked for when one is open, else the window.
            QWidget* shown = &window;
            if (parser.isSet("dialog")) {
                for (QWidget* w : QApplication::topLevelWidgets()) {
                    if (qobject_cast<QDialog*>(w) && w->isVisible())
                        shown = w;
                }
            }
            if (parser.isSet("screenshot") && !shown->grab().save(parser.value("screenshot")))
                std::fprintf(stderr, "magbench: cannot write %s\n",
                             qPrintable(parser.value("screenshot")));
            QApplication::quit();
        });
    }
    return QApplication::exec();
}
