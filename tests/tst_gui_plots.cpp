#include "GuiTestSupport.h"

#include "CertificatePlots.h"
#include "CoverageMap.h"
#include "CoveragePanel.h"
#include "LivePlot.h"
#include "MainWindow.h"

#include "analysis/AttitudeShake.h"
#include "calibration/CollectionSession.h"
#include "io/RecordingCsv.h"

#include <QAction>
#include <QComboBox>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QGraphicsView>
#include <QProgressBar>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace magbench;
using namespace guitest;

namespace {

/// The texts Qt Charts drew in a plot's scene (tick labels, titles, legend).
QStringList drawnTexts(LivePlot* plot)
{
    QStringList out;
    auto* view = plot->findChild<QGraphicsView*>();
    for (QGraphicsItem* item : view->scene()->items()) {
        if (auto* t = dynamic_cast<QGraphicsTextItem*>(item); t && t->isVisible())
            out << t->toPlainText();
    }
    return out;
}

/// Why the ticks are not round ticks over [lo, hi], or empty: at least two, evenly 1, 2, 2.5 or
/// 5 × 10ⁿ apart, each a whole number of steps, all inside the range.
QString notRound(const std::vector<double>& ticks, double lo, double hi)
{
    if (ticks.size() < 2)
        return QString("%1 ticks over %2 … %3").arg(ticks.size()).arg(lo).arg(hi);
    const double step = ticks[1] - ticks[0];
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    bool nice = false;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        nice = nice || std::abs(mantissa - m) < 1e-6;
    if (!nice)
        return QString("step %1").arg(step, 0, 'g', 12);
    for (std::size_t i = 0; i < ticks.size(); ++i) {
        const double k = ticks[i] / step;
        if (std::abs(k - std::round(k)) > 1e-6)
            return QString("tick %1 is not a multiple of %2").arg(ticks[i], 0, 'g', 12).arg(step);
        if (i > 0 && std::abs(ticks[i] - ticks[i - 1] - step) > 1e-9 * std::abs(step) * 1e3)
            return QString("uneven ticks");
        if (ticks[i] < lo - 1e-9 * std::abs(step) || ticks[i] > hi + 1e-9 * std::abs(step))
            return QString("tick %1 outside %2 … %3").arg(ticks[i]).arg(lo).arg(hi);
    }
    return QString();
}

/// Every tick value of a plot's y axis is among the texts drawn.
QString labelsMissing(LivePlot* plot)
{
    const QStringList drawn = drawnTexts(plot);
    const std::vector<double> t = plot->yTicks();
    const double step = t.size() > 1 ? t[1] - t[0] : 1.0;
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    QStringList missing;
    for (double v : t) {
        const QString text = QString::number(v, 'f', decimals);
        if (!drawn.contains(text) && !drawn.contains(QString(text).replace('-', QChar(0x2212))))
            missing << text;
    }
    return missing.isEmpty() ? QString()
                             : QString("%1 not in %2").arg(missing.join(", "), drawn.join(" | "));
}

QAction* unitAction(MainWindow& w, const QString& key)
{
    return w.findChild<QAction*>("actionUnit_" + key);
}

} // namespace

/// The plots and the coverage map read at a glance: round ticks, the unit said and chosen, what
/// to do when there is nothing to draw, the residual at its own scale, a map with its legend.
class TestGuiPlots : public QObject
{
    Q_OBJECT

