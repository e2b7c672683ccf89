#include "GuiTestSupport.h"

#include "BenchSettings.h"
#include "Certificate.h"
#include "ConnectionPanel.h"
#include "CoveragePanel.h"
#include "GatesPanel.h"
#include "HelpDialog.h"
#include "LivePlot.h"
#include "MainWindow.h"
#include "SessionsDialog.h"
#include "VerdictBanner.h"

#include "analysis/AttitudeShake.h"
#include "device/SerialLink.h"
#include "history/SessionStore.h"
#include "profile/CalibrationProfile.h"

#include <QDate>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

#include <unistd.h>

using namespace magbench;
using namespace guitest;

namespace {

/// The certificate's figure as it prints it (report/CertificateMeasurements.cpp's nt()).
QString certificateNt(double v)
{
    return QString::number(v, v >= 100 ? 'f' : 'g', v >= 100 ? 0 : 3) + QStringLiteral(" nT");
}

/// The texts that follow `label` on a page of the certificate, in drawing order.
QStringList after(const QStringList& page, const QString& label, int n)
{
    const qsizetype i = page.indexOf(label);
    return i < 0 ? QStringList() : page.mid(i + 1, n);
}

/// The first percentage in a text ("… coverage 48 %" → 48); -1 without one.
int percentIn(const QString& text, const QString& after)
{
    const qsizetype at = text.indexOf(after);
    if (at < 0)
        return -1;
    const QRegularExpression number(QStringLiteral("(\\d+(?:\\.\\d+)?) %"));
    const auto m = number.match(text, at);
    return m.hasMatch() ? static_cast<int>(std::lround(m.captured(1).toDouble())) : -1;
}

} // namespace

/// Nothing a technician did is lost or contradicted: the session object behind the window, as
/// the window uses it — the unsaved question before anything puts work away, a failed connect
/// that changes nothing, every session kept in the sessions folder and listed, and a live
/// session's certificate giving the figures the window gave. Offscreen, through the real window.
class TestGuiWork : public QObject
{
    Q_OBJECT

