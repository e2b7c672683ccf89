#include "GuiTestSupport.h"

#include "Certificate.h"
#include "ConnectionPanel.h"
#include "CoveragePanel.h"
#include "GatesPanel.h"
#include "LivePlot.h"
#include "MainWindow.h"
#include "ResultPanel.h"
#include "StepPicture.h"
#include "VerdictBanner.h"

#include "profile/CalibrationProfile.h"
#include "sim/PseudoTerminal.h"

#include <QAction>
#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDate>
#include <QDateEdit>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressDialog>
#include <QRadioButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace magbench;
using namespace guitest;

/// What is on show is one session, truthful: a new source starts afresh, a verified profile is a
/// visible overlay, the reference is the operator's, the verdict cannot be missed and no error
/// hides behind a progress dialog. Offscreen, through the real window and its dialogs.
class TestGuiSession : public QObject
{
    Q_OBJECT

    QTemporaryDir m_data; ///< the user's data directory, for the history database
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName("MagBenchTestSession");
        qputenv("XDG_DATA_HOME", m_data.path().toUtf8());
    }

    void init() { freshSettings(); }

    void verifyingIsVisibleAndCanBeLeft()
    {
        Bench b;
        b.window.connectionPanel()->setSensorId("SN-V");
        collectToPass(b);
        if (QTest::currentTestFailed())
            return;
        const QString path = m_dir.filePath("verify.json");
        QString error;
        QVERIFY2(b.window.saveProfile(path, &error), qPrintable(error));
        QCOMPARE(b.window.fieldPlot()->seriesName(1), QString("corrected (live fit)"));
        QVERIFY(b.window.verifyBanner()->isHidden());
        QVERIFY2(b.window.openProfile(path, &error), qPrintable(error));
        QVERIFY(b.window.verifyBanner()->isVisible());
        QTRY_VERIFY_WITH_TIMEOUT(std::isfinite(b.window.verificationRms()), 5000);
        QString said = b.window.verifyBanner()->text();
        QVERIFY2(said.startsWith("Verifying") && said.contains("verify.json (sensor SN-V)") &&
                     said.contains("against 50000 nT") && said.contains("PASS"),
                 qPrintable(said));
        QCOMPARE(b.window.fieldPlot()->seriesName(1), QString("corrected (profile of SN-V)"));
        // The shake legend names the same correction, then its figure.
        QTRY_VERIFY_WITH_TIMEOUT(
            b.window.shakePlot()->seriesName(1).startsWith("corrected (profile of SN-V): up to "),
            5000);
        QTest::qWait(100); // drawn
        shoot(b.window, "verify-banner.png");
        // The gates stay the live fit's; the banner says what the verified trace gives.
        QVERIFY(b.window.gatesPanel()->verdict().startsWith("PASS"));

        // A profile that is wrong for this sensor says FAIL on its banner.
        auto wrong = CalibrationProfile::load(path, &error);
        QVERIFY(wrong);
        wrong->correction =
            AffineModel(wrong->correction.matrix() * 1.1, wrong->correction.offset());
        const QString wrongPath = m_dir.filePath("wrong.json");
        QVERIFY(wrong->save(wrongPath, &error));
        QVERIFY(b.window.openProfile(wrongPath, &error));
        QTRY_VERIFY_WITH_TIMEOUT(b.window.verifyBanner()->text().contains("FAIL"), 5000);
        QCOMPARE(b.window.verifyBanner()->kind(), VerdictBanner::Kind::Fail);
        QVERIFY(b.window.verificationRms() > 3000.0);

        // Closed from its banner: back to the live fit.
        auto* close = b.window.verifyBanner()->findChild<QAbstractButton*>("bannerClose");
        QVERIFY(close);
        close->click();
        QVERIFY(!b.window.verifying());
        QVERIFY(b.window.verifyBanner()->isHidden());
        QVERIFY(std::isnan(b.window.verificationRms()));
        QTRY_COMPARE(b.window.fieldPlot()->seriesName(1), QString("corrected (live fit)"));
    }

    void verifyingWorksOverARecording()
    {
        Bench b;
        {
            // Opened before anything is connected: the banner says so at once.
            QString error;
            CalibrationProfile early;
            early.sensorId = "HMC-1";
            early.correction = AffineModel(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
            early.referenceFieldNt = 50000;
            b.window.verifyProfile(early, "early.json");
            QVERIFY(b.window.verifyBanner()->isVisible());
            QVERIFY2(b.window.verifyBanner()->text().contains("waiting for samples"),
                     qPrintable(b.window.verifyBanner()->text()));
            b.window.closeVerification();
        }
        b.window.connectionPanel()->setSensorId("HMC-1");
        calibrate(b.window, kHmc);
        const QString path = m_dir.filePath("hmc.json");
        QString error;
        QVERIFY2(b.window.saveProfile(path, &error), qPrintable(error));
        QVERIFY(b.window.openProfile(path, &error));
        QVERIFY(b.window.verifyBanner()->isVisible());
        QTRY_VERIFY_WITH_TIMEOUT(std::isfinite(b.window.verificationRms()), 10000);
        // The recording's own fit, applied to the recording: the fit's residual.
        QVERIFY2(std::abs(b.window.verificationRms() -
                          b.window.currentProfile(&error)->quality["residual_rms_nT"].toDouble()) <
                     1.0,
                 qPrintable(QString::number(b.window.verificationRms())));
        QVERIFY2(b.window.verifyBanner()->text().contains("the profile's own reference"),
                 qPrintable(b.window.verifyBanner()->text()));
        QCOMPARE(b.window.fieldPlot()->seriesName(1), QString("corrected (profile of HMC-1)"));
        b.window.closeVerification();
        QTRY_COMPARE(b.window.fieldPlot()->seriesName(1),
                     QString("corrected (the recording's fit)"));
    }

    void aNewSourceStartsANewSession()
    {
        Bench b;
        calibrate(b.window, kHmc);
        QVERIFY(b.window.verdictBanner()->text().startsWith("A recording, calibrated — PASS"));
        QCOMPARE(b.window.gatesPanel()->rows(), 8);
        QVERIFY(b.window.coveragePanel()->coveragePercent() >= 95);

        // The simulated magnetometer: nothing of the recording is left.
        b.window.startSimulated();
        QCOMPARE(b.window.origin(), MainWindow::Origin::None);
        QCOMPARE(b.window.gatesPanel()->rows(), 0);
        QVERIFY(b.window.resultPanel()->headline().startsWith("No fit yet"));
        QVERIFY(!b.window.verdictBanner()->text().contains("recording"));
        QVERIFY(b.window.coveragePanel()->stepText().startsWith("Step 1"));
        QVERIFY(b.window.coveragePanel()->coveragePercent() < 10);
        QCOMPARE(b.window.residualPlot()->pointCount(0), 0);
        // The motion meter moves: it is this session's.
        QTRY_VERIFY_WITH_TIMEOUT(b.controller.collection().accepted() > 30, 20000);
        QTRY_VERIFY(b.window.coveragePanel()->motionText().contains(
            QString("%1 of").arg(b.controller.collection().accepted())));

        // Restart with a recording on show puts it away, and its gates with it.
        calibrate(b.window, kHmc);
        QCOMPARE(b.window.gatesPanel()->rows(), 8);
        QVERIFY(b.window.restartAction()->isEnabled());
        b.window.restartAction()->trigger();
        QCOMPARE(b.window.origin(), MainWindow::Origin::None);
        QCOMPARE(b.window.gatesPanel()->rows(), 0);
        QVERIFY(b.window.verdictBanner()->text().startsWith("Step") ||
                b.window.verdictBanner()->text().startsWith("Waiting"));
        QVERIFY(b.controller.collection().accepted() < 5);

        // Restart of a live session: a new collection, from nothing.
        QTRY_VERIFY_WITH_TIMEOUT(b.controller.collection().fit().has_value(), 30000);
        QTRY_VERIFY(b.window.gatesPanel()->rows() > 0);
        b.window.restartAction()->trigger();
        QCOMPARE(b.window.gatesPanel()->rows(), 0);
        QVERIFY(!b.controller.collection().fit());
        QVERIFY(b.window.resultPanel()->headline().startsWith("No fit yet"));

        // Connecting a port: a new session too.
        QTRY_VERIFY_WITH_TIMEOUT(b.window.gatesPanel()->rows() > 0, 30000);
        PseudoTerminal pty;
        b.window.connectionPanel()->requestConnect(pty.slavePath(), 115200);
        QCOMPARE(b.window.gatesPanel()->rows(), 0);
        QCOMPARE(b.controller.collection().accepted(), 0);
        QVERIFY(b.window.verdictBanner()->text().startsWith("Waiting for samples"));
    }

    void aFitOfTheLastSessionNeverLandsInTheNext()
    {
        Bench b;
        // Restart the moment a refit has gone off to its thread: its result comes back into
        // the new session, which must not take it.
        bool restarted = false;
        int acceptedThen = -1;
        connect(&b.controller.session(), &DeviceSession::samplesAdded, this, [&] {
            if (!restarted && b.controller.refitRunning()) {
                restarted = true;
                acceptedThen = b.controller.collection().accepted();
                b.window.restart();
            }
        });
        b.window.startSimulated();
        QTRY_VERIFY_WITH_TIMEOUT(restarted, 30000);
        QVERIFY(acceptedThen >= 60);
        QTRY_VERIFY_WITH_TIMEOUT(!b.controller.refitRunning(), 10000);
        const auto& fit = b.controller.collection().fit();
        QVERIFY2(!fit || fit->fit.samples <= b.controller.collection().accepted(),
                 qPrintable(QString("a fit of %1 samples in a session of %2")
                                .arg(fit->fit.samples)
                                .arg(b.controller.collection().accepted())));
        QCOMPARE(b.window.gatesPanel()->rows(), fit ? 8 : 0);
    }

    void theReferenceIsTheOperators()
    {
        {
            // The simulator's field is its session's alone, and is called so.
            Bench b;
            b.window.startSimulated();
            QCOMPARE(b.controller.options().calibration.fit.fieldNt.value_or(0), 50000.0);
            QVERIFY2(b.window.benchLine()->text().contains("simulator's"),
                     qPrintable(b.window.benchLine()->text()));
            // A recording opened afterwards is not fitted to it: the bench has no reference.
            b.window.connectionPanel()->setSensorId("HMC-1");
            calibrate(b.window, kHmc);
            QString error;
            const auto p = b.window.currentProfile(&error);
            QVERIFY(p);
            QCOMPARE(p->referenceSource, QString("unknown (scale not absolute)"));
            QVERIFY(std::abs(p->referenceFieldNt - 50000.0) > 100.0);
            const auto text = certificateText({*p, {}, {}});
            QVERIFY(text[0].join('\n').contains("unknown (scale not absolute)"));
        }
        {
            // A value, set in the bench settings dialog (in µT), remembered, used for a recording.
            Bench b;
            guitest::DialogAnswerer answer([&](QWidget* w) {
                auto* d = qobject_cast<BenchSettingsDialog*>(w);
                QVERIFY(d);
                d->findChild<QRadioButton*>("referenceValue")->click();
                d->findChild<QComboBox*>("referenceValueUnit")->setCurrentIndex(1); // µT
                d->findChild<QDoubleSpinBox*>("referenceValueNumber")->setValue(48.5);
                QVERIFY2(d->referenceText().contains("48500.0 nT"), qPrintable(d->referenceText()));
                d->accept();
            });
            b.window.benchSettingsDialog();
            QCOMPARE(answer.answered(), 1);
            QCOMPARE(QSettings().value("bench/reference").toString(), QString("value"));
            QCOMPARE(BenchSettings::load().reference.valueNt, 48500.0);
            QVERIFY2(b.window.benchLine()->text().contains("48500 nT"),
                     qPrintable(b.window.benchLine()->text()));
            b.window.connectionPanel()->setSensorId("HMC-1");
            calibrate(b.window, kHmc);
            QString error;
            const auto p = b.window.currentProfile(&error);
            QCOMPARE(p->referenceFieldNt, 48500.0);
            QCOMPARE(p->referenceSource, QString("given by the operator (bench settings)"));
            const auto text = certificateText({*p, {}, {}});
            QVERIFY(text[0].join('\n').contains("given by the operator (bench settings)"));
        }
        {
            // The WMM at a place and date, its magnitude shown as typed; a new window keeps it.
            Bench b;
            QCOMPARE(b.window.benchSettings().reference.kind, BenchReference::Kind::Value);
            guitest::DialogAnswerer answer([&](QWidget* w) {
                auto* d = qobject_cast<BenchSettingsDialog*>(w);
                QVERIFY(d);
                d->findChild<QRadioButton*>("referenceWmm")->click();
                d->findChild<QDoubleSpinBox*>("latitude")->setValue(48.1);
                d->findChild<QDoubleSpinBox*>("longitude")->setValue(11.6);
                d->findChild<QDoubleSpinBox*>("altitude")->setValue(500);
                d->findChild<QCheckBox*>("wmmToday")->setChecked(false);
                d->findChild<QDateEdit*>("wmmDate")->setDate(QDate(2026, 6, 1));
                QVERIFY2(d->referenceText().contains("48793.1 nT"), qPrintable(d->referenceText()));
                shoot(*d, "bench-settings.png");
                d->findChild<QComboBox*>("inputUnits")->setCurrentIndex(4);  // counts…
                d->findChild<QDoubleSpinBox*>("nTPerCount")->setValue(1000); // …of 1 µT
                d->accept();
            });
            b.window.benchSettingsDialog();
            QCOMPARE(answer.answered(), 1);
            QCOMPARE(BenchSettings::load().units, QString("counts:1000"));
            b.window.connectionPanel()->setSensorId("PHONE");
            calibrate(b.window, kPhone);
            QString error;
            const auto p = b.window.currentProfile(&error);
            QVERIFY(std::abs(p->referenceFieldNt - 48793.1) < 0.1);
            QVERIFY2(p->referenceSource.startsWith("WMM2025 at 48.1,11.6,500,2026-06-01"),
                     qPrintable(p->referenceSource));
            QCOMPARE(p->inputUnits, QString("counts:1000")); // the bench's units, not a guess
        }
    }

    void theVerdictIsUnmissable()
    {
        {
            QSettings().setValue("bench/sound", true);
            Bench b;
            QCOMPARE(b.window.verdictBanner()->kind(), VerdictBanner::Kind::Neutral);
            QVERIFY(b.window.verdictBanner()->text().startsWith("Not connected"));
            b.window.startSimulated();
            QTRY_VERIFY_WITH_TIMEOUT(b.window.verdictBanner()->text().startsWith("Step 1 of 4"),
                                     10000);
            QTRY_VERIFY_WITH_TIMEOUT(b.controller.stopped(), 90000);
            QTRY_COMPARE(b.window.verdictBanner()->kind(), VerdictBanner::Kind::Pass);
            const QString said = b.window.verdictBanner()->text();
            QVERIFY2(said.startsWith("PASS — paper9, residual") || said.startsWith("PASS — "),
                     qPrintable(said));
            QVERIFY2(said.contains(" nT over "), qPrintable(said));
            QCOMPARE(b.window.chimes(), 1); // the sound, once
        }
        {
            // Finished on request: the guidance ends, the FAIL says which gates and what to do.
            Bench b;
            collectToFail(b);
            if (QTest::currentTestFailed())
                return;
            QTRY_COMPARE(b.window.verdictBanner()->kind(), VerdictBanner::Kind::Fail);
            const QString said = b.window.verdictBanner()->text();
            QVERIFY2(said.startsWith("FAIL — orientation coverage"), qPrintable(said));
            QVERIFY2(said.contains("needs ≥ 70.0 %") && said.contains("Restart"), qPrintable(said));
            QTRY_COMPARE(b.window.coveragePanel()->stepText(), QString("Finished on request"));
            QCOMPARE(b.window.coveragePanel()->pictureStep(), StepPicture::kNone);
            QVERIFY(!b.window.coveragePanel()->hasNextMove());
            QTest::qWait(500);
            QCOMPARE(b.window.coveragePanel()->stepText(), QString("Finished on request"));
            QVERIFY(b.window.gatesPanel()->verdict().startsWith("FAIL"));
            QCOMPARE(b.window.chimes(), 0); // sound is off
        }
        {
            Bench b;
            calibrate(b.window, kPhone);
            QCOMPARE(b.window.verdictBanner()->kind(), VerdictBanner::Kind::Fail);
            const QString said = b.window.verdictBanner()->text();
            QVERIFY2(said.startsWith("A recording, calibrated — FAIL — orientation coverage"),
                     qPrintable(said));
        }
    }

    void aFailedRecordingSaysSoAboveAnything()
    {
        // Identical samples, and one value of 1e300 among 2 000 good rows (the window crashed
        // on both: the progress dialog ran the end of the job under its own feet).
        auto rows = [](bool overflow) {
            QByteArray csv = "t,x,y,z\n";
            for (int i = 0; i < 2000; ++i) {
                const double a = i * 0.01;
                csv += QByteArray::number(a) + ',' +
                       (overflow ? (i == 1000 ? QByteArray("1e300")
                                              : QByteArray::number(30000 * std::cos(a)))
                                 : QByteArray("20000")) +
                       (overflow ? ',' + QByteArray::number(30000 * std::sin(a)) + ",35000\n"
                                 : QByteArray(",-15000,41000\n"));
            }
            return csv;
        };
        const QByteArray good = rows(false), huge = rows(true);
        const QString identical = m_dir.filePath("identical.csv");
        const QString overflow = m_dir.filePath("huge.csv");
        for (const auto& [path, bytes] : {std::pair(identical, good), std::pair(overflow, huge)}) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(bytes);
        }
        for (const QString& path : {QString("/nope.csv"), identical, overflow}) {
            Bench b;
            QString shown;
            bool progressVisible = true;
            guitest::DialogAnswerer answer([&](QWidget* w) {
                if (auto* box = qobject_cast<QMessageBox*>(w)) {
                    shown = box->text();
                    progressVisible = false;
                    for (auto* p : b.window.findChildren<QProgressDialog*>())
                        progressVisible = progressVisible || p->isVisible();
                    box->accept();
                }
            });
            b.window.calibrateRecordingFile(path);
            QTRY_VERIFY_WITH_TIMEOUT(!shown.isEmpty(), 30000);
            QVERIFY2(shown.contains(QFileInfo(path).fileName()), qPrintable(shown));
            QVERIFY(!progressVisible);
            QTRY_VERIFY(!b.window.recordingJobRunning());
            QCOMPARE(b.window.origin(), MainWindow::Origin::None);
        }
    }
};

QTEST_MAIN(TestGuiSession)
#include "tst_gui_session.moc"
