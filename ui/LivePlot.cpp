#include "LivePlot.h"

#include "CertificatePlots.h" // niceTicks: the certificate's round ticks, the window's too

#include <QChart>
#include <QChartView>
#include <QEvent>
#include <QGraphicsLayout>
#include <QLabel>
#include <QLegend>
#include <QLineSeries>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace magbench {
namespace {

/// Decimals that tell ticks `step` apart, and no more.
int decimalsFor(double step)
{
    return std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 12);
}

/// Sets an axis's range with round ticks, about `target` of them: a tick every 1, 2 or 5 × 10ⁿ,
/// anchored at zero so that the values themselves are round, labelled with the decimals the
/// step needs. The interval never lags the range: Qt Charts lays out the ticks of the old
/// interval over the new range at once, and an interval of 1e-9 over 50 000 would be 10¹³ labels.
void setNiceRange(QValueAxis* axis, double lo, double hi, int target)
{
    double step = 1.0;
    const std::vector<double> ticks = certificate::niceTicks(lo, hi, std::max(2, target), &step);
    if (ticks.empty() || !(step > 0.0)) {
        axis->setRange(lo, hi);
        return;
    }
    const bool dynamic = axis->tickType() == QValueAxis::TicksDynamic;
    if (dynamic && step > axis->tickInterval())
        axis->setTickInterval(step); // coarser first: fewer ticks over the old range
    axis->setRange(lo, hi);
    axis->setTickType(QValueAxis::TicksDynamic);
    axis->setTickAnchor(0.0);
    axis->setTickInterval(step);
    axis->setLabelFormat(QStringLiteral("%.%1f").arg(decimalsFor(step)));
}

/// The ticks an axis with dynamic ticks draws: anchor + k · interval within its range.
std::vector<double> ticksOf(const QValueAxis* axis)
{
    std::vector<double> out;
    const double step = axis->tickInterval();
    if (axis->tickType() != QValueAxis::TicksDynamic || !(step > 0.0))
        return out;
    const double a = axis->tickAnchor();
    for (double k = std::ceil((axis->min() - a) / step - 1e-9);; ++k) {
        const double v = a + k * step;
        if (v > axis->max() + step * 1e-9 || out.size() > 1000)
            break;
        out.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
    }
    return out;
}

} // namespace

struct LivePlot::Impl
{
    QChart* chart = nullptr;
    QChartView* view = nullptr;
    QValueAxis* x = nullptr;
    QValueAxis* y = nullptr;
    QLabel* empty = nullptr;
    std::vector<QLineSeries*> series;
    std::vector<std::vector<QPointF>> data; ///< as given (nT on a field axis)
    double x0 = 0.0, x1 = 1.0;              ///< as given
    double y0 = 0.0, y1 = 1.0;              ///< as shown, from the data
    QString xLabel, yLabel;
    bool xUnit = false, yUnit = false; ///< the axis carries a field
    DisplayUnit unit = DisplayUnit::NanoTesla;
    QString text; ///< the empty text
};

