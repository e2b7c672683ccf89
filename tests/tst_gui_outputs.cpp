#include "GuiTestSupport.h"

#include "Certificate.h"
#include "ConnectionPanel.h"
#include "CoveragePanel.h"
#include "ExportDialog.h"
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

/// What leaves the window, guarded: nothing is written into a device, saved, exported or
/// certified without being asked about when it is unusual (a FAIL, a recording's or another
/// sensor's calibration, no sensor id). Offscreen, through the real window, its actions and its
/// dialogs (answered here).
class TestGuiOutputs : public QObject
{
    Q_OBJECT

    QTemporaryDir m_data; ///< the user's data directory, for the history database
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName("MagBenchTestOutputs");
        qputenv("XDG_DATA_HOME", m_data.path().toUtf8());
    }

    void init() { freshSettings(); }

    void writeIsGuardedAndAlwaysAsks()
    {
        Bench b;
        // Nothing closes a window by writing to a device.
        for (QAction* a : b.window.findChildren<QAction*>()) {
            for (const QKeySequence& k : {QKeySequence(QKeySequence::Close), QKeySequence("Ctrl+W"),
                                          QKeySequence("Ctrl+Shift+W")})
                QVERIFY2(a->shortcut() != k || k.isEmpty(), qPrintable(a->text()));
        }
        QVERIFY(!b.window.writeAction()->isEnabled()); // no device, no calibration
        QVERIFY(b.window.writeAction()->toolTip().contains("no calibration", Qt::CaseInsensitive));
        b.window.connectionPanel()->setSensorId("SN-0042");
        collectToPass(b);
        if (QTest::currentTestFailed())
            return;
        QTRY_VERIFY(b.window.writeAction()->isEnabled());
        QString asked;
        bool cancel = true;
        QString told; // what the window says after a write (a box that is not a question)
        int boxes = 0;
        guitest::DialogAnswerer answer([&](QWidget* w) {
            auto* box = qobject_cast<QMessageBox*>(w);
            QVERIFY(box);
            shoot(*box, QString("write-box-%1.png").arg(++boxes));
            if (box->objectName() != "writeConfirmation") {
                told = box->text();
                box->accept();
                return;
            }
            asked = box->text();
            guitest::button(box, cancel ? "Cancel" : "write")->click();
        });
        // Ctrl+W is not a write any more.
        QTest::keyClick(&b.window, Qt::Key_W, Qt::ControlModifier);
        QTest::qWait(200);
        QCOMPARE(answer.answered(), 0);
        // Asked always, with the port, both sensor ids, the verdict and the residual.
        b.window.writeAction()->trigger();
        QTRY_COMPARE(answer.answered(), 1);
        const QString port = b.controller.session().options().serial.port;
        QVERIFY2(asked.contains(port), qPrintable(asked));
        QVERIFY2(asked.contains("Connected sensor: SN-0042"), qPrintable(asked));
        QVERIFY2(asked.contains("live session (sensor SN-0042)"), qPrintable(asked));
        QVERIFY2(asked.contains("Verdict: PASS, residual"), qPrintable(asked));
        QVERIFY2(!asked.contains("unusual"), qPrintable(asked));
        // The simulated firmware echoes what it holds (NXPMotionSense's cycle): a fresh device.
        QVERIFY2(asked.contains("The device holds now: hard iron (0.000, 0.000, 0.000) µT, field "
                                "50.000 µT, soft-iron diagonal (1.0000, 1.0000, 1.0000)"),
                 qPrintable(asked));
        QTest::qWait(300);
        QVERIFY(!b.window.lastWriteBack()); // cancelled: nothing went
        cancel = false;
        b.window.writeAction()->trigger();
        QTRY_COMPARE(answer.answered(), 2);
        QTRY_VERIFY_WITH_TIMEOUT(b.window.lastWriteBack().has_value(), 10000);
        QVERIFY2(b.window.lastWriteBack()->confirmed,
                 qPrintable(b.window.lastWriteBack()->message));
        QCOMPARE(b.window.lastWriteBack()->attempts, 1);
        QVERIFY2(b.window.lastWriteBack()->replaced.startsWith("hard iron (0.000, 0.000, 0.000)"),
                 qPrintable(b.window.lastWriteBack()->message));
        QCOMPARE(b.controller.simulatedDevice()->calibrationsStored(), 1);
        QVERIFY(told.isEmpty()); // a confirmed write is said in the banner, not in a box
        // The banner says it whole, with what the device echoed it holds now, and that the
        // calibration is not saved yet.
        QTRY_VERIFY2(b.window.verdictBanner()->text().contains(
                         "Written into the device and confirmed by its echo: it holds hard iron ("),
                     qPrintable(b.window.verdictBanner()->text()));
        QVERIFY(!b.window.verdictBanner()->text().contains("hard iron (0.000, 0.000, 0.000)"));
        QVERIFY(b.window.verdictBanner()->text().contains("Save the profile next"));
        QVERIFY(b.window.work().writtenUnsaved());
        // The same again: the device echoes it already, so nothing goes, and the window says so.
        QTRY_VERIFY(b.window.writeAction()->isEnabled()); // enabled again once the write ended
        b.window.writeAction()->trigger();
        QTRY_COMPARE(answer.answered(), 3); // the question; what came of it is in the banner
        QVERIFY2(asked.contains("The device holds now: hard iron (") &&
                     !asked.contains("hard iron (0.000, 0.000, 0.000)"),
                 qPrintable(asked));
        QTRY_VERIFY_WITH_TIMEOUT(b.window.lastWriteBack() && b.window.lastWriteBack()->alreadyHeld,
                                 10000);
        QVERIFY2(b.window.verdictBanner()->text().contains("Already held"),
                 qPrintable(b.window.verdictBanner()->text()));
        QCOMPARE(answer.answered(), 3);
        QCOMPARE(b.window.lastWriteBack()->attempts, 0);
        QCOMPARE(b.controller.simulatedDevice()->calibrationsStored(), 1);

        // Another sensor's stored calibration: asked about by name, "Write anyway" to do it.
        QString error;
        auto other = b.window.currentProfile(&error);
        QVERIFY2(other, qPrintable(error));
        other->sensorId = "SN-OTHER";
        const QString otherPath = m_dir.filePath("other.json");
        QVERIFY(other->save(otherPath, &error));
        QVERIFY2(b.window.openProfile(otherPath, &error), qPrintable(error));
        QCOMPARE(b.window.origin(), MainWindow::Origin::Profile);
        QVERIFY(!b.window.writeToDevice(&error)); // not without "anyway"
        QVERIFY2(error.contains("SN-OTHER"), qPrintable(error));
        cancel = true;
        b.window.writeAction()->trigger();
        QTRY_COMPARE(answer.answered(), 4);
        QVERIFY2(asked.contains("stored calibration of sensor SN-OTHER, but the connected sensor "
                                "is SN-0042"),
                 qPrintable(asked));
        b.window.closeVerification();

        // A recording's calibration, with the device still connected.
        calibrate(b.window, kHmc);
        QVERIFY(b.window.checkWrite().possible);
        b.window.writeAction()->trigger();
        QTRY_COMPARE(answer.answered(), 5);
        QVERIFY2(asked.contains("calibration of a recording"), qPrintable(asked));
        QVERIFY(!b.window.writeToDevice(&error));
    }

    void writeWaitsForTheAdafruitSketchsEcho()
    {
        // The window's Write to device against the Adafruit sketch at a 20 ms loop pass, its
        // cycle where a whole new echo takes longest: confirmed on the first send, stored once.
        Bench b;
        auto c = BenchController::simulatedBench();
        c.firmware = {EchoModel::Adafruit, 20, 82};
        QString error;
        QVERIFY2(b.controller.connectSimulated(c, &error), qPrintable(error));
        QStringList said;
        guitest::DialogAnswerer answer([&](QWidget* w) {
            said << qobject_cast<QMessageBox*>(w)->text();
            guitest::answer(w, "OK");
        });
        calibrate(b.window, kHmc); // a recording's calibration, the device still connected
        QTRY_VERIFY_WITH_TIMEOUT(b.window.checkWrite().possible, 10000);
        QVERIFY2(b.window.writeToDevice(&error, true), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(b.window.lastWriteBack().has_value(), 20000);
        const WriteBackResult r = *b.window.lastWriteBack();
        QVERIFY2(r.confirmed && r.attempts == 1, qPrintable(r.message));
        QVERIFY2(r.replaced.startsWith("hard iron (0.000, 0.000, 0.000)"), qPrintable(r.message));
        QCOMPARE(b.controller.simulatedDevice()->calibrationsStored(), 1);
        QVERIFY2(said.isEmpty(), qPrintable(said.join('\n')));
    }

    void aWriteTheDeviceTakesBackIsNotConfirmed()
    {
        // Issue 23, point 1 in the window: a firmware that echoes the new calibration whole,
        // then "reboots" and echoes what it held (never stored). The window's writer waits out
        // the settle time, hears the old values and does not call it confirmed; the
        // accelerometer and gyro offsets it echoed went back as they were (point 5).
        Bench b;
        auto c = BenchController::simulatedBench();
        c.firmware.fault = EchoFault::Reboot;
        c.firmware.imuOffsets = true;
        QString error;
        QVERIFY2(b.controller.connectSimulated(c, &error), qPrintable(error));
        QStringList said;
        guitest::DialogAnswerer answer([&](QWidget* w) {
            said << qobject_cast<QMessageBox*>(w)->text();
            guitest::answer(w, "OK");
        });
        calibrate(b.window, kHmc);
        QTRY_VERIFY_WITH_TIMEOUT(b.window.checkWrite().possible, 10000);
        QVERIFY2(b.window.writeToDevice(&error, true), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(b.window.lastWriteBack().has_value(), 60000);
        const WriteBackResult r = *b.window.lastWriteBack();
        QVERIFY2(!r.confirmed, qPrintable(r.message));
        QVERIFY2(r.message.contains("the latest Cal1: and the latest Cal2: must both repeat it"),
                 qPrintable(r.message));
        QVERIFY2(r.imuOffsetsKept && r.message.contains("kept as it echoed them (0.012, -0.034"),
                 qPrintable(r.message));
        QVERIFY(b.controller.simulatedDevice()->calibrationsStored() >= 1); // taken, then lost
        QVERIFY(!b.window.verdictBanner()->text().contains("confirmed by its echo"));
        shoot(b.window, "write-taken-back.png");
    }

    void aFailNeedsWriteAnyway()
    {
        Bench b;
        b.window.resize(1024, 640);
        b.window.connectionPanel()->setSensorId("SN-F");
        collectToFail(b);
        if (QTest::currentTestFailed())
            return;
        QTRY_VERIFY(b.window.writeAction()->isEnabled());
        QString asked;
        QStringList buttons;
        bool anyway = false;
        shoot(b.window, "fail-banner.png");
        guitest::DialogAnswerer answer([&](QWidget* w) {
            auto* box = qobject_cast<QMessageBox*>(w);
            QVERIFY(box);
            asked = box->text();
            shoot(*box, "write-confirmation.png");
            for (QAbstractButton* x : box->buttons())
                buttons << x->objectName();
            guitest::button(box, anyway ? "writeAnyway" : "Cancel")->click();
        });
        b.window.writeAction()->trigger();
        QTRY_COMPARE(answer.answered(), 1);
        QVERIFY2(asked.contains("Its verdict is FAIL: orientation coverage"), qPrintable(asked));
        QVERIFY(buttons.contains("writeAnyway"));
        QVERIFY(!buttons.contains("write"));
        QString error;
        QVERIFY(!b.window.writeToDevice(&error));
        QVERIFY2(error.contains("FAIL"), qPrintable(error));
        QTest::qWait(300);
        QVERIFY(!b.window.lastWriteBack());
        anyway = true;
        b.window.writeAction()->trigger();
        QTRY_COMPARE(answer.answered(), 2);
        QTRY_VERIFY_WITH_TIMEOUT(b.window.lastWriteBack().has_value(), 10000);
        QVERIFY(b.window.lastWriteBack()->confirmed);
    }

    void theWindowsOutputsGoThroughTheGuard()
    {
        // Issue 23, point 2 in the window: its saves, exports and certificates never go over
        // the recording on show or a history database, and a firmware file never over a
        // profile.
        Bench b;
        const QString csv = m_dir.filePath("guarded.csv");
        QFile::remove(csv);
        QVERIFY(QFile::copy(kHmc, csv));
        calibrate(b.window, csv);
        b.window.connectionPanel()->setSensorId("SN-G");
        auto bytes = [](const QString& p) {
            QFile f(p);
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        };
        const QByteArray recording = bytes(csv);
        QString error;
        QVERIFY(!b.window.saveProfile(csv, &error));
        QVERIFY2(error.contains("is the input"), qPrintable(error));
        QVERIFY(!b.window.writeCertificate(csv, &error));
        QVERIFY(!b.window.exportProfile(csv, ExportFormat::CHeader, &error));
        QCOMPARE(bytes(csv), recording);
        const QString db = CalibrationHistory::defaultPath();
        QVERIFY(QFileInfo::exists(db));
        const QByteArray history = bytes(db);
        QVERIFY(!b.window.writeCertificate(db, &error));
        QVERIFY2(error.contains("calibration history database"), qPrintable(error));
        QVERIFY(!b.window.saveProfile(db, &error));
        QCOMPARE(bytes(db), history);
        const QString profile = m_dir.filePath("guarded.json");
        QFile::remove(profile);
        QVERIFY2(b.window.saveProfile(profile, &error), qPrintable(error));
        const QByteArray saved = bytes(profile);
        QVERIFY(!b.window.exportProfile(profile, ExportFormat::CHeader, &error));
        QVERIFY2(error.contains("existing calibration profile"), qPrintable(error));
        QCOMPARE(bytes(profile), saved);
    }

    void savingIsGuarded()
    {
        Bench b;
        collectToFail(b);
        if (QTest::currentTestFailed())
            return;
        QString proposed, failQuestion;
        QString target;
        QString answerFail = "Cancel"; // or "anyway"
        QString filter;
        guitest::DialogAnswerer answer([&](QWidget* w) {
            if (auto* input = qobject_cast<QInputDialog*>(w)) {
                input->setTextValue("SN-8");
                input->accept();
            } else if (auto* box = qobject_cast<QMessageBox*>(w)) {
                if (box->text().contains("did not pass"))
                    failQuestion = box->text();
                guitest::answer(box, answerFail);
            } else if (auto* dialog = qobject_cast<ExportDialog*>(w)) {
                // The target chosen, the proposal read, a name of one's own typed.
                dialog->findChild<QRadioButton*>("target-" + filter)->click();
                auto* path = dialog->findChild<QLineEdit*>("exportPath");
                proposed = QFileInfo(path->text()).fileName();
                path->setText(target);
                guitest::button(dialog, "export")->click();
            } else if (auto* files = qobject_cast<QFileDialog*>(w)) {
                // Once the dialog has settled (it fills in its proposal after it shows), as
                // the operator would: read the proposal, pick the format, type a name.
                QTimer::singleShot(300, files, [&, files] {
                    proposed = QFileInfo(files->selectedFiles().value(0)).fileName();
                    if (!filter.isEmpty())
                        files->selectNameFilter(filter);
                    // Typed into the name field (selectFile() leaves a focused field alone).
                    auto* name = files->findChild<QLineEdit*>("fileNameEdit");
                    QVERIFY(name);
                    name->setText(target);
                    static_cast<QDialog*>(files)->accept();
                });
            }
        });
        QVERIFY(b.window.connectionPanel()->sensorId().isEmpty());
        b.window.saveAction()->trigger(); // asks for the id, then whether to save a FAIL: no
        QCOMPARE(answer.answered(), 2);
        QCOMPARE(b.window.connectionPanel()->sensorId(), QString("SN-8"));
        QVERIFY2(failQuestion.contains("did not pass: orientation coverage"),
                 qPrintable(failQuestion));
        QVERIFY(proposed.isEmpty()); // no file dialog after a no
        answerFail = "anyway";
        target = m_dir.filePath("mine");
        b.window.saveAction()->trigger(); // the id is there now: the FAIL question, then the file
        QCOMPARE(answer.answered(), 4);
        const QString date = QDate::currentDate().toString(Qt::ISODate);
        QCOMPARE(proposed, QString("SN-8_%1.json").arg(date));
        QVERIFY2(QFile::exists(m_dir.filePath("mine.json")), // the extension added
                 qPrintable(QDir(m_dir.path()).entryList().join(" ") + " / " + proposed));
        QString error;
        const auto saved = CalibrationProfile::load(m_dir.filePath("mine.json"), &error);
        QVERIFY2(saved, qPrintable(error));
        QCOMPARE(saved->sensorId, QString("SN-8"));
        QVERIFY(!saved->passed());
        {
            // Restart for the next sensor: the saved one's id is not taken for it; a sensor id
            // of a calibration never saved stays (the same sensor, collected again).
            Bench other;
            other.window.connectionPanel()->setSensorId("SN-9");
            calibrate(other.window, kHmc);
            other.window.restart();
            QCOMPARE(other.window.connectionPanel()->sensorId(), QString("SN-9"));
            calibrate(other.window, kHmc);
            QString why;
            QVERIFY2(other.window.saveProfile(m_dir.filePath("sn9.json"), &why), qPrintable(why));
            other.window.restart();
            QVERIFY(other.window.connectionPanel()->sensorId().isEmpty());
        }

        target = m_dir.filePath("cert");
        b.window.certificateAction()->trigger();
        QCOMPARE(answer.answered(), 5);
        QCOMPARE(proposed, QString("SN-8_%1.pdf").arg(date));
        QVERIFY(QFile::exists(m_dir.filePath("cert.pdf")));

        target = m_dir.filePath("firmware");
        filter = "c-header";
        b.window.exportAction()->trigger(); // a FAIL export is asked about too
        QTRY_COMPARE(answer.answered(), 8); // the question, the export dialog, what was written
        QCOMPARE(proposed, QString("SN-8_%1_header.h").arg(date));
        QVERIFY2(QFile::exists(m_dir.filePath("firmware.h")),
                 qPrintable(QDir(m_dir.path()).entryList().join(" ")));
    }
};

QTEST_MAIN(TestGuiOutputs)
#include "tst_gui_outputs.moc"
