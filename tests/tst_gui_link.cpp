#include "DeviceTestSupport.h"
#include "GuiTestSupport.h"

#include "ConnectionPanel.h"
#include "GatesPanel.h"
#include "MainWindow.h"
#include "VerdictBanner.h"

#include "sim/PseudoTerminal.h"
#include "sim/VirtualDevice.h"

#include <QAbstractButton>
#include <QAction>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QToolButton>

#include <atomic>
#include <thread>

using namespace magbench;

namespace {

using Running = testsupport::RunningDevice;

using guitest::Bench;

/// Every gate row can be seen, or there is a scroll bar to reach it.
bool gatesReachable(const MainWindow& window)
{
    auto* table = window.gatesPanel()->findChild<QTableWidget*>();
    auto* scroll = window.findChild<QScrollArea*>();
    if (!table || !scroll)
        return false;
    if (table->verticalScrollBar()->isVisible() || scroll->verticalScrollBar()->isVisible())
        return true;
    const QRect view(scroll->viewport()->mapTo(&window, QPoint(0, 0)), scroll->viewport()->size());
    for (int r = 0; r < table->rowCount(); ++r) {
        const QRect row = table->visualRect(table->model()->index(r, 1));
        const QRect inWindow(table->viewport()->mapTo(&window, row.topLeft()), row.size());
        if (!view.contains(inWindow) || !table->viewport()->rect().contains(row))
            return false;
    }
    return true;
}

} // namespace

