#include "CertificatePlots.h"

#include <QPainter>
#include <QPolygonF>

#include <algorithm>
#include <cmath>
#include <limits>

namespace magbench::certificate {
namespace {

QString tickText(double v, double step)
{
    const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 6);
    if (std::abs(v) < step * 1e-6)
        v = 0.0; // no "-0"
    return QString::number(v, 'f', decimals);
}

} // namespace

std::vector<double> niceTicks(double lo, double hi, int target, double* step)
{
    std::vector<double> ticks;
    const double span = hi - lo;
    if (!(span > 0.0) || !std::isfinite(span)) {
        *step = 1.0;
        return ticks;
    }
    const double raw = span / std::max(1, target);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    // The round step whose number of ticks comes closest to the target.
    double s = magnitude;
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        if (std::abs(span / (m * magnitude) - target) < std::abs(span / s - target))
            s = m * magnitude;
    }
    *step = s;
    for (double v = std::ceil(lo / s - 1e-9) * s; v <= hi + s * 1e-9; v += s)
        ticks.push_back(v);
    return ticks;
}

QRectF drawLinePlot(Canvas& c, const QRectF& rect, const std::vector<PlotSeries>& series,
                    const PlotSpec& spec)
{
    QPainter& p = c.painter();
    const Colours& col = colours();
    const QFont tickFont = c.font(7.5);
    const QFont labelFont = c.font(8.0);
    const QFont legendFont = c.font(8.0);

    // The y range: every point, the reference line, and zero for magnitudes.
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const PlotSeries& s : series) {
        for (const QPointF& q : s.points) {
            lo = std::min(lo, q.y());
            hi = std::max(hi, q.y());
        }
    }
    if (spec.reference) {
        lo = std::min(lo, *spec.reference);
        hi = std::max(hi, *spec.reference);
    }
    if (!std::isfinite(lo)) {
        lo = 0.0;
        hi = 1.0;
    }
    if (spec.yFromZero)
        lo = std::min(lo, 0.0);
    if (hi - lo < 1e-9 * std::max(1.0, std::abs(hi))) {
        lo -= 1.0;
        hi += 1.0;
    }
    const double pad = 0.05 * (hi - lo);
    hi += pad;
    if (!(spec.yFromZero && lo >= 0.0))
        lo -= pad;
    double yStep = 1.0, xStep = 1.0;
    const std::vector<double> yTicks =
        niceTicks(lo, hi, std::clamp(static_cast<int>(rect.height() / c.mm(8.0)), 3, 6), &yStep);
    const std::vector<double> xTicks = niceTicks(spec.x0, spec.x1, 8, &xStep);

    // Room for the tick labels: as wide as the widest of them.
    double tickWidth = 0.0;
    for (double v : yTicks)
        tickWidth = std::max(tickWidth, c.textWidth(tickFont, tickText(v, yStep)));
    const double labelLine = c.lineHeight(labelFont);
    const double left = std::max(rect.left() + labelLine + c.mm(1.5) + tickWidth + c.mm(1.5),
                                 rect.left() + c.mm(spec.minLeftMm));
    const double top = rect.top() + c.lineHeight(legendFont) + c.mm(1.5);
    const double bottom = rect.bottom() - (spec.xLabel.isEmpty() ? 0.0 : labelLine) -
                          c.lineHeight(tickFont) - c.mm(1.5);
    const QRectF area(QPointF(left, top), QPointF(rect.right() - c.mm(1), bottom));

    const double xSpan = spec.x1 > spec.x0 ? spec.x1 - spec.x0 : 1.0;
    auto mapX = [&](double x) { return area.left() + (x - spec.x0) / xSpan * area.width(); };
    auto mapY = [&](double y) { return area.bottom() - (y - lo) / (hi - lo) * area.height(); };

    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    p.fillRect(area, Qt::white);
    // Grid and ticks.
    const QPen grid(QColor(226, 228, 233), c.mm(0.15));
    for (double v : yTicks) {
        const double y = mapY(v);
        p.setPen(grid);
        p.drawLine(QPointF(area.left(), y), QPointF(area.right(), y));
        c.text(QRectF(left - c.mm(1.5) - tickWidth, y - c.mm(3), tickWidth, c.mm(6)),
               Qt::AlignRight | Qt::AlignVCenter, tickText(v, yStep), tickFont, col.muted);
    }
    const double tickRow = area.bottom() + c.mm(0.8);
    for (double v : xTicks) {
        const double x = mapX(v);
        p.setPen(grid);
        p.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
        c.text(QRectF(x - c.mm(10), tickRow, c.mm(20), c.lineHeight(tickFont)),
               Qt::AlignHCenter | Qt::AlignTop, tickText(v, xStep), tickFont, col.muted);
    }
    // The data, clipped to the area.
    p.save();
    p.setClipRect(area);
    for (const PlotSeries& s : series) {
        QPolygonF line;
        line.reserve(static_cast<qsizetype>(s.points.size()));
        for (const QPointF& q : s.points)
            line << QPointF(mapX(q.x()), mapY(q.y()));
        if (s.filled && !line.isEmpty()) {
            QPolygonF area = line;
            area.prepend(QPointF(line.front().x(), mapY(0.0)));
            area.append(QPointF(line.back().x(), mapY(0.0)));
            QColor tint = s.colour;
            tint.setAlpha(90);
            p.setPen(Qt::NoPen);
            p.setBrush(tint);
            p.drawPolygon(area);
            p.setBrush(Qt::NoBrush);
        }
        p.setPen(QPen(s.colour, c.mm(s.filled ? 0.15 : 0.25), Qt::SolidLine, Qt::RoundCap,
                      Qt::RoundJoin));
        p.drawPolyline(line);
    }
    const QPen refPen(col.reference, c.mm(0.3), Qt::DashLine);
    if (spec.reference) {
        p.setPen(refPen);
        const double y = mapY(*spec.reference);
        p.drawLine(QPointF(area.left(), y), QPointF(area.right(), y));
    }
    p.restore();
    p.setPen(QPen(col.ink, c.mm(0.25)));
    p.setBrush(Qt::NoBrush);
    p.drawRect(area);

    // Axis labels.
    if (!spec.xLabel.isEmpty())
        c.text(QRectF(area.left(), rect.bottom() - labelLine, area.width(), labelLine),
               Qt::AlignHCenter | Qt::AlignBottom, spec.xLabel, labelFont, col.ink);
    p.save();
    p.translate(rect.left(), area.center().y());
    p.rotate(-90);
    c.text(QRectF(-area.height() / 2, 0, area.height(), labelLine), Qt::AlignCenter, spec.yLabel,
           labelFont, col.ink);
    p.restore();

    // The legend, right-aligned above the area: a short line and its label per series.
    struct Entry
    {
        QString label;
        QPen pen;
        QColor fill; ///< a swatch instead of a line when valid
    };
    std::vector<Entry> entries;
    for (const PlotSeries& s : series) {
        QColor tint = s.colour;
        tint.setAlpha(90);
        entries.push_back({s.label, QPen(s.colour, c.mm(0.6)), s.filled ? tint : QColor()});
    }
    if (spec.reference)
        entries.push_back({spec.referenceLabel, refPen, QColor()});
    double x = area.right();
    const double legendY = rect.top();
    const double legendH = c.lineHeight(legendFont);
    if (!spec.caption.isEmpty())
        c.text(QRectF(area.left(), legendY, area.width() / 2, legendH),
               Qt::AlignLeft | Qt::AlignVCenter, spec.caption, c.font(7.0, false, true), col.muted);
    for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
        const double w = c.textWidth(legendFont, it->label);
        x -= w;
        c.text(QRectF(x, legendY, w + c.mm(1), legendH), Qt::AlignLeft | Qt::AlignVCenter,
               it->label, legendFont, col.ink);
        x -= c.mm(1.5) + c.mm(6);
        if (it->fill.isValid()) {
            const QRectF swatch(x, legendY + legendH * 0.2, c.mm(6), legendH * 0.6);
            p.fillRect(swatch, it->fill);
            p.setPen(QPen(it->pen.color(), c.mm(0.15)));
            p.drawLine(swatch.topLeft(), swatch.topRight());
        } else {
            p.setPen(it->pen);
            p.drawLine(QPointF(x, legendY + legendH / 2),
                       QPointF(x + c.mm(6), legendY + legendH / 2));
        }
        x -= c.mm(5);
    }
    p.restore();
    return area;
}

} // namespace magbench::certificate