    QTemporaryDir m_data; ///< the user's data directory: the history and the sessions folder
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName("MagBenchTestWork");
        qputenv("XDG_DATA_HOME", m_data.path().toUtf8());
    }

    void init() { freshSettings(); }

    void aFailedConnectChangesNothing()
    {
        Bench b;
        collectToFail(b); // a collection finished on request: an unsaved FAIL
        if (QTest::currentTestFailed())
            return;
        QTRY_VERIFY(b.window.verdictBanner()->text().startsWith("FAIL"));
        const CalibrationResult* fit = b.window.work().result();
        const int accepted = b.controller.collection().accepted();
        const QString verdict = b.window.verdictBanner()->text();
        const int asked = unsavedAsked();
        b.window.connectionPanel()->requestConnect("/dev/ttyUSB-magbench-none", 115200);
        QTRY_VERIFY(b.window.connectionPanel()->status().contains("no such port"));
        QVERIFY2(b.window.connectionPanel()->status().contains("Nothing of the session on show "
                                                               "changed"),
                 qPrintable(b.window.connectionPanel()->status()));
        QTest::qWait(300);
        QCOMPARE(unsavedAsked(), asked); // nothing to ask: nothing is put away
        QCOMPARE(b.window.work().result(), fit);
        QCOMPARE(b.controller.collection().accepted(), accepted);
        QCOMPARE(b.window.verdictBanner()->text(), verdict);
        QVERIFY(b.window.saveAction()->isEnabled());
        // The same over a calibrated recording.
        calibrate(b.window, kHmc);
        const RecordingCalibration* run = b.window.work().recording();
        // Its shake figure is the one `calibrate --json` and the certificate compute: the same
        // function on the same samples, to the last digit.
        const ShakeFigure exact = shake::attitude(run->rawNt, run->result.fit.correction, 1.0);
        QTRY_COMPARE(b.window.shakeFigure().rawNt, exact.rawNt);
        QCOMPARE(b.window.shakeFigure().correctedNt, exact.correctedNt);
        QCOMPARE(b.window.shakeFigure().pairs, exact.pairs);
        b.window.connectionPanel()->requestConnect("/dev/ttyUSB-magbench-none", 115200);
        QTRY_VERIFY(b.window.connectionPanel()->status().contains("no such port"));
        QCOMPARE(b.window.origin(), MainWindow::Origin::Recording);
        QCOMPARE(b.window.work().recording(), run);
    }

    void unsavedWorkIsAskedAboutTheWrittenLoudest()
    {
        unsavedAnswer().clear(); // answered here
        auto b = std::make_unique<Bench>();
        b->window.connectionPanel()->setSensorId("SN-W1");
        collectToPass(*b);
        if (QTest::currentTestFailed())
            return;
        QString title, text;
        QMessageBox::Icon icon = QMessageBox::NoIcon;
        QString defaultButton, click = "cancel";
        int asked = 0;
        QString proposed, typed;
        DialogAnswerer answer([&](QWidget* w) {
            auto* box = qobject_cast<QMessageBox*>(w);
            if (auto* files = qobject_cast<QFileDialog*>(w)) {
                // The save that the question's Save… opens: its proposal read, a name typed.
                QTimer::singleShot(300, files, [&, files] {
                    proposed = QFileInfo(files->selectedFiles().value(0)).fileName();
                    files->findChild<QLineEdit*>("fileNameEdit")->setText(typed);
                    static_cast<QDialog*>(files)->accept();
                });
                return;
            }
            if (box && button(box, "anyway")) { // "Save a FAIL calibration?": yes
                button(box, "anyway")->click();
                return;
            }
            if (!box || box->objectName() != "unsavedWork") {
                if (auto* d = qobject_cast<QDialog*>(w))
                    d->reject();
                return;
            }
            ++asked;
            title = box->windowTitle();
            text = box->text() + "\n" + box->informativeText();
            icon = box->icon();
            defaultButton = box->defaultButton() ? box->defaultButton()->objectName() : QString();
            shoot(*box, QString("unsaved-%1.png").arg(asked));
            button(box, click)->click();
        });
        // An unsaved PASS: Restart asks, Save… first; Cancel keeps all of it.
        const CalibrationResult* fit = b->window.work().result();
        b->window.restart();
        QCOMPARE(asked, 1);
        QCOMPARE(icon, QMessageBox::Question);
        QCOMPARE(defaultButton, QString("save"));
        QVERIFY2(text.contains("Restart puts this session away") && text.contains("PASS") &&
                     text.contains("session folder"),
                 qPrintable(text));
        QCOMPARE(b->window.work().result(), fit);
        // Written into the device, and still unsaved: asked the loudest, Cancel the default.
        QString error;
        QVERIFY2(b->window.writeToDevice(&error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(b->window.lastWriteBack().has_value(), 10000);
        QVERIFY(b->window.lastWriteBack()->confirmed);
        QVERIFY(b->window.work().writtenUnsaved());
        QVERIFY(!b->window.close()); // Quit, or the window manager's close: the same
        QCOMPARE(asked, 2);
        QVERIFY(b->window.isVisible());
        QCOMPARE(title, QString("Written into the device, not saved"));
        QCOMPARE(icon, QMessageBox::Warning);
        QCOMPARE(defaultButton, QString("cancel"));
        QVERIFY2(text.contains("Quitting puts this session away") &&
                     text.contains("no profile and no history has"),
                 qPrintable(text));
        // Opening a recording and starting the simulator ask the same.
        b->window.calibrateRecordingFile(kHmc);
        QCOMPARE(asked, 3);
        QVERIFY(!b->window.recordingJobRunning());
        b->window.startSimulated();
        QCOMPARE(asked, 4);
        QCOMPARE(b->window.work().result(), fit);
        // Saved: nothing is asked any more, and the banner says where it went.
        const QString date = QDate::currentDate().toString(Qt::ISODate);
        const QString first = QString("SN-W1_%1.json").arg(date);
        QSettings().setValue("files/lastDir", m_dir.path());
        QVERIFY2(b->window.saveProfile(m_dir.filePath(first), &error), qPrintable(error));
        QTRY_VERIFY2(b->window.verdictBanner()->text().contains(
                         QString("Saved as %1 (sensor SN-W1)").arg(first)),
                     qPrintable(b->window.verdictBanner()->text()));
        QVERIFY(!b->window.verdictBanner()->text().contains("Save the profile next"));
        QVERIFY(!b->window.work().unsaved());
        b->window.restart();
        QCOMPARE(asked, 4);
        // Save… in the question saves it (a FAIL, said so), proposing the day's next name, and
        // then the session goes as asked.
        QTRY_VERIFY_WITH_TIMEOUT(b->controller.collection().accepted() > 40, 20000);
        QVERIFY(b->window.finishNow());
        // The saved sensor's id was cleared for the next sensor: the same one again, here.
        QVERIFY(b->window.connectionPanel()->sensorId().isEmpty());
        b->window.connectionPanel()->setSensorId("SN-W1");
        click = "save";
        typed = m_dir.filePath("w2.json");
        const QString before = b->window.work().recordingPath();
        b->window.restart();
        QCOMPARE(asked, 5);
        QCOMPARE(proposed, QString("SN-W1_%1_2.json").arg(date));
        const auto second = CalibrationProfile::load(typed, &error);
        QVERIFY2(second && !second->passed(), qPrintable(error));
        QCOMPARE(second->recording, before);
        QVERIFY(b->window.work().recordingPath() != before); // restarted after the save
        // Discard is the operator's word: then it goes.
        QTRY_VERIFY_WITH_TIMEOUT(b->controller.collection().accepted() > 40, 20000);
        QVERIFY(b->window.finishNow());
        click = "discard";
        QVERIFY(b->window.close());
        QCOMPARE(asked, 6);
    }

    void everySessionIsKeptAndListed()
    {
        Bench b;
        b.window.connectionPanel()->setSensorId("SN-K1");
        collectToPass(b);
        if (QTest::currentTestFailed())
            return;
        const QString csv = b.window.work().recordingPath();
        const QString root = SessionStore::defaultRoot();
        QVERIFY2(csv.startsWith(root), qPrintable(csv + " " + root));
        QVERIFY(QFile::exists(csv) && QFile::exists(csv + ".bytes"));
        QVERIFY(QFileInfo(csv + ".bytes").size() > 1000);
        QString error;
        const QString path = m_dir.filePath("k1.json");
        QVERIFY2(b.window.saveProfile(path, &error), qPrintable(error));
        const auto saved = CalibrationProfile::load(path, &error);
        QVERIFY2(saved, qPrintable(error));
        QCOMPARE(saved->recording, csv);
        QCOMPARE(saved->recordingSamples, *b.window.work().recordedAtFinish());
        QCOMPARE(saved->recordingSha256, fileSha256(csv, saved->recordingBytes, &error));
        const auto stored = SessionStore(root).find(csv);
        QVERIFY(stored && stored->saved() && stored->sensorId == "SN-K1");
        // File → Sessions… lists it, saved, and opens it as a recording.
        int rows = 0;
        QString firstRow;
        DialogAnswerer answer([&](QWidget* w) {
            auto* d = qobject_cast<SessionsDialog*>(w);
            QVERIFY(d);
            rows = d->rows();
            firstRow = d->table()->item(0, 0)->text() + " | " + d->table()->item(0, 3)->text();
            shoot(*d, "sessions.png");
            // The session being recorded cannot be removed from under it.
            QVERIFY(!button(d, "removeSession")->isEnabled());
            button(d, "openSession")->click();
        });
        b.window.sessionsDialog();
        QCOMPARE(answer.answered(), 1);
        QVERIFY(rows >= 1);
        QVERIFY2(firstRow.contains("(this session)") && firstRow.contains("yes, sensor SN-K1"),
                 qPrintable(firstRow));
        QTRY_VERIFY_WITH_TIMEOUT(!b.window.recordingJobRunning(), 60000);
        QCOMPARE(b.window.origin(), MainWindow::Origin::Recording);
        QVERIFY(b.window.work().recording()->rawNt.size() >=
                static_cast<std::size_t>(saved->recordingSamples));
    }

    void theSessionsFolderSaysWhatItsLimitDid()
    {
        // A tiny limit: the saved session before goes at the next one's start, and an unsaved
        // one that keeps the folder over it is said.
        QSettings().setValue("bench/sessionsDir", m_dir.filePath("limited"));
        QSettings().setValue("bench/sessionsLimitMb", 1);
        Bench b;
        const SessionStore store(m_dir.filePath("limited"));
        QString error;
        const QString old =
            store.create("/dev/ttyUSB0", QDateTime::currentDateTime().addDays(-2), &error);
        QFile big(old);
        QVERIFY(big.open(QIODevice::WriteOnly));
        big.write(QByteArray(1500000, 'x'));
        big.close();
        QVERIFY(store.markSaved(old, m_dir.filePath("old.json"), "SN-OLD", &error));
        b.window.startSimulated();
        QVERIFY(!QFile::exists(old)); // the oldest saved session went
        QVERIFY2(b.window.statusBar()->currentMessage().contains("removed the 1 oldest saved"),
                 qPrintable(b.window.statusBar()->currentMessage()));
        const QString unsaved =
            store.create("/dev/ttyUSB0", QDateTime::currentDateTime().addDays(-1), &error);
        QFile big2(unsaved);
        QVERIFY(big2.open(QIODevice::WriteOnly));
        big2.write(QByteArray(1500000, 'x'));
        big2.close();
        b.window.restart(); // the simulated session before is unsaved too: 2 kept over the limit
        QVERIFY(QFile::exists(unsaved)); // never removed without asking
        QVERIFY2(b.window.statusBar()->currentMessage().contains("2 unsaved sessions"),
                 qPrintable(b.window.statusBar()->currentMessage()));
    }

    void aLiveCertificateGivesTheWindowsFigures()
    {
        Bench b;
        b.window.connectionPanel()->setSensorId("SN-C1");
        collectToPass(b);
        if (QTest::currentTestFailed())
            return;
        // The legend gives the session's figure once it is final (computed at the next refresh).
        QTRY_VERIFY(b.window.sessionShakeShown() && b.window.shakeFigure().valid() &&
                    b.window.shakePlot()->seriesName(0).contains("raw: up to"));
        QTest::qWait(100);
        const ShakeFigure shown = b.window.shakeFigure();
        QVERIFY(shown.correctedNt && shown.ratio);
        QString error;
        const auto input = b.window.certificateInput(&error);
        QVERIFY2(input && input->hasSamples(), qPrintable(error));
        QCOMPARE(static_cast<long long>(input->rawNt.size()), *b.window.work().recordedAtFinish());
        const auto pages = certificateText(*input);
        QCOMPARE(pages.size(), std::size_t(2));
        const QStringList largest = after(pages[1], "shake error per 1° of turn, largest", 3);
        QCOMPARE(largest.value(0), certificateNt(shown.rawNt));
        QCOMPARE(largest.value(1), certificateNt(*shown.correctedNt));
        QCOMPARE(largest.value(2), QString::number(*shown.ratio, 'f', 1));
        const QStringList median =
            after(pages[1], "shake error per 1° of turn, typical (median)", 2);
        QCOMPARE(median.value(0), certificateNt(shown.rawMedianNt));
        QCOMPARE(median.value(1), certificateNt(*shown.correctedMedianNt));
        QVERIFY(!pages[1].join(' ').contains("no shake error"));
        // The window's legend says the same figure.
        const QString legend = b.window.shakePlot()->seriesName(0);
        QVERIFY2(legend.contains(QString::number(shown.rawNt, 'g', 3)), qPrintable(legend));
        // One coverage figure: the gate's, on the panel, in the gates and on the certificate.
        const CalibrationResult* fit = b.window.work().result();
        const int gate = static_cast<int>(std::lround(100.0 * fit->coverage));
        QCOMPARE(b.window.coveragePanel()->coveragePercent(), gate);
        const QString all = pages[0].join('\n');
        QCOMPARE(percentIn(all, "coverage"), gate);
        QVERIFY2(all.contains(QString("residual rms %1 nT").arg(fit->fit.residualRms, 0, 'f', 2)),
                 qPrintable(all));
        // Angles as the window gives them: degrees with σ in arcseconds, never rad.
        QVERIFY2(!all.contains(" rad") && all.contains("°"), qPrintable(all));
        // A paper9 calibration goes into a MotionCal device as its symmetric equivalent: the
        // write's question says how far the frame turns and whether that matters.
        if (fit->fit.model == ScalarModel::Paper9) {
            const QString asked = b.window.checkWrite().text();
            QVERIFY2(asked.contains("turned by") &&
                         asked.contains("It does not matter for the field's magnitude") &&
                         asked.contains("compass heading from this frame can differ by up to"),
                     qPrintable(asked));
        }
        shoot(b.window, "live-pass.png");
        const auto shots = renderCertificatePages(*input, 100);
        if (!qEnvironmentVariable("MAGBENCH_SHOT_DIR").isEmpty())
            shots[1].save(qEnvironmentVariable("MAGBENCH_SHOT_DIR") + "/live-certificate-2.png");
    }

    void theCoverageIsOneFigureWhileCollecting()
    {
        Bench b;
        b.window.startSimulated();
        QTRY_VERIFY_WITH_TIMEOUT(b.controller.collection().fit().has_value() &&
                                     b.controller.collection().fit()->ok,
                                 30000);
        for (int i = 0; i < 5 && !b.controller.stopped(); ++i) {
            QTest::qWait(150);
            const int panel = b.window.coveragePanel()->coveragePercent();
            const int banner = percentIn(b.window.verdictBanner()->text(), "coverage");
            const int gate = static_cast<int>(std::lround(100.0 * b.window.work().coverage()));
            if (b.controller.stopped())
                break;
            QCOMPARE(panel, gate);
            QCOMPARE(banner, gate);
        }
    }

    void aBadRecordingIsSaidOverNothing()
    {
        Bench b;
        const QString binary = m_dir.filePath("binary.csv");
        {
            QFile f(binary);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QByteArray junk;
            for (int i = 0; i < 20000; ++i)
                junk += static_cast<char>((i * 7919) & 0xff);
            f.write(junk);
        }
        const QString words = m_dir.filePath("words.csv");
        {
            QFile f(words);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("name,colour,shape\nalpha,red,round\nbeta,blue,square\n");
        }
        const QString empty = m_dir.filePath("empty.csv");
        QFile(empty).open(QIODevice::WriteOnly);
        const QString constant = m_dir.filePath("constant.csv"); // read for a while, then refused
        {
            QFile f(constant);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QByteArray rows = "t,x,y,z\n";
            for (int i = 0; i < 400000; ++i)
                rows += QByteArray::number(0.01 * i) + ",20000,-15000,41000\n";
            f.write(rows);
        }
        for (const QString& path : {constant, binary, words, empty}) {
            bool progressShown = true;
            QString said;
            DialogAnswerer answer([&](QWidget* w) {
                auto* box = qobject_cast<QMessageBox*>(w);
                QVERIFY(box);
                said = box->text();
                // As a technician reads it: a while, over which nothing may come up over it (a
                // progress dialog's own timer showed it, at 300 ms, over the message).
                QTest::qWait(600);
                progressShown = QApplication::activeModalWidget() != box;
                for (auto* p : b.window.findChildren<QProgressDialog*>())
                    progressShown |= p->isVisible();
                // Its OK closes it at once.
                box->button(QMessageBox::Ok)->click();
            });
            b.window.calibrateRecordingFile(path);
            QTRY_COMPARE_WITH_TIMEOUT(answer.answered(), 1, 30000);
            QVERIFY2(!progressShown, qPrintable(path));
            QTRY_VERIFY(!QApplication::activeModalWidget());
            QVERIFY(!b.window.recordingJobRunning());
            QVERIFY2(said.contains(QFileInfo(path).fileName()), qPrintable(said));
            // Binary bytes are not echoed back raw.
            for (const QChar c : said)
                QVERIFY2(c.isPrint() || c.isSpace(), qPrintable(said));
            QCOMPARE(b.window.origin(), MainWindow::Origin::None);
        }
    }

    void aRecordingsFailSaysToRecordAgain()
    {
        // A recording cannot be turned any more: its FAIL says to record again, not "Turn…".
        Bench b;
        calibrate(b.window, kPhone);
        const QString banner = b.window.verdictBanner()->text();
        QVERIFY2(banner.contains("FAIL") && banner.contains("Record the sensor again so that: "),
                 qPrintable(banner));
        QVERIFY2(!banner.contains(". Turn the sensor"), qPrintable(banner));
    }

    void permissionDeniedSpeaksToWhoRuns()
    {
        // For root no group helps: the message says what does (another program holds it).
        const QString said = SerialLink::permissionDenied("/dev/ttyUSB0");
        if (::geteuid() == 0)
            QVERIFY2(!said.contains("usermod") && said.contains("another program"),
                     qPrintable(said));
        else
            QVERIFY2(said.contains("usermod -aG dialout"), qPrintable(said));
    }

    void aLostDeviceIsNoStepToFollow()
    {
        Bench b;
        b.window.startSimulated();
        QTRY_VERIFY_WITH_TIMEOUT(b.controller.collection().accepted() > 30, 20000);
        QTRY_VERIFY(b.window.verdictBanner()->text().startsWith("Step"));
        // The simulated device stops answering: its pty goes, as a pulled cable's.
        b.controller.simulatedDevice()->disconnect();
        QTRY_VERIFY_WITH_TIMEOUT(b.controller.reconnectingNow(), 10000);
        QTRY_VERIFY2_WITH_TIMEOUT(
            b.window.verdictBanner()->text().startsWith("Device lost — waiting for it"),
            qPrintable(b.window.verdictBanner()->text()), 5000);
        QVERIFY(!b.window.verdictBanner()->text().contains("Step"));
        QVERIFY(b.window.verdictBanner()->text().contains("samples kept so far stay"));
    }

    void aRestartStartsThePlotsAgain()
    {
        Bench b;
        b.window.startSimulated();
        const auto& samples = b.controller.session().samples();
        QTRY_VERIFY_WITH_TIMEOUT(!samples.empty() && samples.back().t > 4.0, 20000);
        QTRY_VERIFY(b.window.fieldPlot()->xMin() < 1.0);
        const double at = samples.back().t;
        b.window.restart(); // a collection without a calibration: asked, and discarded
        QTRY_VERIFY_WITH_TIMEOUT(b.window.fieldPlot()->hasPoints(), 5000);
        QTest::qWait(300);
        QVERIFY2(b.window.fieldPlot()->xMin() >= at - 0.05,
                 qPrintable(QString::number(b.window.fieldPlot()->xMin())));
        // The guide's last step ends at the gates, not at a coverage PASS never needs.
        HelpDialog guide(&b.window, HelpDialog::Guide);
        QString all;
        for (QLabel* l : guide.findChildren<QLabel*>())
            all += l->text();
        QVERIFY(!all.contains("ends at 100 % coverage"));
        QVERIFY2(all.contains("It ends when every gate passes: the coverage gate needs 70 %"),
                 qPrintable(all));
    }

    void benchSettingsRefuseWhatIsOutOfRange()
    {
        BenchSettings settings;
        BenchSettingsDialog d(settings);
        d.show();
        auto* wmm = d.findChild<QRadioButton*>("referenceWmm");
        wmm->click();
        auto* lat = d.findChild<QDoubleSpinBox*>("latitude");
        lat->selectAll();
        lat->setFocus();
        QTest::keyClicks(lat, "200");
        QTest::keyClick(lat, Qt::Key_Tab);
        QCOMPARE(lat->value(), 200.0); // kept as typed, not 20 or 90
        QVERIFY2(d.referenceText().contains("latitude 200° is outside -90 to 90°"),
                 qPrintable(d.referenceText()));
        QVERIFY(lat->property("refused").toBool());
        QVERIFY(!d.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->isEnabled());
        lat->setValue(48.0);
        auto* lon = d.findChild<QDoubleSpinBox*>("longitude");
        lon->selectAll();
        QTest::keyClicks(lon, "-999");
        QCOMPARE(lon->value(), -999.0);
        QVERIFY2(d.referenceText().contains("longitude -999°"), qPrintable(d.referenceText()));
        lon->setValue(11.0);
        QVERIFY(d.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->isEnabled());
        // A known field outside the field gate is refused before it is used.
        d.findChild<QRadioButton*>("referenceValue")->click();
        auto* value = d.findChild<QDoubleSpinBox*>("referenceValueNumber");
        value->selectAll();
        QTest::keyClicks(value, "-5000");
        QCOMPARE(value->value(), -5000.0);
        QVERIFY2(d.referenceText().contains("-5000 nT is outside the field-magnitude gate"),
                 qPrintable(d.referenceText()));
        QVERIFY(!d.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->isEnabled());
        // And through the window's own call, the same refusal.
        Bench b;
        QString error;
        BenchSettings bad = b.window.benchSettings();
        bad.reference.kind = BenchReference::Kind::Value;
        bad.reference.valueNt = 5000.0;
        QVERIFY(!b.window.setBenchSettings(bad, false, &error));
        QVERIFY2(error.contains("outside the field-magnitude gate's 22000 to 67000 nT"),
                 qPrintable(error));
    }
};

QTEST_MAIN(TestGuiWork)
#include "tst_gui_work.moc"
