#include "ConnectionPanel.h"
#include "CoveragePanel.h"
#include "GatesPanel.h"
#include "GuiTestSupport.h"
#include "HistoryPanel.h"
#include "LivePlot.h"
#include "MainWindow.h"
#include "PaperView.h"
#include "ResultPanel.h"
#include "StepPicture.h"

#include "profile/CalibrationProfile.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

using namespace magbench;

/// The window over the simulated magnetometer, offscreen, asserting on the widgets' own state.
class TestGui : public QObject
{
    Q_OBJECT

    QTemporaryDir m_data; ///< the user's data directory, for the history database

private Q_SLOTS:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName("MagBenchTest");
        qputenv("XDG_DATA_HOME", m_data.path().toUtf8());
        guitest::answerUnsavedQuestions(); // unsaved work put away by a test is discarded
    }

    void simulatedBenchRunsToAPassingProfile()
    {
        QSettings().setValue("bench/operator", "A. Technician");
        CollectionOptions o;
        o.calibration.fit.fieldNt = 50000.0;
        BenchController controller(o);
        MainWindow window(controller);
        window.resize(1280, 820);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));

        window.connectionPanel()->setSensorId("SN-0042");
        // The operator is remembered from the last run.
        QCOMPARE(window.connectionPanel()->operatorName(), QString("A. Technician"));
        window.startSimulated();
        // "… open" is said only until the format is found, and then the panel folds to one line:
        // either shows the link open (a slow, sanitized build may pass the first between polls).
        QTRY_VERIFY_WITH_TIMEOUT(window.connectionPanel()->status().contains("open") ||
                                     window.connectionPanel()->folded(),
                                 10000);
        QTRY_VERIFY_WITH_TIMEOUT(window.fieldPlot()->pointCount(0) > 10, 10000);
        // The picture is the step's: "Step N of 4: …" shows picture N − 1.
        QCOMPARE(window.coveragePanel()->pictureStep(),
                 window.coveragePanel()->stepText().section(' ', 1, 1).toInt() - 1);
        QTRY_VERIFY_WITH_TIMEOUT(window.coveragePanel()->stepText().startsWith("Step 2"), 20000);
        QCOMPARE(window.coveragePanel()->pictureStep(), 1); // tip the nose
        QTRY_VERIFY_WITH_TIMEOUT(window.gatesPanel()->verdict().startsWith("PASS"), 90000);
        QTRY_COMPARE_WITH_TIMEOUT(window.coveragePanel()->pictureStep(), StepPicture::kDone, 2000);
        QVERIFY(window.coveragePanel()->coveragePercent() >= 70);
        QCOMPARE(window.gatesPanel()->rows(), 8);
        QVERIFY(window.fieldPlot()->pointCount(1) > 10); // the corrected |B| is drawn
        // The paper's shake error of the default simulated bench (30 nT of noise): the
        // correction takes it down at least tenfold, and the legend says by how much.
        QTRY_VERIFY_WITH_TIMEOUT(window.shakeFigure().ratio.has_value(), 5000);
        QVERIFY2(*window.shakeFigure().ratio >= 10.0,
                 qPrintable(QString::number(*window.shakeFigure().ratio)));
        QVERIFY(window.shakePlot()->pointCount(0) > 10 && window.shakePlot()->pointCount(1) > 10);
        QVERIFY(window.shakePlot()->seriesName(1).contains("× smaller"));
        QCOMPARE(window.residualPlot()->pointCount(0), 80); // 40 bins, drawn as steps
        QTRY_VERIFY(window.coveragePanel()->stepText().startsWith("Done"));
        // The fit in full: the ladder, the parameters ± σ in natural units, the verdict.
        QVERIFY2(window.resultPanel()->headline().contains("PASS"),
                 qPrintable(window.resultPanel()->headline()));
        QCOMPARE(window.resultPanel()->ladderRows(), 8); // every model, equal and balanced
        QVERIFY(window.resultPanel()->parameterRows() >= 9);
        QVERIFY(window.resultPanel()->verdict().startsWith("identifiable: yes"));
        bool arcsec = false;
        for (int r = 0; r < window.resultPanel()->parameterRows(); ++r)
            arcsec = arcsec || window.resultPanel()->parameterText(r, 2).endsWith("″");
        QVERIFY(arcsec); // an angle's σ in arcseconds
        // Finished means finished: the calibration stands while the device streams on.
        const int kept = controller.collection().accepted();
        const auto seen = controller.session().samples().size();
        QTRY_VERIFY_WITH_TIMEOUT(controller.session().samples().size() > seen + 100, 5000);
        QCOMPARE(controller.collection().accepted(), kept);
        // Drawn at the plot's width (once redrawn: a legend that grows narrows the plot).
        QTRY_VERIFY2(window.fieldPlot()->pointCount(0) <= 2 * window.fieldPlot()->columns(),
                     qPrintable(QString("%1 points, %2 columns")
                                    .arg(window.fieldPlot()->pointCount(0))
                                    .arg(window.fieldPlot()->columns())));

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
        QCOMPARE(back->sensorId, QString("SN-0042"));
        QCOMPARE(back->operatorName, QString("A. Technician"));

        // Saved twice: both in the history, compared, and each parameter's drift plotted.
        QVERIFY2(window.saveProfile(dir.filePath("again.json"), &error), qPrintable(error));
        QVERIFY2(window.statusBar()->currentMessage().contains("in the history"),
                 qPrintable(window.statusBar()->currentMessage()));
        QVERIFY(QFile::exists(m_data.filePath("magbench/history.sqlite")));
        QCOMPARE(window.historyPanel()->calibrationRows(), 2);
        QVERIFY(window.historyPanel()->comparisonRows() >= 9);
        // In a technician's words and units: the paper's symbol and what it is, angles in
        // degrees with σ in arcseconds, a change with its unit.
        const QString name = window.historyPanel()->comparisonText(0, 0);
        QVERIFY2(name.startsWith("α — ") && !name.contains("alpha_rad"), qPrintable(name));
        const QString older = window.historyPanel()->comparisonText(0, 1);
        QVERIFY2(older.contains("°") && older.contains("″") && !older.contains("rad"),
                 qPrintable(older));
        QVERIFY(window.historyPanel()->comparisonText(0, 3).endsWith("°"));
        for (int r = 0; r < window.historyPanel()->comparisonRows(); ++r) {
            const QString row = window.historyPanel()->comparisonText(r, 0);
            if (row.startsWith("Qx") || row.startsWith("qx"))
                QVERIFY2(window.historyPanel()->comparisonText(r, 3).endsWith(" nT"),
                         qPrintable(window.historyPanel()->comparisonText(r, 3)));
        }
        window.historyPanel()->showDrift("kx");
        QCOMPARE(window.historyPanel()->driftPlot()->pointCount(0), 2);
        QCOMPARE(window.historyPanel()->driftPlot()->yTitle(), QString("kx"));
        window.historyPanel()->showDrift("alpha_rad");
        QCOMPARE(window.historyPanel()->driftPlot()->yTitle(), QString("α (°)"));
        QVERIFY(std::abs(window.historyPanel()->driftPoints().front().y()) < 90.0);

        // The certificate of what is on show, with the samples it came from.
        QVERIFY2(window.writeCertificate(dir.filePath("cert.pdf"), &error), qPrintable(error));
        QFile pdf(dir.filePath("cert.pdf"));
        QVERIFY(pdf.open(QIODevice::ReadOnly));
        QVERIFY(pdf.read(5) == "%PDF-");

        // Into the firmware: every export from the window, and the write-back to the device
        // confirmed by its echo.
        for (const QString& name : formatNames()) {
            const QString file = dir.filePath("export." + name);
            QStringList notes;
            ExportOptions options;
            if (name == "px4") { // PX4 ties a calibration to its sensor by CAL_MAGn_ID
                QVERIFY(!window.exportProfile(file, ExportFormat::Px4, &error, &notes));
                QVERIFY2(error.contains("CAL_MAGn_ID") && !QFile::exists(file), qPrintable(error));
                options.deviceId = 396825u;
            }
            QVERIFY2(window.exportProfile(file, *formatFromName(name), &error, &notes, options),
                     qPrintable(error));
            QVERIFY(QFileInfo(file).size() > 60);
        }
        QFile param(dir.filePath("export.ardupilot"));
        QVERIFY(param.open(QIODevice::ReadOnly));
        QVERIFY(param.readAll().contains("COMPASS_OFS_X,"));
        QVERIFY2(window.writeToDevice(&error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(window.lastWriteBack().has_value(), 10000);
        QVERIFY2(window.lastWriteBack()->confirmed, qPrintable(window.lastWriteBack()->message));
        QVERIFY(window.statusBar()->currentMessage().startsWith("Confirmed"));

        // Verify: the saved profile applied to the live stream gives |B| at the reference.
        QVERIFY2(window.openProfile(path, &error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(std::isfinite(window.verificationRms()), 5000);
        QVERIFY2(window.verificationRms() < 200.0,
                 qPrintable(QString::number(window.verificationRms())));
        // The same calibration for a device that sends gauss: the live samples are already nT,
        // so it verifies the same (the units say how the device's raw numbers convert).
        auto gauss = *back;
        gauss.inputUnits = "gauss";
        gauss.inputNtPerUnit = 1e5;
        const QString gaussPath = dir.filePath("gauss.json");
        QVERIFY2(gauss.save(gaussPath, &error), qPrintable(error));
        QVERIFY2(window.openProfile(gaussPath, &error), qPrintable(error));
        QTest::qWait(200);
        QVERIFY2(window.verificationRms() < 200.0,
                 qPrintable(QString::number(window.verificationRms())));
    }

    void thePlotsShowAnySpanOfTheWholeSession()
    {
        CollectionOptions o;
        o.calibration.fit.fieldNt = 50000.0;
        BenchController controller(o);
        MainWindow window(controller);
        window.resize(1280, 820);
        window.show();
        auto* span = window.findChild<QComboBox*>("plotSpan");
        QVERIFY(span);
        QCOMPARE(span->count(), 4);
        span->setCurrentIndex(0); // the last 30 s
        QCOMPARE(window.plotSpan(), 30.0);
        window.startSimulated(1000.0);
        const auto& samples = controller.session().samples();
        QTRY_VERIFY_WITH_TIMEOUT(!samples.empty() && samples.back().t - samples.front().t > 33.0,
                                 60000);
        QTest::qWait(100); // a refresh with that much
        LivePlot* field = window.fieldPlot();
        const double first = samples.front().t;
        QVERIFY2(field->xMin() > first + 2.0, qPrintable(QString::number(field->xMin())));
        QVERIFY(field->xMax() - field->xMin() <= 30.0 + 1e-9);
        QVERIFY(field->pointCount(0) <= 2 * field->columns());
        // Everything since the start: the first sample is on screen, still decimated.
        span->setCurrentIndex(3);
        QCOMPARE(window.plotSpan(), 0.0);
        QCOMPARE(field->xMin(), first);
        QVERIFY(field->xMax() - field->xMin() > 33.0);
        QVERIFY(field->pointCount(0) > 50 && field->pointCount(0) <= 2 * field->columns());
        QCOMPARE(QSettings().value("plots/span").toDouble(), 0.0);
        {
            // The next window starts with the span chosen here.
            BenchController other(o);
            MainWindow again(other);
            QCOMPARE(again.plotSpan(), 0.0);
        }
        // A new connection is a new stream: the plots start again from its first sample.
        controller.disconnectDevice();
        window.startSimulated(1000.0);
        QTRY_VERIFY_WITH_TIMEOUT(!samples.empty() && samples.back().t > 1.0, 10000);
        QTRY_VERIFY_WITH_TIMEOUT(field->xMax() < 20.0, 2000);
        QCOMPARE(field->xMin(), samples.front().t);
        span->setCurrentIndex(0);
    }

    void finishingOnRequestShowsTheGatesAsTheyStand()
    {
        CollectionOptions o;
        o.calibration.fit.fieldNt = 50000.0;
        BenchController controller(o);
        MainWindow window(controller);
        window.show();
        QAction* finish = window.finishAction();
        QVERIFY(!finish->isEnabled()); // nothing collected yet
        QVERIFY(!window.finishNow());
        QVERIFY(window.statusBar()->currentMessage().contains("Too little"));
        window.startSimulated();
        QTRY_VERIFY_WITH_TIMEOUT(controller.collection().accepted() > 60, 20000);
        QTRY_VERIFY(finish->isEnabled());
        finish->trigger();
        QCOMPARE(window.gatesPanel()->rows(), 8);
        const QString said = window.statusBar()->currentMessage();
        QVERIFY2(said.startsWith("Finished"), qPrintable(said));
        const int kept = controller.collection().accepted();
        const auto seen = controller.session().samples().size();
        QTRY_VERIFY_WITH_TIMEOUT(controller.session().samples().size() > seen + 100, 5000);
        QCOMPARE(controller.collection().accepted(), kept); // it stopped collecting
        QString error;
        QTemporaryDir dir;
        window.connectionPanel()->setSensorId("SN-ASIS");
        QVERIFY2(window.saveProfile(dir.filePath("asis.json"), &error), qPrintable(error));
    }

    void aRecordingIsCalibratedOffTheGuiThread()
    {
        BenchController controller;
        MainWindow window(controller);
        window.resize(1280, 820);
        window.show();
        const QString path = QStringLiteral(
            MAGBENCH_SOURCE_DIR "/tests/data/sunsided_set2_full_sphere_hmc5883l_gauss.csv");
        window.calibrateRecordingFile(path);
        QVERIFY(window.recordingJobRunning());
        QTRY_VERIFY_WITH_TIMEOUT(!window.recordingJobRunning(), 60000);
        QVERIFY2(window.resultPanel()->headline().startsWith("PASS — Recording"),
                 qPrintable(window.resultPanel()->headline()));
        QVERIFY(window.gatesPanel()->verdict().startsWith("PASS"));
        QVERIFY(window.fieldPlot()->pointCount(0) > 50); // raw |B| of the file
        QCOMPARE(window.coveragePanel()->stepText(), QString("A recording, calibrated"));
        QVERIFY(window.coveragePanel()->coveragePercent() >= 95);
        QVERIFY(window.fieldPlot()->pointCount(1) > 50); // and corrected
        QTemporaryDir dir;
        QString error;
        QVERIFY(!window.saveProfile(dir.filePath("file.json"), &error)); // no sensor id
        QVERIFY2(error.contains("sensor id"), qPrintable(error));
        window.connectionPanel()->setSensorId("HMC-1");
        QVERIFY2(window.saveProfile(dir.filePath("file.json"), &error), qPrintable(error));
        const auto p = CalibrationProfile::load(dir.filePath("file.json"), &error);
        QVERIFY2(p, qPrintable(error));
        QCOMPARE(p->inputUnits, QString("gauss"));
        QCOMPARE(p->recording, path);
    }

    void aBadRecordingGivesAMessageBox()
    {
        BenchController controller;
        MainWindow window(controller);
        window.show();
        QTemporaryDir dir;
        QFile f(dir.filePath("junk.csv"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("\x01\x02 not a recording\nat all,,\n");
        f.close();
        QString shown;
        QTimer closer;
        connect(&closer, &QTimer::timeout, [&] {
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
                shown = box->text();
                box->close();
            }
        });
        closer.start(50);
        window.calibrateRecordingFile(f.fileName());
        QTRY_VERIFY_WITH_TIMEOUT(!shown.isEmpty(), 20000);
        QVERIFY2(shown.contains("junk.csv"), qPrintable(shown));
        QTRY_VERIFY(!window.recordingJobRunning());
        QVERIFY(window.resultPanel()->headline().startsWith("No fit yet"));
    }

    void aLongRecordingCanBeCancelled()
    {
        // 300 000 samples: long enough to cancel while it runs, and the window keeps answering.
        QTemporaryDir dir;
        const QString path = dir.filePath("long.csv");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("t,x,y,z\n");
        for (int i = 0; i < 300000; ++i) {
            const double a = i * 0.001, b = i * 0.0007;
            f.write(QByteArray::number(i * 0.01) + ',' +
                    QByteArray::number(1000 + 51000 * std::cos(a) * std::sin(b)) + ',' +
                    QByteArray::number(-2000 + 49000 * std::sin(a) * std::sin(b)) + ',' +
                    QByteArray::number(500 + 50000 * std::cos(b)) + '\n');
        }
        f.close();
        BenchController controller;
        MainWindow window(controller);
        window.show();
        window.calibrateRecordingFile(path);
        auto* dialog = window.findChild<QProgressDialog*>();
        QVERIFY(dialog);
        int ticks = 0;
        QTimer ticker;
        connect(&ticker, &QTimer::timeout, [&] { ++ticks; });
        ticker.start(20);
        QTRY_VERIFY_WITH_TIMEOUT(dialog->value() >= 1, 30000); // the ladder has begun
        QVERIFY(ticks > 0);                                    // the event loop ran meanwhile
        auto* cancel = dialog->findChild<QPushButton*>();
        QVERIFY(cancel);
        cancel->click(); // as the technician would
        QTRY_VERIFY_WITH_TIMEOUT(!window.recordingJobRunning(), 60000);
        QCOMPARE(window.statusBar()->currentMessage(), QString("Cancelled."));
        QVERIFY(window.resultPanel()->headline().startsWith("No fit yet"));
    }

    void theWindowFollowsADarkPalette()
    {
        const QPalette light = QApplication::palette();
        const QPalette dark = guitest::darkPalette();
        QApplication::setPalette(dark);
        {
            BenchController controller;
            MainWindow window(controller);
            window.resize(1280, 820);
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            QCOMPARE(window.fieldPlot()->backgroundColor(), QColor(30, 30, 30));
            const QImage shot = window.grab().toImage();
            if (!qEnvironmentVariableIsEmpty("MAGBENCH_SHOT_DIR"))
                shot.save(qEnvironmentVariable("MAGBENCH_SHOT_DIR") + "/dark.png");
            // The plot area is dark, not Qt Charts' own white.
            const QPoint inPlot =
                window.fieldPlot()->mapTo(&window, window.fieldPlot()->rect().center());
            QVERIFY(shot.pixelColor(inPlot).lightness() < 80);
        }
        QApplication::setPalette(light);
        {
            BenchController controller;
            MainWindow window(controller);
            QVERIFY(window.fieldPlot()->backgroundColor().lightness() > 150);
        }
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

    void eachStepHasItsOwnPicture()
    {
        // Every step's picture is drawn, and no two look alike; a blank one is blank.
        StepPicture picture;
        picture.resize(picture.sizeHint());
        const QColor background = picture.palette().color(QPalette::Window);
        auto drawn = [&](int step) {
            picture.setStep(step);
            QImage image = picture.grab().toImage().convertToFormat(QImage::Format_RGB32);
            if (const QByteArray dir = qgetenv("MAGBENCH_SAVE_PICTURES"); !dir.isEmpty())
                image.save(QString("%1/step%2.png").arg(QString(dir)).arg(step));
            return image;
        };
        auto inked = [&](const QImage& image) {
            int n = 0;
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x)
                    n += image.pixelColor(x, y) != background;
            return n;
        };
        QCOMPARE(inked(drawn(StepPicture::kNone)), 0);
        std::vector<QImage> images;
        for (int step : {0, 1, 2, 3, StepPicture::kDone}) {
            images.push_back(drawn(step));
            QVERIFY2(inked(images.back()) > 300, qPrintable(QString("step %1").arg(step)));
        }
        for (std::size_t i = 0; i < images.size(); ++i)
            for (std::size_t j = i + 1; j < images.size(); ++j)
                QVERIFY2(images[i] != images[j], qPrintable(QString("%1 and %2").arg(i).arg(j)));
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
        QVERIFY(
            !window.exportProfile(QDir::temp().filePath("never.h"), ExportFormat::CHeader, &error));
        QVERIFY(error.contains("no calibration"));
        QVERIFY(!window.writeToDevice(&error));
        QVERIFY(error.contains("no calibration"));
    }

    void aMissingPortSaysSoInTheWindow()
    {
        BenchController controller;
        MainWindow window(controller);
        SessionOptions o;
        o.serial.port = "/dev/magbench-none";
        QString error;
        // Refused before anything changes, with the reason; the window says it when its own
        // Connect is refused (tst_session_work).
        QVERIFY(!controller.connectPort(o, &error));
        QVERIFY2(error.contains("/dev/magbench-none: no such port"), qPrintable(error));
        QCOMPARE(controller.source(), BenchController::Source::None);
        window.connectionPanel()->requestConnect(o.serial.port, 115200);
        QTRY_VERIFY_WITH_TIMEOUT(window.connectionPanel()->status().contains("no such port"), 5000);
    }
};

QTEST_MAIN(TestGui)
#include "tst_gui.moc"