LivePlot::LivePlot(const QString& title, const QString& yLabel, QWidget* parent,
                   const QString& xLabel)
    : QWidget(parent), m(std::make_unique<Impl>())
{
    m->chart = new QChart;
    m->chart->setTitle(title);
    m->chart->legend()->setAlignment(Qt::AlignBottom);
    m->chart->setMargins(QMargins(4, 4, 4, 4));
    // Little room lost above and below the chart's frame: Qt Charts gives a bottom axis at most
    // 40 % of the height the title and the legend leave, and elides its title ("…") past that.
    // A Chinese line is taller than a Latin one: without this, the x axis' title was elided.
    qreal left = 0, right = 0;
    m->chart->layout()->getContentsMargins(&left, nullptr, &right, nullptr);
    m->chart->layout()->setContentsMargins(left, 3, right, 3);
    m->xLabel = xLabel;
    m->yLabel = yLabel;
    m->x = new QValueAxis;
    m->y = new QValueAxis;
    m->chart->addAxis(m->x, Qt::AlignBottom);
    m->chart->addAxis(m->y, Qt::AlignLeft);
    m->view = new QChartView(m->chart, this);
    // Thin, aliased lines: stroking wide antialiased pens of thousands of points at 30 Hz costs
    // more than everything else the window does.
    m->view->setRenderHint(QPainter::Antialiasing, false);
    // The empty state: the title and a sentence in place of the chart, instead of axes with
    // nothing on them. (The chart is hidden, not its axes: axes shown again after being hidden
    // keep the room of no labels until the next layout, and draw their labels as "…".)
    m->empty = new QLabel;
    m->empty->setObjectName("plotEmptyText");
    m->empty->setAlignment(Qt::AlignCenter);
    m->empty->setWordWrap(true);
    m->empty->setMargin(12);
    m->empty->setTextFormat(Qt::PlainText);
    m->empty->setAutoFillBackground(true);
    m->empty->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
    m->empty->hide();
    applyPalette();
    updateTitles();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m->view);
    layout->addWidget(m->empty);
    setMinimumSize(320, 200);
    updateTicks();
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
    QPalette lp = m->empty->palette();
    lp.setColor(QPalette::WindowText, p.color(QPalette::Text));
    lp.setColor(QPalette::Window, p.color(QPalette::Base));
    m->empty->setPalette(lp);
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

void LivePlot::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    updateTicks(); // as many ticks as the new size holds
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

void LivePlot::setSeriesDashed(int series, bool dashed)
{
    QLineSeries* s = m->series[static_cast<std::size_t>(series)];
    QPen pen = s->pen();
    pen.setStyle(dashed ? Qt::DashLine : Qt::SolidLine);
    pen.setWidthF(dashed ? 2.0 : 0.0);
    s->setPen(pen);
}

Qt::PenStyle LivePlot::seriesPenStyle(int series) const
{
    return m->series[static_cast<std::size_t>(series)]->pen().style();
}

double LivePlot::scale(Qt::Orientation axis) const
{
    const bool field = axis == Qt::Horizontal ? m->xUnit : m->yUnit;
    return field ? display::perNt(m->unit) : 1.0;
}

void LivePlot::setPoints(int series, const std::vector<QPointF>& points)
{
    const auto i = static_cast<std::size_t>(series);
    m->data[i] = points;
    showSeries(i);
    updateAxes();
}

void LivePlot::showSeries(std::size_t i)
{
    const double sx = scale(Qt::Horizontal), sy = scale(Qt::Vertical);
    QList<QPointF> shown;
    shown.reserve(static_cast<qsizetype>(m->data[i].size()));
    for (const QPointF& p : m->data[i])
        shown.append(QPointF(p.x() * sx, p.y() * sy));
    m->series[i]->replace(shown);
}

void LivePlot::clear()
{
    for (std::size_t i = 0; i < m->series.size(); ++i) {
        m->data[i].clear();
        m->series[i]->clear();
    }
    updateAxes();
}

bool LivePlot::hasPoints() const
{
    return std::any_of(m->data.begin(), m->data.end(), [](const auto& d) { return !d.empty(); });
}

void LivePlot::updateAxes()
{
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& d : m->data) {
        for (const auto& p : d) {
            lo = std::min(lo, p.y());
            hi = std::max(hi, p.y());
        }
    }
    if (std::isfinite(lo) && std::isfinite(hi)) {
        const double s = scale(Qt::Vertical);
        lo *= s;
        hi *= s;
        // A flat trace gets a little room about its level rather than a range of 1e-9.
        const double level = std::max(std::abs(lo), std::abs(hi));
        // (A flat zero gets one unit of the axis: 0 nT is shown as 0 to 1, not 0 to 1e-9.)
        const double pad = hi - lo > 1e-9 * level ? 0.08 * (hi - lo)
                           : level > 0.0          ? 1e-3 * level
                                                  : 1.0;
        m->y0 = lo >= 0.0 ? std::max(0.0, lo - pad) : lo - pad;
        m->y1 = hi + pad;
    }
    updateTicks();
    updateEmpty();
}

