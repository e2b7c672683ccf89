#include "GuiTestSupport.h"

#include "ConnectionPanel.h"
#include "ExportDialog.h"
#include "MainWindow.h"
#include "ResultPanel.h"

#include "profile/CalibrationProfile.h"

#include <QAction>
#include <QDate>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QRadioButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

using namespace magbench;
using namespace guitest;

namespace {

/// The tab of the window that holds the panel, brought to the front.
void bringToFront(QWidget* panel)
{
    for (QWidget* p = panel->parentWidget(); p; p = p->parentWidget()) {
        if (auto* tabs = qobject_cast<QTabWidget*>(p)) {
            for (int i = 0; i < tabs->count(); ++i)
                if (tabs->widget(i)->isAncestorOf(panel) || tabs->widget(i) == panel)
                    tabs->setCurrentIndex(i);
            return;
        }
    }
}

/// A number as the panel writes a field: fixed decimals, a real minus sign.
QString figure(double v, int decimals)
{
    return QString::number(v, 'f', decimals).replace('-', QChar(0x2212));
}

} // namespace

/// The Fit result tab in the words of the bench, and the export as a choice of target: offscreen,
/// through the real window, its panel and its dialogs (answered here as a technician would).
class TestGuiResults : public QObject
{
    Q_OBJECT

