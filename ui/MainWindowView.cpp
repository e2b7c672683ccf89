// How the plots read and what they draw: the display unit, the empty states, the x axis, the
// span selector, the traces of the live stream or the recording on show; and the fit on show
// (the result panel, the gates, the residual histogram, the 3-D cloud).
#include "MainWindow.h"

#include "analysis/CloudPoints.h"
#include "analysis/ShakeAnalysis.h"
#include "calibration/ModelChoice.h"
#include "io/Language.h"

#include "CloudView.h"
#include "GatesPanel.h"
#include "LivePlot.h"
#include "ResultPanel.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QDateTime>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>

#include <limits>

namespace magbench {

void MainWindow::buildViewMenu()
{
    // Before Help, which stays last as on every desktop.
    QAction* before = nullptr;
    for (QAction* a : menuBar()->actions()) {
        if (a->menu() && a->text() == tr("&Help"))
            before = a;
    }
    auto* view = new QMenu(tr("&View"), this);
    menuBar()->insertMenu(before, view);
    auto* units = view->addMenu(tr("&Units"));
    units->setToolTip(tr("The unit fields are shown in; files and profiles stay in nT"));
    units->setToolTipsVisible(true);
    auto* group = new QActionGroup(this);
    group->setExclusive(true);
    for (DisplayUnit u :
         {DisplayUnit::NanoTesla, DisplayUnit::MicroTesla, DisplayUnit::MilliGauss}) {
        QAction* a = units->addAction(display::symbol(u));
        a->setObjectName(QStringLiteral("actionUnit_") + display::key(u));
        a->setCheckable(true);
        a->setData(static_cast<int>(u));
        a->setToolTip(tr("Show fields in %1 (1 %1 = %2 nT)")
                          .arg(display::symbol(u))
                          .arg(1.0 / display::perNt(u), 0, 'g', 4));
        group->addAction(a);
        connect(a, &QAction::triggered, this, [this, u] { setDisplayUnit(u); });
    }
    m_unit = display::parse(QSettings().value("display/unit").toString())
                 .value_or(DisplayUnit::NanoTesla);
    applyDisplayUnit();
    buildLanguageMenu(view);
}

void MainWindow::buildLanguageMenu(QMenu* view)
{
    // Each language named in itself, so that it can be found whatever the window speaks now.
    auto* languages = view->addMenu(tr("&Language"));
    languages->setObjectName(QStringLiteral("menuLanguage"));
    languages->setToolTip(
        tr("The language of the window and the certificate, from the next start"));
    languages->setToolTipsVisible(true);
    auto* group = new QActionGroup(this);
    group->setExclusive(true);
    for (const QString& lang : language::available()) {
        QAction* a = languages->addAction(language::nativeName(lang));
        a->setObjectName(QStringLiteral("actionLanguage_") + lang);
        a->setCheckable(true);
        a->setChecked(lang == language::current());
        a->setToolTip(tr("Use %1 from the next start of MagBench").arg(language::nativeName(lang)));
        group->addAction(a);
        connect(a, &QAction::triggered, this, [this, lang] { chooseLanguage(lang); });
    }
}

void MainWindow::chooseLanguage(const QString& lang)
{
    QSettings().setValue("view/language", lang);
    if (lang == language::current())
        return;
    // Widgets keep the texts they were built with: the new language comes with the next start,
    // so that nothing collected now is lost to a restart.
    statusBar()->showMessage(
        tr("%1 will be used from the next start of MagBench.").arg(language::nativeName(lang)),
        10000);
}

void MainWindow::setDisplayUnit(DisplayUnit unit)
{
    if (unit == m_unit)
        return;
    m_unit = unit;
    QSettings().setValue("display/unit", display::key(unit));
    applyDisplayUnit();
    Q_EMIT displayUnitChanged(unit);
}

void MainWindow::applyDisplayUnit()
{
    for (LivePlot* p : findChildren<LivePlot*>())
        p->setDisplayUnit(m_unit);
    if (m_result)
        m_result->setDisplayUnit(m_unit);
    // The shake legend's figures, again in the unit: drawn anew even if nothing else moved.
    m_shakeAtMs = -1;
    m_plotted.reset();
    for (QAction* a : findChildren<QAction*>()) {
        if (a->objectName().startsWith(QLatin1String("actionUnit_")))
            a->setChecked(a->data().toInt() == static_cast<int>(m_unit));
    }
}

void MainWindow::updatePlotChrome()
{
    // The shake figure left out by the once-a-second throttle, drawn once the second is over
    // (a stream that stops would otherwise never show its last second).
    if (m_shakeStale && QDateTime::currentMSecsSinceEpoch() - m_shakeAtMs >= 1000)
        m_plotted.reset();
    // Before anything is connected the plots say what to do; once connected, what they wait for.
    const LinkState link = m_controller.session().link().state();
    const bool linked = m_controller.source() != BenchController::Source::None &&
                        (portOpen(link) || m_controller.reconnectingNow());
    const QString connect = tr("Connect a magnetometer or start the simulated one "
                               "(Device → Simulated magnetometer, Ctrl+M).");
    const bool waiting = linked || shownRun();
    // A recording on show waits for nothing: an empty plot of it says what it lacks.
    const QString empty = linked       ? tr("Connected: waiting for the first samples…")
                          : shownRun() ? tr("The recording on show has no samples to plot here.")
                                       : connect;
    for (LivePlot* p : {m_field, m_xyz})
        p->setEmptyText(empty);
    m_shake->setEmptyText(!linked && shownRun()
                              ? tr("No shake error: the recording on show has no pairs of "
                                   "samples a 1° turn apart.")
                              : empty);
    m_fieldResidual->setEmptyText(
        waiting ? tr("The corrected field less the reference shows here after the first fit.")
                : connect);
    m_residuals->setEmptyText(
        waiting ? tr("The residuals of the fit show here after the first fit.") : connect);

    // A recording without a time column is plotted by sample number, and says so.
    if (shownRun() && shownRun() != m_xAxisFor) {
        m_xAxisFor = shownRun();
        const std::vector<double>& t = shownRun()->recording.time;
        bool indexOnly = true; // the reader numbers the samples when there is no time column
        for (std::size_t i = 0; indexOnly && i < t.size(); ++i)
            indexOnly = t[i] == static_cast<double>(i);
        m_xAxisTimed = !indexOnly && t.size() > 1;
    } else if (!shownRun()) {
        m_xAxisFor = nullptr;
        m_xAxisTimed = true;
    }
    for (LivePlot* p : {m_field, m_shake, m_xyz}) // the strip under |B| shares its x axis
        p->setXLabel(m_xAxisTimed ? tr("time (s)") : tr("sample"));

    // The span acts on the live stream's plots over time, nowhere else (nor before a stream).
    QWidget* tab = m_tabs ? m_tabs->currentWidget() : nullptr;
    const bool timeTab = tab && (tab == m_xyz || tab->isAncestorOf(m_field));
    m_span->setVisible(linked && !shownRun() && timeTab);
}

void MainWindow::plot(const LiveTraces& traces, double t0, double t1, double reference)
{
    const int cols = m_field->columns();
    const PlotKey key{&traces, traces.revision(), t0, t1, reference, cols, m_xyz->isVisible()};
    if (m_plotted == key)
        return;
    m_plotted = key;
    for (LivePlot* p : {m_field, m_fieldResidual, m_shake, m_xyz})
        p->setXRange(t0, std::max(t1, t0 + 1.0));
    m_field->setPoints(m_rawSeries, traces.decimate(LiveTraces::Raw, t0, t1, cols));
    std::vector<QPointF> corrected = traces.decimate(LiveTraces::Corrected, t0, t1, cols);
    m_field->setPoints(m_correctedSeries, corrected);
    plotShake(traces, t0, t1, cols);
    m_field->setPoints(m_referenceSeries,
                       traces.corrected() && reference > 0.0
                           ? std::vector<QPointF>{QPointF(t0, reference), QPointF(t1, reference)}
                           : std::vector<QPointF>{});
    // Under it, the corrected |B| less the reference at its own scale: nT where |B| is µT.
    const bool residual = traces.corrected() && reference > 0.0;
    for (QPointF& p : corrected)
        p.ry() -= reference;
    m_fieldResidual->setPoints(m_fieldResidualSeries,
                               residual ? corrected : std::vector<QPointF>{});
    m_fieldResidual->setPoints(m_fieldResidualZero,
                               residual ? std::vector<QPointF>{QPointF(t0, 0.0), QPointF(t1, 0.0)}
                                        : std::vector<QPointF>{});
    if (key.axes) { // a hidden tab costs nothing
        m_xyz->setPoints(m_x, traces.decimate(LiveTraces::X, t0, t1, cols));
        m_xyz->setPoints(m_y, traces.decimate(LiveTraces::Y, t0, t1, cols));
        m_xyz->setPoints(m_z, traces.decimate(LiveTraces::Z, t0, t1, cols));
    }
}

void MainWindow::plotShake(const LiveTraces& traces, double t0, double t1, int columns)
{
    // Once a second is plenty for a growing stream; a new stream, span or correction is shown
    // at once, and what a throttled call left out is drawn by the next refresh (shakeStale).
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    const double span = t1 - t0;
    if (&traces == m_shakeTraces && traces.corrected() == m_shakeCorrected && m_shakeAtMs >= 0 &&
        span == m_shakeSpan && now - m_shakeAtMs < 1000) {
        m_shakeStale = true;
        return;
    }
    m_shakeTraces = &traces;
    m_shakeCorrected = traces.corrected();
    m_shakeSpan = span;
    m_shakeAtMs = now;
    m_shakeStale = false;
    std::vector<QPointF> raw, corrected;
    // A recording is shown whole, and once: its figure is that of all its samples, as its
    // certificate and `magbench-cli shake` give it.
    m_shakeFigure =
        shownRun() ? traces.shake(t0, t1, 1.0, columns, &raw, &corrected,
                                  std::numeric_limits<std::size_t>::max(), shake::kModelSamples)
                   : traces.shake(t0, t1, 1.0, columns, &raw, &corrected);
    m_shake->setPoints(m_rawShake, raw);
    m_shake->setPoints(m_correctedShake, corrected);
    // The legend gives the figures: the largest of each, and how much smaller corrected is; of
    // the whole session once it is final (its certificate's), else of what is plotted.
    updateSessionShake();
    const ShakeFigure& f = shakeFigure();
    auto shown = [this](double nt) {
        const double v = display::fromNt(nt, m_unit);
        return QStringLiteral("%1 %2").arg(QString::number(v, 'g', v < 10.0 ? 2 : 3),
                                           display::symbol(m_unit));
    };
    const QString rawName = f.valid() ? tr("raw: up to %1").arg(shown(f.rawNt))
                                      : tr("raw (no pairs of samples a 1° turn apart yet)");
    if (m_shake->seriesName(m_rawShake) != rawName)
        m_shake->setSeriesName(m_rawShake, rawName);
    QString correctedName = m_correctedLabel;
    if (f.correctedNt) {
        correctedName += tr(": up to %1").arg(shown(*f.correctedNt));
        if (f.ratio && !f.enoughPairs())
            correctedName +=
                tr(" (only %n pair(s): too few for a ratio)", "", static_cast<int>(f.pairs));
        else if (f.ratio)
            correctedName += tr(", %1× smaller")
                                 .arg(QString::number(*f.ratio, *f.ratio >= 100.0 ? 'f' : 'g',
                                                      *f.ratio >= 100.0 ? 0 : 3));
    }
    if (m_shake->seriesName(m_correctedShake) != correctedName)
        m_shake->setSeriesName(m_correctedShake, correctedName);
}

// --- the fit on show ---------------------------------------------------------------------

void MainWindow::updateCloud()
{
    if (!m_cloud->isVisible()) // a hidden tab costs nothing
        return;
    const CalibrationResult* fit = currentResult();
    if (shownRun()) {
        m_cloud->setSamples(shownRun()->rawNt);
        m_cloud->setNextDirection(std::nullopt);
        m_cloud->setLiveSample(std::nullopt);
    } else {
        const CollectionSession& c = m_controller.collection();
        m_cloud->setSamples(c.acceptedSamples());
        const bool next = !m_controller.stopped() && !c.finished() && c.accepted() > 0;
        m_cloud->setNextDirection(next ? c.nextDirection() : std::nullopt);
        const auto& stream = m_controller.session().samples();
        const bool live = m_controller.source() != BenchController::Source::None;
        m_cloud->setLiveSample(live && !stream.empty() ? std::optional(stream.back().sample.nt)
                                                       : std::nullopt);
    }
    // A sample the fit did not keep: its corrected |B| off by more than the robust loss's δ, or
    // than three times the fit's rms. A verified profile has no such judgement.
    if (m_verify) {
        const auto reference = shownReference();
        m_cloud->setFit(m_verify->profile.correction,
                        reference ? reference->first : m_verify->profile.referenceFieldNt, 0.0);
    } else if (fit) {
        m_cloud->setFit(fit->fit.correction, fit->fit.fieldNt, outlierThresholdNt(fit->fit));
    } else {
        m_cloud->setFit(std::nullopt, 0.0, 0.0);
    }
}

double MainWindow::plotReference()
{
    // The line the corrected |B| should lie on: the reference when there is one (the verified
    // profile's own when the bench has none), else the magnitude the fit found, and the legend
    // says which.
    const auto reference = shownReference();
    const CalibrationResult* fit = currentResult();
    const double value = reference  ? reference->first
                         : m_verify ? m_verify->profile.referenceFieldNt
                         : fit      ? fit->fit.fieldNt
                                    : 0.0;
    const QString name = reference || m_verify ? tr("reference") : tr("fitted |B| (no reference)");
    if (m_field->seriesName(m_referenceSeries) != name) {
        m_field->setSeriesName(m_referenceSeries, name);
        m_fieldResidual->setTitle(reference || m_verify ? tr("Corrected − reference")
                                                        : tr("Corrected − fitted |B|"));
    }
    return value;
}

const CalibrationResult* MainWindow::currentResult() const
{
    return work().result();
}

void MainWindow::showFit()
{
    if (shownRun()) // the live fit waits until the recording is put away
        return;
    const auto& live = m_controller.collection().fit();
    if (!live)
        return;
    if (!live->ok) {
        m_gates->setGates({}, tr("The fit failed: %1").arg(live->error));
        return;
    }
    showResult(*live, tr("Live collection"), m_controller.stopped());
}

void MainWindow::showResult(const CalibrationResult& result, const QString& source, bool final)
{
    const CalibrationResult* fit = &result;
    m_result->show(result, source);
    // The residual histogram, drawn as steps.
    const Histogram h = shake::histogram(fit->fit.residuals, 40);
    if (!h.counts.empty()) {
        std::vector<QPointF> steps;
        const double w = (h.hi - h.lo) / static_cast<double>(h.counts.size());
        for (std::size_t i = 0; i < h.counts.size(); ++i) {
            steps.emplace_back(h.lo + w * i, h.counts[i]);
            steps.emplace_back(h.lo + w * (i + 1), h.counts[i]);
        }
        m_residuals->setXRange(h.lo, std::max(h.hi, h.lo + 1e-9));
        m_residuals->setPoints(m_residualSeries, steps);
    }
    QStringList failed;
    for (const Gate& g : fit->gates) {
        if (!g.pass)
            failed << g.label;
    }
    const QString summary =
        fit->passed ? tr("PASS — %1, residual %2 nT over %3 samples")
                          .arg(rungText(fit->fit.model, fit->fit.weighting).shown)
                          .arg(fit->fit.residualRms, 0, 'f', 1)
                          .arg(fit->fit.samples)
                    : (final ? tr("FAIL — %1 (%2 samples)") : tr("Not yet: %1 (fit of %2 samples)"))
                          .arg(failed.join(tr(", ")))
                          .arg(fit->fit.samples);
    m_gates->setGates(fit->gates, summary);
}

} // namespace magbench