    QTemporaryDir m_data;

private Q_SLOTS:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName("MagBenchTestPlots");
        qputenv("XDG_DATA_HOME", m_data.path().toUtf8());
    }
    void init() { freshSettings(); }

    void niceTicksAreRound_data()
    {
        QTest::addColumn<double>("lo");
        QTest::addColumn<double>("hi");
        QTest::addColumn<int>("target");
        QTest::newRow("52637.6–52641.3") << 52637.6 << 52641.3 << 5;
        QTest::newRow("0–0.003") << 0.0 << 0.003 << 4;
        QTest::newRow("48000–56000") << 48000.0 << 56000.0 << 6;
        QTest::newRow("−3…+7") << -3.0 << 7.0 << 5;
        QTest::newRow("µT 52.6376–52.6413") << 52.6376 << 52.6413 << 5;
        QTest::newRow("time 2.7454–32.7454") << 2.7454 << 32.7454 << 6;
    }
    void niceTicksAreRound()
    {
        QFETCH(double, lo);
        QFETCH(double, hi);
        QFETCH(int, target);
        double step = 0;
        const std::vector<double> ticks = certificate::niceTicks(lo, hi, target, &step);
        QCOMPARE(notRound(ticks, lo, hi), QString());
        QVERIFY2(std::abs(static_cast<int>(ticks.size()) - target) <= target, "about the target");
    }

    void aPlotsTicksAreRound_data()
    {
        QTest::addColumn<double>("lo"); // nT
        QTest::addColumn<double>("hi");
        QTest::addColumn<QString>("unit");
        for (const QString u : {"nT", "uT"}) {
            QTest::addRow("52637.6–52641.3 %s", qPrintable(u)) << 52637.6 << 52641.3 << u;
            QTest::addRow("0–0.003 %s", qPrintable(u)) << 0.0 << 0.003 << u;
            QTest::addRow("48000–56000 %s", qPrintable(u)) << 48000.0 << 56000.0 << u;
            QTest::addRow("−3…+7 %s", qPrintable(u)) << -3.0 << 7.0 << u;
        }
    }
    void aPlotsTicksAreRound()
    {
        QFETCH(double, lo);
        QFETCH(double, hi);
        QFETCH(QString, unit);
        LivePlot plot("|B|", QString());
        plot.setUnitAxis(Qt::Vertical, "|B|");
        const int s = plot.addSeries("a", Qt::red);
        plot.resize(600, 320);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        plot.setDisplayUnit(*display::parse(unit));
        plot.setXRange(2.7454, 32.7454);
        plot.setPoints(s, {{2.7454, lo}, {17.0, (lo + hi) / 2}, {32.7454, hi}});
        QTest::qWait(50);
        const double f = display::perNt(*display::parse(unit));
        // y follows the data (a little room about it), the ticks are round within it.
        QVERIFY(plot.yMin() <= lo * f && plot.yMax() >= hi * f);
        QVERIFY(plot.yMax() - plot.yMin() < 1.5 * (hi - lo) * f);
        QCOMPARE(notRound(plot.yTicks(), plot.yMin(), plot.yMax()), QString());
        QCOMPARE(notRound(plot.xTicks(), plot.xMin(), plot.xMax()), QString());
        QVERIFY(plot.yTicks().size() >= 3 && plot.yTicks().size() <= 9);
        // And they are what the chart draws.
        QCOMPARE(labelsMissing(&plot), QString());
        QVERIFY(
            plot.yTitle().endsWith(QString("(%1)").arg(display::symbol(*display::parse(unit)))));
    }

    void theUnitIsChosenShownAndRemembered()
    {
        {
            Bench b;
            QCOMPARE(b.window.displayUnit(), DisplayUnit::NanoTesla);
            QVERIFY(unitAction(b.window, "nT")->isChecked());
            QCOMPARE(b.window.fieldPlot()->yTitle(), QString("|B| (nT)"));
            b.window.startSimulated();
            QTRY_VERIFY_WITH_TIMEOUT(b.window.fieldPlot()->pointCount(0) > 10, 10000);
            const double ntMax = b.window.fieldPlot()->yMax();
            QVERIFY(ntMax > 40000); // the simulated bench is a 50 000 nT field
            QSignalSpy changed(&b.window, &MainWindow::displayUnitChanged);
            unitAction(b.window, "uT")->trigger(); // View → Units → µT
            QCOMPARE(changed.size(), 1);
            QCOMPARE(changed.at(0).at(0).value<DisplayUnit>(), DisplayUnit::MicroTesla);
            QCOMPARE(b.window.displayUnit(), DisplayUnit::MicroTesla);
            QVERIFY(unitAction(b.window, "uT")->isChecked());
            QVERIFY(!unitAction(b.window, "nT")->isChecked());
            for (LivePlot* p : {b.window.fieldPlot(), b.window.shakePlot(), b.window.axesPlot(),
                                b.window.fieldResidualPlot()})
                QVERIFY2(p->yTitle().contains(QString::fromUtf8("µT")), qPrintable(p->yTitle()));
            QVERIFY(b.window.residualPlot()->xTitle().endsWith(QString::fromUtf8("(µT)")));
            // 50 000 nT reads 50 µT: the same data, a thousandth of the numbers.
            const double uTMax = b.window.fieldPlot()->yMax();
            QVERIFY2(uTMax > 40 && uTMax < 100, qPrintable(QString::number(uTMax)));
            QCOMPARE(notRound(b.window.fieldPlot()->yTicks(), b.window.fieldPlot()->yMin(), uTMax),
                     QString());
            QCOMPARE(QSettings().value("display/unit").toString(), QString("uT"));
            unitAction(b.window, "mG")->trigger();
            QVERIFY(b.window.fieldPlot()->yTitle().endsWith("(mG)"));
            QVERIFY(b.window.fieldPlot()->yMax() > 400 && b.window.fieldPlot()->yMax() < 1000);
        }
        Bench again; // remembered
        QCOMPARE(again.window.displayUnit(), DisplayUnit::MilliGauss);
        QVERIFY(again.window.fieldPlot()->yTitle().endsWith("(mG)"));
        QVERIFY(unitAction(again.window, "mG")->isChecked());
    }

    void everyPlotSaysWhatToDoBeforeData()
    {
        Bench b;
        const QList<LivePlot*> plots = {b.window.fieldPlot(), b.window.fieldResidualPlot(),
                                        b.window.shakePlot(), b.window.axesPlot(),
                                        b.window.residualPlot()};
        for (LivePlot* p : plots) {
            QVERIFY2(p->emptyTextShown(), qPrintable(p->title()));
            QVERIFY(p->emptyText().startsWith("Connect a magnetometer or start the simulated one"));
            QVERIFY(!p->hasPoints());
        }
        shoot(b.window, "empty-window.png");
        b.window.startSimulated();
        // Data comes: the field plot draws, and the strip waits for a fit with its own words.
        QTRY_VERIFY_WITH_TIMEOUT(!b.window.fieldPlot()->emptyTextShown(), 10000);
        QVERIFY(b.window.fieldPlot()->hasPoints());
        QVERIFY(!b.window.shakePlot()->emptyTextShown());
        if (!b.window.fieldResidualPlot()->hasPoints())
            QVERIFY(b.window.fieldResidualPlot()->emptyText().contains("after the first fit"));
        QTRY_VERIFY_WITH_TIMEOUT(!b.window.fieldResidualPlot()->emptyTextShown(), 60000);
        // Tick labels are drawn, not "…" (a chart shown again lays its axes out again).
        QTest::qWait(200);
        QCOMPARE(labelsMissing(b.window.fieldPlot()), QString());
        QCOMPARE(labelsMissing(b.window.fieldResidualPlot()), QString());
    }

    void theResidualStripShowsTheFitAtItsOwnScale()
    {
        Bench b({1024, 640});
        collectToPass(b);
        LivePlot* field = b.window.fieldPlot();
        LivePlot* strip = b.window.fieldResidualPlot();
        QTRY_VERIFY_WITH_TIMEOUT(strip->pointCount(1) > 10, 5000);
        QCOMPARE(field->seriesPenStyle(2), Qt::DashLine); // the reference, visibly dashed
        QVERIFY(field->seriesName(2).contains("reference"));
        const double rms = b.controller.collection().fit()->fit.residualRms;
        const double stripSpan = strip->yMax() - strip->yMin();
        // About the reference (0), within a few residuals, and far finer than |B|'s axis.
        QVERIFY(strip->yMin() < 0 && strip->yMax() > 0);
        QVERIFY2(stripSpan < 25 * rms, qPrintable(QString("%1 vs rms %2").arg(stripSpan).arg(rms)));
        QVERIFY(stripSpan < (field->yMax() - field->yMin()) / 10);
        QCOMPARE(notRound(strip->yTicks(), strip->yMin(), strip->yMax()), QString());
        // Every chart of the window has round ticks.
        for (LivePlot* p : b.window.findChildren<LivePlot*>()) {
            if (!p->hasPoints())
                continue;
            QCOMPARE(notRound(p->yTicks(), p->yMin(), p->yMax()), QString());
            QCOMPARE(notRound(p->xTicks(), p->xMin(), p->xMax()), QString());
        }
        b.window.showTab("Field and shake");
        shoot(b.window, "field-strip-1024x640.png");
        b.window.resize(1280, 820);
        shoot(b.window, "field-strip-default.png");
        shoot(*b.window.coveragePanel(), "map-legend.png");
    }

    void aRecordingWithoutTimeIsPlottedBySample()
    {
        Bench b;
        auto* span = b.window.findChild<QComboBox*>("plotSpan");
        QTRY_VERIFY(span->isHidden()); // no stream yet: nothing to span
        b.window.startSimulated();
        QTRY_VERIFY_WITH_TIMEOUT(b.window.fieldPlot()->hasPoints(), 10000);
        QCOMPARE(b.window.fieldPlot()->xTitle(), QString("time (s)"));
        QTRY_VERIFY(!span->isHidden()); // the live stream over time: the span acts
        b.window.showTab("Fit result");
        QTRY_VERIFY(span->isHidden()); // nothing there over time
        b.window.showTab("Raw axes");
        QTRY_VERIFY(!span->isHidden());
        b.window.showTab("Field and shake");
        calibrate(b.window, kPhone); // x, y, z in µT, no time column
        QTRY_COMPARE(b.window.fieldPlot()->xTitle(), QString("sample"));
        QCOMPARE(b.window.shakePlot()->xTitle(), QString("sample"));
        QCOMPARE(b.window.axesPlot()->xTitle(), QString("sample"));
        QVERIFY(span->isHidden()); // a recording is shown whole
        // Its shake figure is that of all its samples, as the certificate and the CLI give it
        // (to the float the plots keep the samples in).
        {
            QString error;
            const auto profile = b.window.currentProfile(&error);
            const auto rec = recordingcsv::read(kPhone, recordingcsv::Reference::Optional, &error);
            QVERIFY(profile && rec);
            std::vector<Eigen::Vector3d> raw;
            for (const auto& y : rec->output)
                raw.push_back(y * profile->inputNtPerUnit);
            const ShakeFigure want = shake::attitude(raw, profile->correction, 1.0);
            QTRY_VERIFY(b.window.shakeFigure().valid());
            const ShakeFigure& got = b.window.shakeFigure();
            QVERIFY2(std::abs(got.rawNt - want.rawNt) <= 1e-3 * want.rawNt,
                     qPrintable(QString("%1 vs %2").arg(got.rawNt).arg(want.rawNt)));
            QVERIFY(std::abs(*got.correctedNt - *want.correctedNt) <= 1e-3 * *want.correctedNt);
        }
        QVERIFY(b.window.fieldPlot()->xMin() < 1.0);
        // The phone's 600 µT raw |B| and its corrected one: the strip shows the residual.
        QTRY_VERIFY(b.window.fieldResidualPlot()->hasPoints());
        LivePlot* strip = b.window.fieldResidualPlot();
        QVERIFY(strip->yMax() - strip->yMin() <
                (b.window.fieldPlot()->yMax() - b.window.fieldPlot()->yMin()) / 20);
        b.window.restart(); // back to the live view: over time again
        QTRY_COMPARE(b.window.fieldPlot()->xTitle(), QString("time (s)"));
    }

    void theCoverageMapExplainsItself()
    {
        Bench b;
        CoveragePanel* panel = b.window.coveragePanel();
        const auto legend = panel->legend();
        QCOMPARE(legend.size(), std::size_t(3));
        QCOMPARE(legend[0].text, QString("empty"));
        QVERIFY(legend[1].text == "one sample" || legend[1].text.endsWith("samples"));
        QCOMPARE(legend[2].text, QString("covered"));
        // The same colours as the cells, and drawn where it says.
        const CoverageMapStyle style = CoverageMapStyle::fromPalette(panel->palette());
        QCOMPARE(legend[0].colour, style.empty);
        QCOMPARE(legend[1].colour, style.thin);
        QCOMPARE(legend[2].colour, style.filled);
        const QImage shot = panel->grab().toImage();
        const qreal dpr = shot.devicePixelRatio();
        for (const auto& e : legend) {
            QVERIFY(panel->rect().contains(e.swatch));
            QVERIFY(!e.swatch.intersects(panel->mapArea()));
            QCOMPARE(shot.pixelColor((QPointF(e.swatch.center()) * dpr).toPoint()).rgb(),
                     e.colour.rgb());
        }
        const QStringList axes = panel->axisLabels();
        for (const char* a : {"+x", "+y", "−x", "−y", "90°", "−90°"})
            QVERIFY2(axes.contains(QString::fromUtf8(a)), a);
        // Step 4 says what the map draws.
        const QString step4 = CollectionSession::steps()[3].instruction;
        QVERIFY(!step4.contains("arrow"));
        QVERIFY(step4.contains("ring"));
        // The next-move ring: whole inside the map, never over the coverage bar.
        b.window.startSimulated();
        QTRY_VERIFY_WITH_TIMEOUT(panel->hasNextMove(), 20000);
        auto* bar = panel->findChild<QProgressBar*>();
        for (int i = 0; i < 20; ++i) {
            QTest::qWait(100);
            if (!panel->hasNextMove())
                continue;
            const QRectF ring = panel->nextMoveRing();
            QVERIFY2(QRectF(panel->mapArea()).contains(ring), "the ring is inside the map");
            QVERIFY(ring.bottom() < bar->geometry().top());
            QVERIFY(ring.left() >= 0 && ring.right() <= panel->width());
        }
        shoot(*panel, "map-live.png");
    }

    void theDarkPaletteShots()
    {
        const QPalette light = QApplication::palette();
        const QPalette dark = guitest::darkPalette();
        QApplication::setPalette(dark);
        {
            Bench b({1024, 640});
            // Empty, the plots are dark too.
            const QImage empty = b.window.grab().toImage();
            LivePlot* f = b.window.fieldPlot();
            QVERIFY(empty.pixelColor(f->mapTo(&b.window, f->rect().center())).lightness() < 80);
            shoot(b.window, "dark-empty.png");
            b.window.startSimulated();
            QTRY_VERIFY_WITH_TIMEOUT(b.window.fieldResidualPlot()->hasPoints(), 60000);
            QTest::qWait(300);
            shoot(b.window, "dark-field.png");
        }
        QApplication::setPalette(light);
    }
};

QTEST_MAIN(TestGuiPlots)
#include "tst_gui_plots.moc"
