// The 3-D view of the samples, through the real window: offscreen, from a recording and from
// the simulated magnetometer; and `magbench --tab` with a tab that does not exist.
#include "GuiTestSupport.h"
#include "TestSupport.h"

#include "CloudView.h"
#include "MainWindow.h"

#include "io/RecordingCsv.h"

#include <QComboBox>
#include <QDir>
#include <QImage>
#include <QPalette>
#include <QRegularExpression>
#include <QTest>

using namespace magbench;
using namespace guitest;

namespace {

/// The pixels of an image that differ from `background` by more than a little.
int pixelsOtherThan(const QImage& image, const QColor& background)
{
    int n = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - background.red()) + std::abs(c.green() - background.green()) +
                    std::abs(c.blue() - background.blue()) >
                30)
                ++n;
        }
    }
    return n;
}

/// The pixels of the kept samples' blue (as CloudView draws them, full or faint).
int bluePixels(const QImage& image)
{
    int n = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (c.blue() > c.red() + 60 && c.blue() > c.green() + 30)
                ++n;
        }
    }
    return n;
}

QImage picture(QWidget* w)
{
    return w->grab().toImage().convertToFormat(QImage::Format_RGB32);
}

/// The number of samples in a recording, read on its own.
int samplesIn(const QString& path)
{
    QString error;
    const auto r = recordingcsv::read(path, recordingcsv::Reference::Optional, &error);
    return r ? r->size() : -1;
}

} // namespace