    QTemporaryDir m_data; ///< the user's data directory, for the history database
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName("MagBenchTestResults");
        qputenv("XDG_DATA_HOME", m_data.path().toUtf8());
    }

    void init() { freshSettings(); }

    void fitResultSpeaksTheBenchFirst()
    {
        Bench b({1024, 640});
        calibrate(b.window, kHmc);
        if (QTest::currentTestFailed())
            return;
        ResultPanel* panel = b.window.resultPanel();
        bringToFront(panel);
        QString error;
        const auto profile = b.window.currentProfile(&error);
        QVERIFY2(profile, qPrintable(error));
        const Eigen::Vector3d o = profile->correction.offset();

        // The verdict first, then the offset in words and in the display unit (nT at first).
        QStringList lines = panel->summaryText().split('\n');
        QVERIFY2(lines.value(0).startsWith("PASS — Recording: this calibration is good to use"),
                 qPrintable(lines.value(0)));
        const QString nt = QString("Hard-iron offset: x %1 nT, y %2 nT, z %3 nT")
                               .arg(figure(o.x(), 1), figure(o.y(), 1), figure(o.z(), 1))
                               .replace(" nT", QString(QChar(0x00a0)) + "nT");
        QVERIFY2(lines.value(1).startsWith(nt), qPrintable(lines.value(1) + " / " + nt));
        QVERIFY2(lines.value(1).contains("subtracted from every reading"), qPrintable(lines[1]));
        for (const QString& term : {"Soft-iron matrix: ", "Field: ", "Residual: ", "Coverage: "})
            QVERIFY2(panel->summaryText().contains("\n" + QString(term)),
                     qPrintable(panel->summaryText()));
        shoot(b.window, "fit-result-1024x640.png");

        // Another unit: the same offset in µT, the ladder's columns too.
        panel->setDisplayUnit(DisplayUnit::MicroTesla);
        lines = panel->summaryText().split('\n');
        QVERIFY2(lines.value(1).startsWith(
                     QString("Hard-iron offset: x %1").arg(figure(o.x() / 1000, 4)) +
                     QChar(0x00a0) + "µT"),
                 qPrintable(lines.value(1)));
        QVERIFY2(!lines.value(1).contains("nT"), qPrintable(lines.value(1)));
        QVERIFY2(lines.value(3).startsWith("Field: ") && lines.value(3).contains("µT"),
                 qPrintable(lines.value(3)));
        QCOMPARE(panel->ladderHeader(3), QString("rms (µT)"));
        panel->setDisplayUnit(DisplayUnit::NanoTesla);
        QVERIFY(panel->summaryText().split('\n').value(1).startsWith(nt));

        // The paper's nine in natural units: degrees with σ in arcseconds, never rad beside them.
        QVERIFY(panel->parameterRows() >= 9);
        QCOMPARE(panel->parameterText(0, 0), QString("α"));
        QCOMPARE(panel->parameterText(3, 0), QString("kx"));
        QCOMPARE(panel->parameterText(6, 0), QString("Qx"));
        int arcsec = 0;
        for (int r = 0; r < panel->parameterRows(); ++r) {
            const QString value = panel->parameterText(r, 1), sigma = panel->parameterText(r, 2);
            QVERIFY2(!value.contains("rad") && !sigma.contains("rad"), qPrintable(value));
            if (sigma.contains("″")) {
                ++arcsec;
                QVERIFY2(value.endsWith("°"), qPrintable(value + " " + sigma));
            }
            if (panel->parameterText(r, 0).startsWith('Q'))
                QVERIFY2(value.endsWith(" nT") && sigma.endsWith(" nT"),
                         qPrintable(value + " " + sigma));
            if (panel->parameterText(r, 0).startsWith('k'))
                QVERIFY2(sigma.endsWith(" ppm"), qPrintable(sigma));
        }
        QCOMPARE(arcsec, 3);

        // Nothing clipped and nothing stretched: every table as wide as its columns, and in view.
        auto* scroll = panel->findChild<QScrollArea*>();
        QVERIFY(scroll);
        for (QTableWidget* t : panel->findChildren<QTableWidget*>()) {
            const QString what = t->toolTip();
            for (int c = 0; c < t->columnCount(); ++c)
                QVERIFY2(t->columnWidth(c) <= 330, qPrintable(what));
            // Every column and row in view, with no more than a margin to spare.
            const int columns = t->horizontalHeader()->length(),
                      rows = t->verticalHeader()->length();
            const QSize view = t->maximumViewportSize();
            QVERIFY2(columns <= view.width() && view.width() - columns <= 30,
                     qPrintable(QString("%1 of %2: %3").arg(columns).arg(view.width()).arg(what)));
            QVERIFY2(rows <= view.height() && view.height() - rows <= 30,
                     qPrintable(QString("%1 of %2: %3").arg(rows).arg(view.height()).arg(what)));
        }

        // Details: collapsed at first; opened, the ladder with its BIC and what BIC means.
        auto* details = panel->findChild<QToolButton*>("resultDetails");
        auto* area = panel->findChild<QWidget*>("resultDetailsArea");
        QVERIFY(details && area);
        QVERIFY(!panel->detailsShown());
        QVERIFY(!area->isVisible());
        QTest::mouseClick(details, Qt::LeftButton);
        QVERIFY(panel->detailsShown());
        QVERIFY(area->isVisible());
        QCOMPARE(panel->ladderHeader(1), QString("weights"));
        QCOMPARE(panel->ladderHeader(5), QString("BIC"));
        QCOMPARE(panel->ladderRows(), 8); // every model, equal and balanced
        bool explained = false;
        for (QLabel* l : area->findChildren<QLabel*>())
            explained = explained || l->text().contains("BIC (Bayesian information criterion)");
        QVERIFY(explained);
        QVERIFY(panel->verdict().startsWith("identifiable: yes"));
        // Scrolled to them, as the operator would.
        QTest::qWait(50);
        scroll->verticalScrollBar()->setValue(details->mapTo(scroll->widget(), QPoint()).y() - 8);
        shoot(b.window, "fit-result-details-1024x640.png");
        QTest::mouseClick(details, Qt::LeftButton);
        QVERIFY(!area->isVisible());
        b.window.resize(1280, 820);
        shoot(b.window, "fit-result-1280x820.png");
    }

    void fitResultFollowsADarkPalette()
    {
        const QPalette light = QApplication::palette();
        const QPalette dark = guitest::darkPalette();
        QApplication::setPalette(dark);
        {
            Bench b({1024, 640});
            calibrate(b.window, kHmc);
            bringToFront(b.window.resultPanel());
            QTest::qWait(100);
            shoot(b.window, "fit-result-dark.png");
            // The words on the dark page: no pixel darker than the page, so no black text.
            QLabel* summary = nullptr;
            for (QLabel* l : b.window.resultPanel()->findChildren<QLabel*>())
                if (l->text().contains("Hard-iron offset"))
                    summary = l;
            QVERIFY(summary);
            const QImage shot = summary->grab().toImage();
            int darkest = 255;
            for (int y = 0; y < shot.height(); ++y)
                for (int x = 0; x < shot.width(); ++x)
                    darkest = std::min(darkest, shot.pixelColor(x, y).lightness());
            QVERIFY2(darkest >= 30, qPrintable(QString::number(darkest)));
        }
        QApplication::setPalette(light);
    }

    void exportDialogWritesEachTargetWithItsInstance()
    {
        Bench b;
        b.window.connectionPanel()->setSensorId("SN-X");
        calibrate(b.window, kHmc);
        if (QTest::currentTestFailed())
            return;
        QSettings().setValue("files/lastDir", m_dir.path());
        const QString stem =
            m_dir.filePath(QString("SN-X_%1_").arg(QDate::currentDate().toString(Qt::ISODate)));

        struct Case
        {
            QString target;
            int instance; ///< -1: none
            QString file, contains, lacks;
        };
        const QList<Case> cases{
            {"ardupilot", 2, stem + "ardupilot-compass2.param", "COMPASS_OFS2_X,", "COMPASS_OFS_X"},
            {"px4", 1, stem + "px4-mag1.params", "\tCAL_MAG1_XOFF\t", "CAL_MAG0_"},
            {"ardupilot", 1, stem + "ardupilot-compass1.param", "COMPASS_OFS_X,", "COMPASS_OFS2_"},
            {"px4", 3, stem + "px4-mag3.params", "\tCAL_MAG3_ZODIAG\t", "CAL_MAG1_"},
            {"motioncal", -1, stem + "motioncal.bin", {}, {}},
            {"c-header", -1, stem + "header.h", "MAGBENCH_MATRIX", {}},
            {"json", -1, stem + "profile.json", "\"SN-X\"", {}},
        };
        Case c;
        QString proposed, written, after;
        bool shot = false;
        {
            guitest::DialogAnswerer answer([&](QWidget* w) {
                if (auto* dialog = qobject_cast<ExportDialog*>(w)) {
                    // As the operator would: the target, its instance; the proposed name kept.
                    auto* radio = dialog->findChild<QRadioButton*>("target-" + c.target);
                    QVERIFY(radio);
                    radio->click();
                    auto* ardu = dialog->findChild<QSpinBox*>("arduPilotInstance");
                    auto* px4 = dialog->findChild<QSpinBox*>("px4Instance");
                    QVERIFY(ardu && px4);
                    QCOMPARE(ardu->isEnabled(), c.target == "ardupilot");
                    QCOMPARE(px4->isEnabled(), c.target == "px4");
                    if (c.target == "ardupilot")
                        ardu->setValue(c.instance);
                    else if (c.target == "px4")
                        px4->setValue(c.instance);
                    // PX4 ties the values to a sensor by CAL_MAGn_ID: typed, as from QGC.
                    if (c.target == "px4")
                        dialog->findChild<QLineEdit*>("deviceId")->setText("0x60e19");
                    proposed = dialog->findChild<QLineEdit*>("exportPath")->text();
                    if (!shot)
                        shoot(*dialog, "export-dialog.png");
                    guitest::button(dialog, "export")->click();
                } else if (auto* box = qobject_cast<QMessageBox*>(w)) {
                    QCOMPARE(box->objectName(), QString("exported"));
                    written = box->text();
                    after = box->informativeText();
                    if (!shot)
                        shoot(*box, "export-written.png");
                    shot = true;
                    box->accept();
                }
            });
            int asked = 0;
            for (const Case& each : cases) {
                c = each;
                b.window.exportAction()->trigger();
                asked += 2;
                QTRY_COMPARE(answer.answered(), asked);
                QCOMPARE(proposed, c.file);
                QFile f(c.file);
                QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(c.file));
                const QByteArray bytes = f.readAll();
                if (!c.contains.isEmpty())
                    QVERIFY2(bytes.contains(c.contains.toUtf8()), qPrintable(c.file));
                if (!c.lacks.isEmpty())
                    QVERIFY2(!bytes.contains(c.lacks.toUtf8()), qPrintable(c.file));
                if (c.target == "motioncal")
                    QCOMPARE(bytes.size(), 68);
                if (c.target == "px4") // the id typed, 0x60e19, as PX4 holds it
                    QVERIFY2(bytes.contains(QStringLiteral("\tCAL_MAG%1_ID\t396825\t6\n")
                                                .arg(c.instance)
                                                .toUtf8()),
                             bytes.constData());
                // The plain sentence first: which file, for what, where it goes.
                const QString name = QFileInfo(c.file).fileName();
                QVERIFY2(written.startsWith("Written " + name + " for "), qPrintable(written));
                QVERIFY2(written.contains(ExportDialog::destination(*formatFromName(c.target))),
                         qPrintable(written));
                QVERIFY2(!written.contains("frame"), qPrintable(written));
                QVERIFY2(after.startsWith("In " + QDir::toNativeSeparators(m_dir.path())),
                         qPrintable(after));
                if (c.target == "ardupilot")
                    QVERIFY2(
                        written.startsWith(QString("Written %1 for ArduPilot compass %2; load it "
                                                   "in Mission Planner → Config → Full "
                                                   "Parameter List")
                                               .arg(name)
                                               .arg(c.instance)),
                        qPrintable(written));
                if (c.target == "px4")
                    QVERIFY2(written.contains(
                                 QString("PX4 magnetometer %1 (CAL_MAG%1)").arg(c.instance)),
                             qPrintable(written));
                if (c.target == "ardupilot" || c.target == "px4" || c.target == "motioncal")
                    QVERIFY2(after.contains("frame"), qPrintable(after)); // the frame note after
            }
        }
        const auto back = CalibrationProfile::load(stem + "profile.json", nullptr);
        QVERIFY(back);
        QCOMPARE(back->sensorId, QString("SN-X"));

        // The last target and instance are proposed next time; Cancel writes nothing.
        QString cancelledProposal;
        guitest::DialogAnswerer cancel([&](QWidget* w) {
            if (auto* dialog = qobject_cast<ExportDialog*>(w)) {
                cancelledProposal = dialog->findChild<QLineEdit*>("exportPath")->text();
                QCOMPARE(dialog->format(), ExportFormat::Json);
                QCOMPARE(dialog->findChild<QSpinBox*>("px4Instance")->value(), 3);
                dialog->findChild<QRadioButton*>("target-ardupilot")->click();
                QCOMPARE(dialog->options().instance.value_or(-1), 1);
                dialog->reject();
            }
        });
        const int files = QDir(m_dir.path()).entryList(QDir::Files).size();
        b.window.exportAction()->trigger();
        QTRY_COMPARE(cancel.answered(), 1);
        QCOMPARE(cancelledProposal, stem + "profile.json");
        QCOMPARE(QDir(m_dir.path()).entryList(QDir::Files).size(), files);
    }

    void browseChoosesTheFile()
    {
        Bench b;
        b.window.connectionPanel()->setSensorId("SN-B");
        calibrate(b.window, kHmc);
        if (QTest::currentTestFailed())
            return;
        QPointer<ExportDialog> exportDialog;
        QString sentence;
        guitest::DialogAnswerer answer([&](QWidget* w) {
            if (auto* dialog = qobject_cast<ExportDialog*>(w)) {
                exportDialog = dialog;
                dialog->findChild<QRadioButton*>("target-c-header")->click();
                // Browse opens a file dialog of its own: clicked once this answer returns.
                QTimer::singleShot(0, dialog,
                                   [dialog] { guitest::button(dialog, "browse")->click(); });
            } else if (auto* files = qobject_cast<QFileDialog*>(w)) {
                QTimer::singleShot(300, files, [&, files] {
                    auto* name = files->findChild<QLineEdit*>("fileNameEdit");
                    QVERIFY(name);
                    name->setText(m_dir.filePath("firmware")); // no extension typed
                    static_cast<QDialog*>(files)->accept();
                    QTimer::singleShot(100, exportDialog, [&] {
                        QCOMPARE(exportDialog->path(), m_dir.filePath("firmware.h"));
                        guitest::button(exportDialog, "export")->click();
                    });
                });
            } else if (auto* box = qobject_cast<QMessageBox*>(w)) {
                sentence = box->text();
                box->accept();
            }
        });
        b.window.exportAction()->trigger();
        QTRY_COMPARE(answer.answered(), 3);
        QVERIFY(QFile::exists(m_dir.filePath("firmware.h")));
        QVERIFY2(sentence.startsWith("Written firmware.h for your own firmware; #include it"),
                 qPrintable(sentence));
    }
};

QTEST_MAIN(TestGuiResults)
#include "tst_gui_results.moc"
