#include "StepPicture.h"

#include <QPainter>
#include <QPainterPath>

#include <cmath>
#include <numbers>

namespace magbench {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// A point of an ellipse (centre c, half-axes a, b, turned by tilt degrees) at angle t degrees.
QPointF onEllipse(QPointF c, double a, double b, double tilt, double t)
{
    const double x = a * std::cos(t * kDeg), y = -b * std::sin(t * kDeg);
    const double ct = std::cos(tilt * kDeg), st = std::sin(tilt * kDeg);
    return c + QPointF(x * ct - y * st, x * st + y * ct);
}

/// An arrowhead at `tip`, pointing away from `from`.
void arrowHead(QPainter& p, QPointF from, QPointF tip, double size)
{
    const QPointF d = tip - from;
    const double len = std::hypot(d.x(), d.y());
    if (len <= 0.0)
        return;
    const QPointF u = d / len, n(-u.y(), u.x());
    const QPolygonF head{tip, tip - u * size + n * size * 0.55, tip - u * size - n * size * 0.55};
    p.save();
    p.setBrush(p.pen().color());
    p.drawPolygon(head);
    p.restore();
}

/// An elliptic arc from t0 to t1 degrees with arrowheads at the ends asked for.
void arcArrow(QPainter& p, QPointF c, double a, double b, double tilt, double t0, double t1,
              bool headAtEnd, bool headAtStart, double head)
{
    QPainterPath path(onEllipse(c, a, b, tilt, t0));
    const int n = 40;
    for (int i = 1; i <= n; ++i)
        path.lineTo(onEllipse(c, a, b, tilt, t0 + (t1 - t0) * i / n));
    p.drawPath(path);
    const double step = (t1 - t0) / n;
    if (headAtEnd)
        arrowHead(p, onEllipse(c, a, b, tilt, t1 - step), onEllipse(c, a, b, tilt, t1), head);
    if (headAtStart)
        arrowHead(p, onEllipse(c, a, b, tilt, t0 + step), onEllipse(c, a, b, tilt, t0), head);
}

/// The sensor: a flat board seen from above and in front, its nose (+x) to the right.
void board(QPainter& p, QPointF c, double w, const QColor& fill, const QColor& line,
           const QColor& nose)
{
    const double d = w * 0.28; // the oblique depth
    const QPolygonF top{c + QPointF(-w / 2 - d / 2, d / 2), c + QPointF(w / 2 - d / 2, d / 2),
                        c + QPointF(w / 2 + d / 2, -d / 2), c + QPointF(-w / 2 + d / 2, -d / 2)};
    p.save();
    p.setPen(QPen(line, 1.5));
    p.setBrush(fill);
    p.drawPolygon(top);
    // The nose: a triangle at the +x end, pointing along it.
    p.setPen(Qt::NoPen);
    p.setBrush(nose);
    const QPointF tip = c + QPointF(w / 2 - w * 0.05, 0), back = c + QPointF(w / 6, 0);
    p.drawPolygon(QPolygonF{tip, back + QPointF(0, d * 0.28), back - QPointF(0, d * 0.28)});
    p.restore();
}

} // namespace

StepPicture::StepPicture(QWidget* parent) : QWidget(parent)
{
    setMinimumSize(96, 80);
    setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
    hide(); // until there is a step to draw
}

QSize StepPicture::sizeHint() const
{
    return {110, 90};
}

void StepPicture::setStep(int step)
{
    if (step == m_step)
        return;
    m_step = step;
    setVisible(step != kNone); // no picture, no gap beside the text
    setAccessibleDescription(step >= 0 ? tr("Picture of step %1").arg(step + 1) : QString());
    update();
}

void StepPicture::paintEvent(QPaintEvent*)
{
    if (m_step == kNone)
        return;
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QPalette pal = palette();
    const QColor line = pal.color(QPalette::WindowText);
    const QColor arrow = pal.color(QPalette::Highlight);
    const QColor fill = pal.color(QPalette::Base);
    const QColor nose(220, 60, 50);
    const QRectF r = QRectF(rect()).adjusted(4, 4, -4, -4);
    const QPointF c = r.center();
    const double w = std::min(r.width() * 0.55, r.height() * 0.8);
    const double head = std::max(6.0, w * 0.14);
    p.setPen(QPen(arrow, 2.5, Qt::SolidLine, Qt::RoundCap));
    switch (m_step) {
    case kDone: { // a tick
        p.setPen(QPen(QColor(40, 160, 70), w * 0.12, Qt::SolidLine, Qt::RoundCap));
        QPainterPath tick(c + QPointF(-w * 0.45, 0));
        tick.lineTo(c + QPointF(-w * 0.12, w * 0.32));
        tick.lineTo(c + QPointF(w * 0.5, -w * 0.38));
        p.drawPath(tick);
        return;
    }
    case 0: // about the vertical: a flat ring around the board, and the axis
        p.save();
        p.setPen(QPen(line, 1, Qt::DashLine));
        p.drawLine(c + QPointF(0, -r.height() * 0.45), c + QPointF(0, r.height() * 0.45));
        p.restore();
        board(p, c, w, fill, line, nose);
        arcArrow(p, c, w * 0.8, w * 0.3, 0.0, 200.0, 500.0, true, false, head);
        break;
    case 1: // nose up and down: an arc in the vertical plane at the nose
        board(p, c, w, fill, line, nose);
        arcArrow(p, c, w * 0.62, r.height() * 0.42, 0.0, -50.0, 50.0, true, true, head);
        break;
    case 2: // roll: a ring about the nose axis, over the board and under it
        board(p, c, w, fill, line, nose);
        arcArrow(p, c, w * 0.22, r.height() * 0.42, -25.0, 120.0, 400.0, true, false, head);
        break;
    default: // tumble: arrows every way round
        board(p, c, w * 0.8, fill, line, nose);
        arcArrow(p, c, w * 0.85, w * 0.3, 0.0, 200.0, 320.0, true, false, head);
        arcArrow(p, c, w * 0.3, r.height() * 0.45, 0.0, 60.0, 160.0, true, false, head);
        arcArrow(p, c, w * 0.8, r.height() * 0.4, 35.0, -20.0, 80.0, true, false, head);
        break;
    }
}

} // namespace magbench