void LivePlot::updateTicks()
{
    // About one tick every 45 px of height and every 100 px of width.
    const double s = scale(Qt::Horizontal);
    setNiceRange(m->y, m->y0, m->y1, std::clamp(height() / 45, 3, 8));
    setNiceRange(m->x, m->x0 * s, m->x1 * s, std::clamp(width() / 100, 2, 10));
}

void LivePlot::updateEmpty()
{
    const bool shown = !hasPoints() && !m->text.isEmpty();
    const QString said =
        m->chart->title().isEmpty() ? m->text : m->chart->title() + "\n\n" + m->text;
    if (m->empty->text() != said)
        m->empty->setText(said);
    if (shown == !m->empty->isHidden())
        return;
    // Axes from 0 to 1 with nothing on them say nothing: the sentence stands alone.
    m->empty->setVisible(shown);
    m->view->setVisible(!shown);
    if (!shown) // back: the axes' room is laid out again for the labels they now have
        m->chart->layout()->invalidate();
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
    m->x0 = x0;
    m->x1 = x1;
    updateTicks();
}

double LivePlot::xMin() const
{
    return m->x->min();
}

double LivePlot::xMax() const
{
    return m->x->max();
}

double LivePlot::yMin() const
{
    return m->y->min();
}

double LivePlot::yMax() const
{
    return m->y->max();
}

std::vector<double> LivePlot::xTicks() const
{
    return ticksOf(m->x);
}

std::vector<double> LivePlot::yTicks() const
{
    return ticksOf(m->y);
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

void LivePlot::setTitle(const QString& title)
{
    m->chart->setTitle(title);
    updateEmpty();
}

QString LivePlot::title() const
{
    return m->chart->title();
}

void LivePlot::setXLabel(const QString& label)
{
    if (label == m->xLabel)
        return;
    m->xLabel = label;
    updateTitles();
}

void LivePlot::setYLabel(const QString& label)
{
    m->yUnit = false;
    m->yLabel = label;
    updateTitles();
}

QString LivePlot::xTitle() const
{
    return m->x->titleText();
}

QString LivePlot::yTitle() const
{
    return m->y->titleText();
}

void LivePlot::setUnitAxis(Qt::Orientation axis, const QString& quantity)
{
    (axis == Qt::Horizontal ? m->xUnit : m->yUnit) = true;
    (axis == Qt::Horizontal ? m->xLabel : m->yLabel) = quantity;
    updateTitles();
}

void LivePlot::updateTitles()
{
    const QString unit = display::symbol(m->unit);
    auto title = [&](bool field, const QString& label) {
        return !field ? label : label.isEmpty() ? unit : tr("%1 (%2)").arg(label, unit);
    };
    m->x->setTitleText(title(m->xUnit, m->xLabel));
    m->y->setTitleText(title(m->yUnit, m->yLabel));
}

void LivePlot::setDisplayUnit(DisplayUnit unit)
{
    if (unit == m->unit)
        return;
    m->unit = unit;
    updateTitles();
    // Everything again from the points as given.
    for (std::size_t i = 0; i < m->series.size(); ++i)
        showSeries(i);
    updateAxes();
}

DisplayUnit LivePlot::displayUnit() const
{
    return m->unit;
}

void LivePlot::setLegendVisible(bool visible)
{
    m->chart->legend()->setVisible(visible);
}

void LivePlot::setEmptyText(const QString& text)
{
    if (text == m->text)
        return;
    m->text = text;
    updateEmpty();
}

QString LivePlot::emptyText() const
{
    return m->text;
}

bool LivePlot::emptyTextShown() const
{
    return !m->empty->isHidden();
}

} // namespace magbench