class CloudTest : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName("MagBenchTest");
        QCoreApplication::setApplicationName("tst_gui_cloud");
    }
    void init() { freshSettings(); }

    void emptyStateSaysWhatToDo()
    {
        Bench b;
        QVERIFY(b.window.showTab("3-D view"));
        CloudView* cloud = b.window.cloudView();
        QVERIFY(cloud && cloud->isVisible());
        QTest::qWait(100);
        const QImage image = picture(cloud);
        QCOMPARE(cloud->givenSamples(), 0);
        QCOMPARE(cloud->drawnPoints(), 0);
        QVERIFY(cloud->emptyText().contains("Connect a magnetometer or start the simulated one"));
        QCOMPARE(bluePixels(image), 0);
        shoot(*cloud, "cloud-empty.png");
    }

    void aRecordingIsDrawnSampleBySample()
    {
        // The phone recording holds fewer samples than the cap: each is drawn, in each view.
        Bench b;
        calibrate(b.window, kPhone);
        QVERIFY(b.window.showTab("3-D view"));
        CloudView* cloud = b.window.cloudView();
        const int n = samplesIn(kPhone);
        QVERIFY(n > 1000 && n < CloudView::kMaxPoints);
        QTRY_COMPARE(cloud->givenSamples(), n);
        QVERIFY(cloud->hasFit());
        QVERIFY(!cloud->hasNextMove()); // a recording has no next move
        const QImage both = picture(cloud);
        QCOMPARE(cloud->mode(), CloudView::Mode::Both);
        QCOMPARE(cloud->drawnPoints(), 2 * n);
        // Each view has a scale: a round field (the phone's ~50 µT sphere: some µT).
        for (const bool corrected : {false, true}) {
            const QString scale = cloud->scaleText(corrected);
            QVERIFY2(QRegularExpression("^(1|2|5|10|20|50) µT$").match(scale).hasMatch(),
                     qPrintable(scale));
        }
        const QColor base = cloud->palette().color(QPalette::Base);
        QVERIFY2(pixelsOtherThan(both, base) > 5000,
                 qPrintable(QString::number(pixelsOtherThan(both, base))));
        QVERIFY(bluePixels(both) > 1000);
        cloud->setMode(CloudView::Mode::Raw);
        picture(cloud);
        QCOMPARE(cloud->drawnPoints(), n);
        // The outliers are a few at most on a calibration that passes.
        QVERIFY(cloud->drawnOutliers() < n / 20);
        auto* box = cloud->findChild<QComboBox*>("cloudMode");
        QVERIFY(box && !box->toolTip().isEmpty());
        QCOMPARE(box->currentData().toInt(), static_cast<int>(CloudView::Mode::Raw));
    }

    void aLongRecordingIsThinnedToTheCap()
    {
        Bench b;
        calibrate(b.window, kHmc);
        QVERIFY(b.window.showTab("3-D view"));
        CloudView* cloud = b.window.cloudView();
        const int n = samplesIn(kHmc);
        QVERIFY(n > CloudView::kMaxPoints);
        QTRY_COMPARE(cloud->givenSamples(), n);
        QCOMPARE(cloud->shownSamples(), CloudView::kMaxPoints);
        cloud->setMode(CloudView::Mode::Corrected);
        picture(cloud);
        QCOMPARE(cloud->drawnPoints(), CloudView::kMaxPoints);
    }

    void dragTurnsItAndTheKeyBringsItBack()
    {
        Bench b;
        calibrate(b.window, kPhone);
        QVERIFY(b.window.showTab("3-D view"));
        CloudView* cloud = b.window.cloudView();
        QTRY_VERIFY(cloud->givenSamples() > 0);
        QTest::qWait(100); // what the refresh gives is taken
        const QImage first = picture(cloud);
        QVERIFY(!cloud->rotated());
        const QPoint from = cloud->rect().center();
        QTest::mousePress(cloud, Qt::LeftButton, {}, from);
        for (int i = 1; i <= 8; ++i)
            QTest::mouseMove(cloud, from + QPoint(10 * i, 4 * i));
        QTest::mouseRelease(cloud, Qt::LeftButton, {}, from + QPoint(80, 32));
        QVERIFY(cloud->rotated());
        const QImage turned = picture(cloud);
        QVERIFY(turned != first);
        shoot(*cloud, "cloud-turned.png");
        QTest::keyClick(cloud, Qt::Key_R);
        QVERIFY(!cloud->rotated());
        QCOMPARE(picture(cloud), first);
        // Home does it too.
        QTest::mousePress(cloud, Qt::LeftButton, {}, from);
        QTest::mouseMove(cloud, from + QPoint(-40, 25));
        QTest::mouseRelease(cloud, Qt::LeftButton, {}, from + QPoint(-40, 25));
        QVERIFY(picture(cloud) != first);
        QTest::keyClick(cloud, Qt::Key_Home);
        QCOMPARE(picture(cloud), first);
    }

    void followsADarkPalette()
    {
        const QPalette before = QApplication::palette();
        QApplication::setPalette(guitest::darkPalette());
        {
            Bench b;
            calibrate(b.window, kPhone);
            QVERIFY(b.window.showTab("3-D view"));
            CloudView* cloud = b.window.cloudView();
            QTRY_VERIFY(cloud->givenSamples() > 0);
            QTest::qWait(100);
            const QImage image = picture(cloud);
            // The background (a corner under the controls, and the middle of the bottom edge).
            for (const QPoint at :
                 {QPoint(image.width() - 3, image.height() - 3), QPoint(3, image.height() - 3)})
                QVERIFY2(image.pixelColor(at).lightness() < 60,
                         qPrintable(image.pixelColor(at).name()));
            QVERIFY(bluePixels(image) > 1000);
            QVERIFY(pixelsOtherThan(image, QColor(28, 28, 30)) > 5000);
            shoot(*cloud, "cloud-dark.png");
            shoot(b.window, "window-cloud-dark.png");
        }
        QApplication::setPalette(before);
    }

    void theLiveSessionWithItsNextMove()
    {
        Bench b(QSize(1024, 640));
        QVERIFY(b.window.showTab("3-D view"));
        CloudView* cloud = b.window.cloudView();
        b.window.startSimulated();
        QTRY_VERIFY_WITH_TIMEOUT(b.controller.collection().fit().has_value() && cloud->hasFit(),
                                 30000);
        QTRY_VERIFY(cloud->hasNextMove());
        QVERIFY(cloud->givenSamples() > 0);
        shoot(b.window, "window-cloud-live.png");
        shoot(*cloud, "cloud-live.png");
        // Stopped, the samples stand still: each one kept is drawn, and there is no next move.
        QVERIFY(b.window.finishNow());
        const int kept = b.controller.collection().accepted();
        QTRY_COMPARE(cloud->givenSamples(), kept);
        QTRY_VERIFY(!cloud->hasNextMove());
        cloud->setMode(CloudView::Mode::Raw);
        picture(cloud);
        QCOMPARE(cloud->drawnPoints(), std::min(kept, CloudView::kMaxPoints));
    }

    void anUnknownTabIsAnError()
    {
        const auto r = testsupport::run(QStringLiteral(MAGBENCH_GUI),
                                        {"--tab", "No such tab", "--quit-after", "5"});
        QVERIFY(!r.crashed);
        QCOMPARE(r.code, 2);
        const QString err = QString::fromUtf8(r.err);
        QVERIFY2(err.contains("No such tab") && err.contains("3-D view") &&
                     err.contains("Fit result") && err.contains("Raw axes"),
                 qPrintable(err));
        // A tab that exists is shown (any case), and the picture taken.
        QDir dir(QDir::tempPath());
        const QString shot = dir.filePath("tst_gui_cloud_tab.png");
        QFile::remove(shot);
        const auto ok = testsupport::run(
            QStringLiteral(MAGBENCH_GUI),
            {"--tab", "3-d VIEW", "--quit-after", "1", "--size", "1024x640", "--screenshot", shot});
        QCOMPARE(ok.code, 0);
        QVERIFY(QImage(shot).size() == QSize(1024, 640));
        QFile::remove(shot);
    }

    void aDialogIsOpenedAndPictured()
    {
        // --dialog opens one of the Help pages (or the export) before the picture, which is of
        // the dialog; an unknown one lists those there are.
        const auto bad = testsupport::run(QStringLiteral(MAGBENCH_GUI),
                                          {"--dialog", "nope", "--quit-after", "5"});
        QCOMPARE(bad.code, 2);
        QVERIFY2(QString::fromUtf8(bad.err).contains("guide, gates, shortcuts, about, export"),
                 bad.err.constData());
        const QString shot = QDir(QDir::tempPath()).filePath("tst_gui_cloud_dialog.png");
        QFile::remove(shot);
        const auto ok = testsupport::run(QStringLiteral(MAGBENCH_GUI),
                                         {"--dialog", "about", "--quit-after", "1.5", "--size",
                                          "1280x820", "--screenshot", shot});
        QCOMPARE(ok.code, 0);
        const QImage about(shot);
        QVERIFY(!about.isNull());
        QVERIFY2(about.size() != QSize(1280, 820), "the window, not the dialog, was pictured");
        QFile::remove(shot);
    }
};

QTEST_MAIN(CloudTest)
#include "tst_gui_cloud.moc"
