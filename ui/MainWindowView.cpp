// How the plots read: the display unit, the empty states, the x axis, the span selector.
#include "MainWindow.h"

#include "LivePlot.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QMenuBar>
#include <QSettings>
#include <QTabWidget>

namespace magbench {

void MainWindow::buildViewMenu()
{
    auto* view = menuBar()->addMenu(tr("&View"));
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
    for (QAction* a : findChildren<QAction*>()) {
        if (a->objectName().startsWith(QLatin1String("actionUnit_")))
            a->setChecked(a->data().toInt() == static_cast<int>(m_unit));
    }
}

void MainWindow::updatePlotChrome()
{
    // Before anything is connected the plots say what to do; once connected, what they wait for.
    const LinkState link = m_controller.session().link().state();
    const bool linked =
        m_controller.source() != BenchController::Source::None &&
        (link == LinkState::Open || link == LinkState::NoData || m_controller.reconnectingNow());
    const QString connect = tr("Connect a magnetometer or start the simulated one "
                               "(Device → Simulated magnetometer, Ctrl+M).");
    const bool waiting = linked || m_file;
    for (LivePlot* p : {m_field, m_shake, m_xyz})
        p->setEmptyText(waiting ? tr("Connected: waiting for the first samples…") : connect);
    m_fieldResidual->setEmptyText(
        waiting ? tr("The corrected field less the reference shows here after the first fit.")
                : connect);
    m_residuals->setEmptyText(
        waiting ? tr("The residuals of the fit show here after the first fit.") : connect);

    // A recording without a time column is plotted by sample number, and says so.
    if (m_file && m_file->run.get() != m_xAxisFor) {
        m_xAxisFor = m_file->run.get();
        const std::vector<double>& t = m_file->run->recording.time;
        bool indexOnly = true; // the reader numbers the samples when there is no time column
        for (std::size_t i = 0; indexOnly && i < t.size(); ++i)
            indexOnly = t[i] == static_cast<double>(i);
        m_xAxisTimed = !indexOnly && t.size() > 1;
    } else if (!m_file) {
        m_xAxisFor = nullptr;
        m_xAxisTimed = true;
    }
    for (LivePlot* p : {m_field, m_shake, m_xyz}) // the strip under |B| shares its x axis
        p->setXLabel(m_xAxisTimed ? tr("time (s)") : tr("sample"));

    // The span acts on the live stream's plots over time, nowhere else.
    QWidget* tab = m_tabs ? m_tabs->currentWidget() : nullptr;
    const bool timeTab = tab && (tab == m_xyz || tab->isAncestorOf(m_field));
    m_span->setVisible(!m_file && timeTab);
}

} // namespace magbench