/// The link explains itself, and what the technician must press is in view, in the window.
class TestGuiLink : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QCoreApplication::setOrganizationName("MagBenchTestLink"); }

    void init() { guitest::freshSettings(); }

    void aWrongBaudRateIsSaidWithTheByteRate_data()
    {
        QTest::addColumn<int>("format"); // the format combo's index: 0 auto
        QTest::addColumn<QString>("says");
        QTest::newRow("format auto") << 0 << "in no format MagBench knows";
        QTest::newRow("MotionCal")
            << 1 + static_cast<int>(Protocol::MotionCal) << "none decode as MotionCal Raw:";
    }

    void aWrongBaudRateIsSaidWithTheByteRate()
    {
        QFETCH(int, format);
        QFETCH(QString, says);
        VirtualDeviceConfig c;
        c.rateHz = 200;
        c.deviceBaud = 9600;
        Running dev(c);
        Bench b(QSize(1024, 640));
        b.window.connectionPanel()->findChild<QComboBox*>("format")->setCurrentIndex(format);
        b.window.connectionPanel()->requestConnect(dev.device.path(), 115200);
        // Said within seconds (two of bytes that decode to nothing), not after kilobytes; the
        // wait allows a loaded machine.
        QTRY_VERIFY_WITH_TIMEOUT(b.window.connectionPanel()->status().contains("B/s"), 15000);
        const QString said = b.window.connectionPanel()->status();
        QVERIFY2(said.startsWith("Bytes arrive (") && said.contains("at 115 200 baud") &&
                     said.contains(says) && said.contains("check the baud rate and the format"),
                 qPrintable(said));
        QTRY_VERIFY2_WITH_TIMEOUT(
            b.window.verdictBanner()->text().startsWith("Waiting for samples — Bytes arrive"),
            qPrintable(b.window.verdictBanner()->text()), 30000);
        QVERIFY(b.controller.session().samples().empty());
        if (format > 0)
            guitest::shoot(b.window, "wrong-baud.png");
    }

    void aRecordingThatCannotBeWrittenIsSaidAndCollectionGoesOn()
    {
        // A full disk: the first failed write is said in the window at once, and the samples
        // go on being collected in memory.
        VirtualDeviceConfig c;
        c.rateHz = 100;
        Running dev(c);
        QTemporaryDir dir;
        const QString out = dir.filePath("full.csv");
        QVERIFY(QFile::link("/dev/full", out));
        Bench b;
        SessionOptions o;
        o.serial.port = dev.device.path();
        o.recordPath = out;
        QString error;
        QVERIFY2(b.controller.connectPort(o, &error), qPrintable(error));
        auto* panel = b.window.connectionPanel();
        QTRY_VERIFY_WITH_TIMEOUT(panel->warning().contains("No space left"), 15000);
        QVERIFY2(panel->warning().contains(out) && panel->warning().contains("still collected"),
                 qPrintable(panel->warning()));
        const std::size_t then = b.controller.session().sampleCount();
        QTRY_VERIFY_WITH_TIMEOUT(b.controller.session().sampleCount() > then + 20, 15000);
        QVERIFY(b.controller.collection().received() > 0);
        // It stays in view while the link goes on saying what it says, until the next session.
        QTest::qWait(1500);
        QVERIFY(panel->findChild<QLabel*>("connectionWarning")->isVisible());
        QVERIFY(panel->warning().contains("No space left"));
        guitest::shoot(b.window, "recording-failed.png");
        b.window.startSimulated();
        QTRY_VERIFY(panel->warning().isEmpty());
    }

    void autoBaudFindsTheRateAndSaysWhat()
    {
        VirtualDeviceConfig c;
        c.protocol = Protocol::Hmr2300Ascii;
        c.rateHz = 50;
        c.deviceBaud = 9600;
        Running dev(c);
        Bench b;
        b.window.connectionPanel()->requestConnect(dev.device.path(), 0); // auto
        QTRY_VERIFY_WITH_TIMEOUT(
            b.window.connectionPanel()->summary().contains("HMR2300 ASCII at 9 600 baud"), 15000);
        QTRY_VERIFY_WITH_TIMEOUT(b.controller.session().samples().size() > 10, 5000);
        QVERIFY(b.window.connectionPanel()->folded());
        QCOMPARE(b.controller.session().baud(), 9600);
    }

    void aSilenceCountsUp()
    {
        PseudoTerminal quiet; // a port where nothing ever comes
        Bench b;
        b.window.connectionPanel()->requestConnect(quiet.slavePath(), 115200);
        QTRY_VERIFY_WITH_TIMEOUT(b.window.connectionPanel()->status().contains("no data for 3"),
                                 15000);
        QTRY_VERIFY_WITH_TIMEOUT(b.window.connectionPanel()->status().contains("no data for 5"),
                                 15000);
        QVERIFY(b.window.connectionPanel()->folded()); // open, only silent
    }

    void aMissingPortIsSaidAndNotWaitedFor()
    {
        Bench b;
        b.window.connectionPanel()->requestConnect("/dev/magbench-none", 115200);
        QTRY_VERIFY_WITH_TIMEOUT(b.window.connectionPanel()->status().contains("no such port"),
                                 5000);
        QVERIFY(b.window.connectionPanel()->status().contains("Pick a port from the list"));
        QTest::qWait(2500);
        QVERIFY(!b.controller.reconnectingNow());
        QVERIFY(!b.window.connectionPanel()->status().contains("Reconnecting"));
        QVERIFY(!b.window.connectionPanel()->folded()); // the form is there to try another
    }

    void aLostPortIsWaitedForVisiblyAndCanBeCancelled()
    {
        auto dev = std::make_unique<Running>(VirtualDeviceConfig{});
        Bench b;
        const QString path = dev->device.path();
        b.window.connectionPanel()->requestConnect(path, 115200);
        QTRY_VERIFY_WITH_TIMEOUT(b.controller.session().samples().size() > 50, 10000);
        dev.reset(); // the cable is pulled, and stays out
        QTRY_VERIFY_WITH_TIMEOUT(b.window.connectionPanel()->status().contains("attempt 2"), 10000);
        const QString said = b.window.connectionPanel()->status();
        QVERIFY2(said.contains("Reconnecting to " + path) && said.contains("kept") &&
                     said.contains("Disconnect to stop waiting"),
                 qPrintable(said));
        QVERIFY(b.controller.reconnectingNow());
        QVERIFY(b.window.connectionPanel()->folded());
        auto* disconnect = b.window.connectionPanel()->findChild<QAbstractButton*>("disconnect");
        QVERIFY(disconnect && disconnect->isVisible());
        disconnect->click();
        QVERIFY(!b.controller.reconnectingNow());
        QTest::qWait(1500);
        QVERIFY(!b.window.connectionPanel()->status().contains("attempt 3"));
        QVERIFY(!b.window.connectionPanel()->folded());
    }

    void theUnitsOfATextStreamAreGuessed()
    {
        PseudoTerminal pty; // a sensor printing µT as text
        Bench b;
        QVERIFY(b.window.benchSettings().units == "auto");
        b.window.connectionPanel()->requestConnect(pty.slavePath(), 115200);
        QTRY_COMPARE_WITH_TIMEOUT(b.controller.session().link().state(), LinkState::Open, 5000);
        QByteArray lines;
        for (int i = 0; i < 40; ++i)
            lines += QByteArray::number(20.0 + 0.01 * i) + ",-15.5," +
                     QByteArray::number(41 - 0.02 * i) + "\n";
        QVERIFY(pty.writeAll(lines));
        QTRY_VERIFY_WITH_TIMEOUT(b.controller.session().samples().size() >= 30, 5000);
        const auto& s = b.controller.session().samples()[5].sample;
        QVERIFY2(std::abs(s.nt.x() - s.raw.x() * 1000.0) < 1e-6,
                 qPrintable(QString::number(s.nt.x())));
        QTRY_VERIFY(b.window.connectionPanel()->summary().contains("uT (guessed)"));
    }

    void theActionsAreInViewAtEverySize()
    {
        Bench b(QSize(1024, 640));
        QVERIFY(QTest::qWaitForWindowExposed(&b.window));
        QCOMPARE(b.window.size(), QSize(1024, 640));
        auto* bar = b.window.findChild<QToolBar*>("actionBar");
        QVERIFY(bar && bar->isVisible());
        auto inView = [&](QAction* a) {
            QWidget* w = bar->widgetForAction(a);
            return w && w->isVisible() &&
                   b.window.rect().contains(QRect(w->mapTo(&b.window, QPoint(0, 0)), w->size()));
        };
        const QList<QAction*> actions{b.window.saveAction(), b.window.certificateAction(),
                                      b.window.writeAction(), b.window.finishAction(),
                                      b.window.restartAction()};
        for (QAction* a : actions) {
            QVERIFY2(inView(a), qPrintable(a->text()));
            QVERIFY2(!a->isEnabled(), qPrintable(a->text())); // nothing to act on yet
        }
        QVERIFY(!b.window.connectionPanel()->folded());
        b.window.startSimulated();
        QTRY_VERIFY(b.window.connectionPanel()->folded()); // one line once connected
        QTRY_VERIFY(b.window.restartAction()->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(b.window.finishAction()->isEnabled(), 20000); // 20 samples kept
        QVERIFY(!b.window.saveAction()->isEnabled() || b.controller.collection().fit());
        QTRY_VERIFY_WITH_TIMEOUT(b.controller.stopped(), 90000);
        QTRY_VERIFY(b.window.saveAction()->isEnabled());
        QVERIFY(b.window.certificateAction()->isEnabled());
        QVERIFY(b.window.writeAction()->isEnabled());   // it speaks MotionCal
        QVERIFY(!b.window.finishAction()->isEnabled()); // finished
        QCOMPARE(b.window.verdictBanner()->kind(), VerdictBanner::Kind::Pass);
        QCOMPARE(b.window.gatesPanel()->rows(), 8);
        QVERIFY(gatesReachable(b.window));
        for (QAction* a : actions)
            QVERIFY2(inView(a), qPrintable(a->text()));
        guitest::shoot(b.window, "pass-1024x640.png");
        b.controller.disconnectDevice();
        QTRY_VERIFY(!b.window.connectionPanel()->folded());
        QTRY_VERIFY(!b.window.writeAction()->isEnabled()); // no device
        QVERIFY(b.window.saveAction()->isEnabled());       // the calibration is still on show
    }
};

QTEST_MAIN(TestGuiLink)
#include "tst_gui_link.moc"
