#include "LivePlot.h"

#include <QChart>
#include <QChartView>
#include <QEvent>
#include <QLegend>
#include <QLineSeries>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace magbench {

struct LivePlot::Impl
{
    QChart* chart = nullptr;
    QChartView* view = nullptr;
    QValueAxis* x = nullptr;
    QValueAxis* y = nullptr;
    std::vector<QLineSeries*> series;
    std::vector<std::vector<QPointF>> data;
};

LivePlot::LivePlot(const QString& title, const QString& yLabel, QWidget* parent,
                   const QString& xLabel)
    : QWidget(parent), m(std::make_unique<Impl>())
{
    m->chart = new QChart;
    m->chart->setTitle(title);
    m->chart->legend()->setAlignment(Qt::AlignBottom);
    m->chart->setMargins(QMargins(4, 4, 4, 4));
    m->x = new QValueAxis;
    m->x->setTitleText(xLabel);
    m->y = new QValueAxis;
    m->y->setTitleText(yLabel);
    m->chart->addAxis(m->x, Qt::AlignBottom);
    m->chart->addAxis(m->y, Qt::AlignLeft);
    m->view = new QChartView(m->chart, this);
    // Thin, aliased lines: stroking wide antialiased pens of thousands of points at 30 Hz costs
    // more than everything else the window does.
    m->view->setRenderHint(QPainter::Antialiasing, false);
    applyPalette();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m->view);
    setMinimumSize(320, 200);
}

LivePlot::~LivePlot() = default;

void LivePlot::applyPalette()
{
    // Qt Charts paints its own light theme whatever the system says; follow the palette instead,
    // so a dark desktop gets a dark plot with readable labels.
    const QPalette p = palette();
    m->chart->setBackgroundBrush(p.color(QPalette::Base));
    m->chart->setBackgroundPen(Qt::NoPen);
    m->chart->setTitleBrush(p.color(QPalette::Text));
    m->chart->legend()->setLabelColor(p.color(QPalette::Text));
    m->view->setBackgroundBrush(p.color(QPalette::Window));
    for (QValueAxis* a : {m->x, m->y}) {
        a->setLabelsColor(p.color(QPalette::Text));
        a->setTitleBrush(p.color(QPalette::Text));
        a->setLinePenColor(p.color(QPalette::Mid));
        QColor grid = p.color(QPalette::Text);
        grid.setAlpha(40);
        a->setGridLineColor(grid);
    }
}

QColor LivePlot::backgroundColor() const
{
    return m->chart->backgroundBrush().color();
}

void LivePlot::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::PaletteChange)
        applyPalette();
    QWidget::changeEvent(event);
}

int LivePlot::addSeries(const QString& name, const QColor& color)
{
    auto* s = new QLineSeries;
    s->setName(name);
    QPen pen(color, 0); // cosmetic, one pixel
    s->setPen(pen);
    s->setUseOpenGL(false);
    m->chart->addSeries(s);
    s->attachAxis(m->x);
    s->attachAxis(m->y);
    m->series.push_back(s);
    m->data.emplace_back();
    return static_cast<int>(m->series.size()) - 1;
}

void LivePlot::setSeriesName(int series, const QString& name)
{
    m->series[static_cast<std::size_t>(series)]->setName(name);
}

QString LivePlot::seriesName(int series) const
{
    return m->series[static_cast<std::size_t>(series)]->name();
}

void LivePlot::setPoints(int series, const std::vector<QPointF>& points)
{
    m->data[static_cast<std::size_t>(series)] = points;
    m->series[static_cast<std::size_t>(series)]->replace(
        QList<QPointF>(points.begin(), points.end()));
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& d : m->data) {
        for (const auto& p : d) {
            lo = std::min(lo, p.y());
            hi = std::max(hi, p.y());
        }
    }
    if (std::isfinite(lo) && std::isfinite(hi)) {
        const double pad = std::max(1e-9, 0.08 * (hi - lo));
        m->y->setRange(lo >= 0.0 ? std::max(0.0, lo - pad) : lo - pad, hi + pad);
    }
}

void LivePlot::setXLabel(const QString& label)
{
    m->x->setTitleText(label);
}

QString LivePlot::xLabel() const
{
    return m->x->titleText();
}

void LivePlot::setMarkers(int series, bool markers)
{
    QLineSeries* s = m->series[static_cast<std::size_t>(series)];
    s->setPointsVisible(markers);
    s->setMarkerSize(7.0);
}

void LivePlot::setXRange(double x0, double x1)
{
    m->x->setRange(x0, x1);
}

double LivePlot::xMin() const
{
    return m->x->min();
}

double LivePlot::xMax() const
{
    return m->x->max();
}

int LivePlot::columns() const
{
    // A min/max pair every 3 px looks the same as one every pixel, and Qt Charts strokes each
    // series' outline for hit-testing on every update, which costs per point.
    return std::max(50, static_cast<int>(m->chart->plotArea().width()) / 3);
}

int LivePlot::pointCount(int series) const
{
    return static_cast<int>(m->series[static_cast<std::size_t>(series)]->count());
}

} // namespace magbench
