#include "ConnectionPanel.h"
#include "CoveragePanel.h"
#include "GatesPanel.h"
#include "LivePlot.h"
#include "MainWindow.h"
#include "PaperView.h"

#include "profile/CalibrationProfile.h"

#include <QFile>
#include <QSettings>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>

using namespace magbench;

/// The window over the simulated magnetometer, offscreen, asserting on the widgets' own state.
class TestGui : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QCoreApplication::setOrganizationName("MagBenchTest"); }

    void simulatedBenchRunsToAPassingProfile()
    {
        CollectionOptions o;
        o.calibration.fit.fieldNt = 50000.0;
        BenchController controller(o);
        MainWindow window(controller);
        window.resize(1280, 820);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));

        window.startSimulated();
        QTRY_VERIFY_WITH_TIMEOUT(window.connectionPanel()->status().contains("open"), 10000);
        QTRY_VERIFY_WITH_TIMEOUT(window.fieldPlot()->pointCount(0) > 10, 10000);
        QTRY_VERIFY_WITH_TIMEOUT(window.coveragePanel()->stepText().startsWith("Step 2"), 20000);
        QTRY_VERIFY_WITH_TIMEOUT(window.gatesPanel()->verdict().startsWith("PASS"), 90000);
        QVERIFY(window.coveragePanel()->coveragePercent() >= 70);
        QCOMPARE(window.gatesPanel()->rows(), 7);
        QVERIFY(window.fieldPlot()->pointCount(1) > 10);    // the corrected |B| is drawn
        QCOMPARE(window.residualPlot()->pointCount(0), 80); // 40 bins, drawn as steps
        QTRY_VERIFY(window.coveragePanel()->stepText().startsWith("Done"));
        // Finished means finished: the calibration stands while the device streams on.
        const int kept = controller.collection().accepted();
        const auto seen = controller.session().samples().size();
        QTRY_VERIFY_WITH_TIMEOUT(controller.session().samples().size() > seen + 100, 5000);
        QCOMPARE(controller.collection().accepted(), kept);
        QVERIFY(window.fieldPlot()->pointCount(0) <= 2 * window.fieldPlot()->columns());

        QTemporaryDir dir;
        const QString path = dir.filePath("bench.json");
        QString error;
        QVERIFY2(window.saveProfile(path, &error), qPrintable(error));
        const auto back = CalibrationProfile::load(path, &error);
        QVERIFY2(back, qPrintable(error));
        const auto& fit = controller.collection().fit()->fit;
        QVERIFY((back->correction.matrix() - fit.correction.matrix()).norm() < 1e-12);
        QVERIFY((back->correction.offset() - fit.correction.offset()).norm() < 1e-9);
        QVERIFY(back->quality.value("passed").toBool());

        // Verify: the saved profile applied to the live stream gives |B| at the reference.
        QVERIFY2(window.openProfile(path, &error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(std::isfinite(window.verificationRms()), 5000);
        QVERIFY2(window.verificationRms() < 200.0,
                 qPrintable(QString::number(window.verificationRms())));
    }

    void aBadProfileIsRefusedWithItsReason()
    {
        BenchController controller;
        MainWindow window(controller);
        QTemporaryDir dir;
        QString error;
        const QString junk = dir.filePath("junk.json");
        QFile f(junk);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"format\": \"magbench-profile\", \"version\": 7}");
        f.close();
        QVERIFY(!window.openProfile(junk, &error));
        QVERIFY2(error.contains("version 7"), qPrintable(error));
        QVERIFY(!window.openProfile(dir.filePath("none.json"), &error));
        QVERIFY(error.contains("cannot be read"));
        QVERIFY(std::isnan(window.verificationRms()));
    }

    void aDevicePulledMidCollectionIsReconnected()
    {
        CollectionOptions o;
        o.calibration.fit.fieldNt = 50000.0;
        BenchController controller(o);
        MainWindow window(controller);
        window.show();
        window.startSimulated();
        QTRY_VERIFY_WITH_TIMEOUT(controller.collection().accepted() > 40, 20000);
        const auto received = controller.session().samples().size();
        const int accepted = controller.collection().accepted();
        controller.simulatedDevice()->disconnect(); // the cable is pulled
        QTRY_VERIFY_WITH_TIMEOUT(window.connectionPanel()->status().contains("Reconnecting"),
                                 10000);
        QVERIFY(window.connectionPanel()->status().contains("kept"));
        QVERIFY(controller.session().samples().size() >= received); // nothing lost
        QVERIFY(controller.collection().accepted() >= accepted);
        // It comes back by itself and the collection carries on to the end.
        QTRY_VERIFY_WITH_TIMEOUT(window.connectionPanel()->status().contains("open"), 10000);
        QTRY_VERIFY_WITH_TIMEOUT(controller.session().samples().size() > received + 200, 10000);
        QTRY_VERIFY_WITH_TIMEOUT(window.gatesPanel()->verdict().startsWith("PASS"), 90000);
    }

    void thePaperOnScreen()
    {
        BenchController controller;
        MainWindow window(controller);
        window.show();
        auto* tabs = window.findChild<QTabWidget*>();
        QVERIFY(tabs);
        tabs->setCurrentWidget(window.paperView()); // the scenario runs when the tab first shows
        QVERIFY(window.paperView()->rows() > 20);
        bool raw = false, own = false;
        for (int r = 0; r < window.paperView()->rows(); ++r) {
            if (window.paperView()->cell(r, 0).contains("largest shake error, 1° step") &&
                window.paperView()->cell(r, 1) == "109.50" &&
                window.paperView()->cell(r, 2) == "109.5")
                raw = true;
            if (window.paperView()->cell(r, 0) == "Corrected with MagBench's own estimates")
                own = true;
        }
        QVERIFY(raw && own);
    }

    void theLastConnectionIsRemembered()
    {
        QSettings().clear();
        {
            ConnectionPanel panel;
            QSignalSpy asked(&panel, &ConnectionPanel::connectRequested);
            panel.requestConnect("/dev/ttyUSB7", 9600);
            QCOMPARE(asked.count(), 1);
            QCOMPARE(asked.at(0).at(0).value<SessionOptions>().serial.port,
                     QString("/dev/ttyUSB7"));
        }
        ConnectionPanel again;
        QCOMPARE(again.port(), QString("/dev/ttyUSB7"));
        QCOMPARE(again.baud(), 9600);
        QSettings().clear();
    }

    void noCalibrationNoProfile()
    {
        BenchController controller;
        MainWindow window(controller);
        QString error;
        QVERIFY(!window.saveProfile(QDir::temp().filePath("never.json"), &error));
        QVERIFY(error.contains("no calibration"));
    }

    void aMissingPortSaysSoInTheWindow()
    {
        BenchController controller;
        MainWindow window(controller);
        SessionOptions o;
        o.serial.port = "/dev/magbench-none";
        QString error;
        QVERIFY(controller.connectPort(o, &error));
        QTRY_VERIFY_WITH_TIMEOUT(window.connectionPanel()->status().contains("no such port"), 5000);
    }
};

QTEST_MAIN(TestGui)
#include "tst_gui.moc"
