#include "GuiTestSupport.h"

#include "ConnectionPanel.h"
#include "GatesPanel.h"
#include "LivePlot.h"
#include "MainWindow.h"

#include "io/RecordingCsv.h"
#include "model/PaperParams.h"
#include "sim/Simulator.h"
#include "sim/Trajectory.h"

#include <QGuiApplication>
#include <QLineEdit>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QValidator>

using namespace magbench;
using namespace guitest;

/// The window as it opens and as it speaks of what is on show: its size on any screen (and never
/// one a command line gave), every gate in view at 1024×640, a recording that waits for nothing,
/// a sensor id that cannot turn text round. Offscreen, through the real window.
class TestGuiWindow : public QObject
{
    Q_OBJECT

    QTemporaryDir m_data; ///< the user's data directory
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName("MagBenchTestWindow");
        qputenv("XDG_DATA_HOME", m_data.path().toUtf8());
    }

    void init() { freshSettings(); }

    void theDefaultSizeFitsTheScreen()
    {
        // 1366×768 less a 40-pixel panel: the window and its title bar fit.
        const QSize laptop = MainWindow::defaultSize(QSize(1366, 728));
        QVERIFY(laptop.height() + 40 <= 728 && laptop.width() <= 1366);
        QCOMPARE(MainWindow::defaultSize(QSize(1920, 1040)), QSize(1280, 820));
        QCOMPARE(MainWindow::defaultSize(QSize(800, 600)), QSize(1024, 640)); // its minimum
        // At 1024×640, after a PASS, every gate is in view without scrolling.
        Bench b(QSize(1024, 640));
        collectToPass(b);
        if (QTest::currentTestFailed())
            return;
        QTest::qWait(200);
        auto* table = b.window.gatesPanel()->findChild<QTableWidget*>();
        QVERIFY(table && table->rowCount() >= 8);
        auto* scroll = qobject_cast<QScrollArea*>(
            b.window.gatesPanel()->parentWidget()->parentWidget()->parentWidget());
        QVERIFY(scroll);
        const QRect view = scroll->viewport()->rect();
        for (int r = 0; r < table->rowCount(); ++r) {
            const QRect cell = table->visualRect(table->model()->index(r, 1));
            const QPoint bottom = table->viewport()->mapTo(scroll->viewport(), cell.bottomLeft());
            QVERIFY2(
                view.contains(bottom) && table->viewport()->rect().contains(cell),
                qPrintable(QString("gate %1 (%2) out of view")
                               .arg(r)
                               .arg(table->item(r, 1) ? table->item(r, 1)->text() : QString())));
        }
        shoot(b.window, "pass-1024x640.png");
    }

    void aRememberedSizeFitsTheScreen()
    {
        // Issue 23, point 7: a size remembered larger than the screen (an earlier --size
        // 99999x99999) opens as the screen's default size, not as 100 000 pixels.
        {
            QWidget huge;
            huge.resize(20000, 20000);
            QSettings().setValue("window/geometry", huge.saveGeometry());
        }
        BenchController controller;
        MainWindow window(controller); // as main() makes it: the remembered geometry restored
        const QSize room = QGuiApplication::primaryScreen()->availableGeometry().size();
        const QSize limit = MainWindow::defaultSize(room).expandedTo(room);
        QVERIFY2(window.width() <= limit.width() && window.height() <= limit.height(),
                 qPrintable(QString("%1x%2").arg(window.width()).arg(window.height())));
        // A size given for one run is not remembered.
        window.setGeometryRemembered(false);
        window.show();
        window.resize(1500, 1000);
        window.close();
        QWidget probe;
        probe.restoreGeometry(QSettings().value("window/geometry").toByteArray());
        QVERIFY(probe.width() != 1500);
    }

    void aRecordingWithoutPairsWaitsForNothing()
    {
        // Issue 23, point 14: a recording on show with no pair of samples a 1° turn apart says
        // so; it never says "Connected: waiting for the first samples…" beside "Not connected".
        Bench b;
        // 400 orientations drawn at random over the sphere: a PASS, but no two samples a 1° turn
        // apart.
        const QString csv = m_dir.filePath("sphere.csv");
        SimulatorConfig config;
        config.params = PaperParams::paperTrue();
        QString error;
        QVERIFY2(
            recordingcsv::write(csv, Simulator(config).run(trajectory::sphere(400, 3)), &error),
            qPrintable(error));
        calibrate(b.window, csv);
        QTest::qWait(300);
        QVERIFY(!b.window.shakeFigure().valid());
        int sayNoPairs = 0;
        for (LivePlot* p : b.window.findChildren<LivePlot*>()) {
            QVERIFY2(!p->emptyText().contains("Connected"), qPrintable(p->emptyText()));
            sayNoPairs += p->emptyText().contains("has no pairs of samples a 1° turn apart");
        }
        QCOMPARE(sayNoPairs, 1); // the shake plot
    }

    void theSensorIdTakesNoDirectionOverride()
    {
        // Issue 23, point 11: U+202E (and the isolates) never reach a C header from the window.
        Bench b;
        auto* id = b.window.connectionPanel()->findChild<QLineEdit*>("sensorId");
        QVERIFY(id);
        for (const char16_t c : {u'\u202e', u'\u2066', u'\u2069', u'\u202a'}) {
            QString text = QStringLiteral("SN-1") + QChar(c);
            int pos = 0;
            QVERIFY(id->validator()->validate(text, pos) == QValidator::Invalid);
        }
        QString plain = QStringLiteral("SN-1 二号");
        int pos = 0;
        QVERIFY(id->validator()->validate(plain, pos) == QValidator::Acceptable);
    }
};

QTEST_MAIN(TestGuiWindow)
#include "tst_gui_window.moc"
