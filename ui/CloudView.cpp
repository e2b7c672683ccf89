#include "CloudView.h"

#include <Eigen/Geometry>

#include <QComboBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace magbench {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEye = 5.0; ///< the eye's distance, in radii of what is drawn: mild perspective
constexpr double kDegPerPixel = 0.5;

const QColor kKept(40, 120, 200);
const QColor kOutlier(230, 120, 20);
const QColor kLive(30, 170, 80);
const QColor kArrow(220, 50, 50);

Eigen::Matrix3d turn(const Eigen::Vector3d& axis, double degrees)
{
    return Eigen::AngleAxisd(degrees * kPi / 180.0, axis).toRotationMatrix();
}

/// The first view: the sensor's z up, x to the left of the viewer and y to the right, seen a
/// little from above.
Eigen::Matrix3d firstView()
{
    // Camera coordinates: u right, v up, w towards the viewer. x right, z up, y into the screen.
    Eigen::Matrix3d base;
    base << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    return turn(Eigen::Vector3d::UnitX(), 20.0) * turn(Eigen::Vector3d::UnitY(), -35.0) * base;
}

QColor withAlpha(QColor c, int alpha)
{
    c.setAlpha(alpha);
    return c;
}

} // namespace

/// One view's projection: sensor-frame nT to the screen, with its depth.
struct CloudView::Panel
{
    Eigen::Matrix3d rotation;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double radius = 1.0; ///< nT that map to the unit sphere
    QPointF middle;
    double scale = 1.0; ///< pixels per unit

    /// The camera coordinates of a point (nT), in radii.
    Eigen::Vector3d camera(const Eigen::Vector3d& nt) const
    {
        return rotation * ((nt - centre) / radius);
    }
    QPointF screen(const Eigen::Vector3d& c) const
    {
        const double f = kEye / (kEye - c.z());
        return middle + QPointF(c.x() * f * scale, -c.y() * f * scale);
    }
    QPointF at(const Eigen::Vector3d& nt) const { return screen(camera(nt)); }
};

CloudView::CloudView(QWidget* parent)
    : QWidget(parent), m_modeBox(new QComboBox), m_hint(new QLabel), m_rotation(firstView())
{
    m_modeBox->addItem(tr("Raw and corrected, side by side"), static_cast<int>(Mode::Both));
    m_modeBox->addItem(tr("Raw samples"), static_cast<int>(Mode::Raw));
    m_modeBox->addItem(tr("Corrected samples"), static_cast<int>(Mode::Corrected));
    m_modeBox->setObjectName("cloudMode");
    m_modeBox->setToolTip(
        tr("Raw: the samples as the sensor gives them, around the ellipsoid the fit found. "
           "Corrected: the same samples with the correction on show, on the sphere of the "
           "reference field: a good calibration puts them on it, centred. Both: side by side."));
    connect(m_modeBox, &QComboBox::currentIndexChanged, this,
            [this](int i) { setMode(static_cast<Mode>(m_modeBox->itemData(i).toInt())); });
    m_hint->setText(tr("Drag to turn the view · R or Home resets it"));
    m_hint->setObjectName("cloudHint");
    auto* top = new QHBoxLayout;
    top->addWidget(m_modeBox);
    top->addWidget(m_hint, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->addLayout(top);
    layout->addStretch(1);
    setToolTip(tr("The samples in 3-D. Drag with the mouse to turn them; R or Home brings the "
                  "first view back. Blue: kept by the fit; orange: far from it (more than "
                  "three times its rms); green ring: the sample now; red arrow: turn the "
                  "sensor so that the field points there."));
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
}

void CloudView::clear()
{
    m_points.clear();
    m_next.reset();
    m_live.reset();
    update();
}

void CloudView::setSamples(const std::vector<Eigen::Vector3d>& rawNt)
{
    if (m_points.setSamples(rawNt))
        update();
}

void CloudView::setFit(const std::optional<AffineModel>& correction, double fieldNt,
                       double outlierNt)
{
    if (m_points.setFit(correction, fieldNt, outlierNt))
        update();
}

void CloudView::setNextDirection(const std::optional<Eigen::Vector3d>& direction)
{
    if (direction == m_next)
        return;
    m_next = direction;
    update();
}

void CloudView::setLiveSample(const std::optional<Eigen::Vector3d>& rawNt)
{
    if (rawNt == m_live)
        return;
    m_live = rawNt;
    update();
}

void CloudView::setMode(Mode mode)
{
    m_mode = mode;
    const int i = m_modeBox->findData(static_cast<int>(mode));
    if (i != m_modeBox->currentIndex())
        m_modeBox->setCurrentIndex(i);
    update();
}

void CloudView::resetView()
{
    m_rotation = firstView();
    update();
}

bool CloudView::rotated() const
{
    return !m_rotation.isApprox(firstView());
}

QString CloudView::emptyText() const
{
    return tr("Connect a magnetometer or start the simulated one");
}

void CloudView::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton) {
        m_drag = event->position().toPoint();
        setFocus(Qt::MouseFocusReason);
    }
    QWidget::mousePressEvent(event);
}

void CloudView::mouseMoveEvent(QMouseEvent* event)
{
    if (!m_drag)
        return;
    const QPoint now = event->position().toPoint();
    const QPoint d = now - *m_drag;
    m_drag = now;
    m_rotation = turn(Eigen::Vector3d::UnitX(), d.y() * kDegPerPixel) *
                 turn(Eigen::Vector3d::UnitY(), d.x() * kDegPerPixel) * m_rotation;
    update();
}

void CloudView::mouseReleaseEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton)
        m_drag.reset();
    QWidget::mouseReleaseEvent(event);
}

void CloudView::keyPressEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_R || event->key() == Qt::Key_Home) {
        resetView();
        return;
    }
    QWidget::keyPressEvent(event);
}

void CloudView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QPalette pal = palette();
    const QFontMetrics fm = fontMetrics();
    p.fillRect(rect(), pal.color(QPalette::Base));
    m_drawnPoints = m_drawnOutliers = 0;
    const int top = m_modeBox->geometry().bottom() + 6;
    if (m_points.raw().empty()) {
        p.setPen(pal.color(QPalette::Text));
        p.drawText(QRectF(6, top, width() - 12, height() - top - 6),
                   Qt::AlignCenter | Qt::TextWordWrap, emptyText());
        return;
    }

    // The legend under the views, in as many lines as the width needs.
    struct Entry
    {
        QColor colour;
        QString text;
        int shape; ///< 0 a dot, 1 a ring, 2 a line, 3 text alone
    };
    std::vector<Entry> entries;
    const int outliers = m_points.outlierCount();
    entries.push_back(
        {kKept, tr("kept (%1)").arg(static_cast<int>(m_points.raw().size()) - outliers), 0});
    if (m_points.correction() && m_points.outlierNt() > 0.0)
        entries.push_back({kOutlier, tr("far from the fit (%1)").arg(outliers), 0});
    if (m_live)
        entries.push_back({kLive, tr("now"), 1});
    if (m_next)
        entries.push_back({kArrow, tr("turn next"), 2});
    if (m_points.correction())
        entries.push_back(
            {pal.color(QPalette::Mid), tr("fitted ellipsoid / sphere of the field"), 2});
    if (m_points.given() > static_cast<int>(m_points.raw().size()))
        entries.push_back(
            {QColor(),
             tr("%1 of %2 samples shown").arg(m_points.raw().size()).arg(m_points.given()), 3});
    const double left = 10, right = width() - 6;
    std::vector<QPointF> at; // of each entry, its line counted from 0 in y
    double x = left;
    int line = 0;
    for (const Entry& e : entries) {
        const double w = (e.shape == 3 ? 0 : 18) + fm.horizontalAdvance(e.text) + 14;
        if (x > left && x + w > right) {
            x = left;
            ++line;
        }
        at.emplace_back(x, line);
        x += w;
    }
    const double lineHeight = fm.lineSpacing() + 4;
    const double legendTop = height() - 6 - (line + 1) * lineHeight;
    const QRectF area(6, top, width() - 12, legendTop - top - 4);
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const Entry& e = entries[i];
        const double ex = at[i].x(), y = legendTop + (at[i].y() + 0.5) * lineHeight;
        p.setPen(QPen(e.colour, 2));
        p.setBrush(e.shape == 0 ? QBrush(e.colour) : QBrush(Qt::NoBrush));
        if (e.shape == 2)
            p.drawLine(QPointF(ex, y), QPointF(ex + 14, y));
        else if (e.shape < 2)
            p.drawEllipse(QPointF(ex + 7, y), e.shape == 0 ? 3.0 : 5.0, e.shape == 0 ? 3.0 : 5.0);
        p.setPen(pal.color(QPalette::Text));
        p.drawText(QPointF(ex + (e.shape == 3 ? 0 : 18), y + fm.ascent() / 2.0 - 1), e.text);
    }
    p.setBrush(Qt::NoBrush);

    if (m_mode == Mode::Both) {
        const double half = area.width() / 2.0;
        drawPanel(p, QRectF(area.left(), area.top(), half - 3, area.height()), false);
        drawPanel(p, QRectF(area.left() + half + 3, area.top(), half - 3, area.height()), true);
    } else {
        drawPanel(p, area, m_mode == Mode::Corrected);
    }
}

void CloudView::drawPanel(QPainter& p, const QRectF& area, bool corrected)
{
    const QPalette pal = palette();
    const QColor text = pal.color(QPalette::Text);
    const QFontMetrics fm = fontMetrics();
    p.setPen(text);
    const QRectF draw = area.adjusted(0, fm.lineSpacing() + 4, 0, 0);
    const std::optional<AffineModel>& correction = m_points.correction();
    const double field = m_points.fieldNt();
    if (corrected && !correction) {
        p.drawText(draw, Qt::AlignCenter | Qt::TextWordWrap,
                   tr("The corrected samples appear with the first fit."));
        return;
    }
    const std::vector<Eigen::Vector3d>& points = corrected ? m_points.corrected() : m_points.raw();

    Panel v;
    v.rotation = m_rotation;
    Eigen::Vector3d axes = Eigen::Vector3d::Zero();   ///< where the axes cross (nT)
    Eigen::Vector3d middle = Eigen::Vector3d::Zero(); ///< of the cloud (nT)
    if (corrected) {
        double r = field;
        for (const auto& c : points)
            r = std::max(r, c.norm());
        v.radius = std::min(r, 2.0 * field);
    } else {
        Eigen::Vector3d lo = points.front(), hi = points.front();
        for (const auto& y : points) {
            lo = lo.cwiseMin(y);
            hi = hi.cwiseMax(y);
        }
        middle = correction ? correction->offset() : Eigen::Vector3d((lo + hi) / 2.0);
        double r = 0.0;
        for (const auto& y : points)
            r = std::max(r, (y - middle).norm());
        // The sensor's origin in view when it is near, so that the offset shows; else the
        // cloud alone, the axes through its middle.
        if (middle.norm() <= 1.5 * r) {
            v.centre = middle / 2.0;
            double all = v.centre.norm();
            for (const auto& y : points)
                all = std::max(all, (y - v.centre).norm());
            v.radius = all;
        } else {
            v.centre = axes = middle;
            v.radius = r;
        }
    }
    const QRectF title(area.left(), area.top(), area.width(), fm.lineSpacing());
    p.drawText(title, Qt::AlignHCenter | Qt::AlignTop,
               corrected          ? tr("Corrected: on the sphere of the field")
               : axes.isZero(0.0) ? tr("Raw: around the fitted ellipsoid")
                                  : tr("Raw: around the fitted ellipsoid (centred on it)"));
    if (!(v.radius > 0.0) || !std::isfinite(v.radius))
        v.radius = 1.0;
    v.middle = draw.center();
    v.scale = 0.44 * std::min(draw.width(), draw.height()) * (kEye - 1.0) / kEye;

    // The wireframe: the fitted ellipsoid (raw) or the sphere of the field (corrected), as
    // circles of latitude and meridians; the far half fainter.
    QPainterPath front, back;
    auto surface = [&](double lat, double lon) -> Eigen::Vector3d {
        const Eigen::Vector3d u(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                                std::sin(lat));
        if (corrected)
            return field * u;
        return correction->output(field * u);
    };
    auto segment = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
        const Eigen::Vector3d ca = v.camera(a), cb = v.camera(b);
        QPainterPath& path = ca.z() + cb.z() >= 0.0 ? front : back;
        path.moveTo(v.screen(ca));
        path.lineTo(v.screen(cb));
    };
    if (correction && field > 0.0) {
        constexpr int kSteps = 48;
        for (int lat = -60; lat <= 60; lat += 30) {
            for (int i = 0; i < kSteps; ++i)
                segment(surface(lat * kPi / 180.0, 2.0 * kPi * i / kSteps),
                        surface(lat * kPi / 180.0, 2.0 * kPi * (i + 1) / kSteps));
        }
        for (int lon = 0; lon < 180; lon += 30) {
            for (int i = 0; i < kSteps; ++i)
                segment(surface(-kPi / 2 + 2.0 * kPi * i / kSteps, lon * kPi / 180.0),
                        surface(-kPi / 2 + 2.0 * kPi * (i + 1) / kSteps, lon * kPi / 180.0));
        }
    }
    const QColor mid = pal.color(QPalette::Mid);

    // The samples, far ones first and fainter.
    std::vector<QPointF> buckets[4]; // kept far, outlier far, kept near, outlier near
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Eigen::Vector3d c = v.camera(points[i]);
        const bool out = m_points.outliers()[i] != 0;
        buckets[(c.z() >= 0.0 ? 2 : 0) + (out ? 1 : 0)].push_back(v.screen(c));
        ++m_drawnPoints;
        m_drawnOutliers += out ? 1 : 0;
    }
    auto drawBucket = [&](int b) {
        const QColor c = (b % 2) ? kOutlier : kKept;
        QPen pen(b < 2 ? withAlpha(c, 110) : c, b < 2 ? 3.0 : 4.0);
        pen.setCapStyle(Qt::RoundCap);
        p.setPen(pen);
        const auto& pts = buckets[b];
        p.drawPoints(pts.data(), static_cast<int>(pts.size()));
    };
    drawBucket(0);
    drawBucket(1);
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(withAlpha(mid, 120), 1.0, Qt::DotLine));
    p.drawPath(back);

    // The axes of the sensor through its origin (or the cloud's middle when that is far),
    // labelled at their positive ends; the hard-iron offset, the ellipsoid's middle, as a cross.
    const char* names[] = {"x", "y", "z"};
    const QPointF crossing = v.at(axes);
    for (int a = 0; a < 3; ++a) {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(a) * 1.2 * v.radius;
        const QPointF from = v.at(axes - e), to = v.at(axes + e);
        p.setPen(QPen(withAlpha(text, 150), 1.0));
        p.drawLine(from, to);
        const QPointF away = to - crossing;
        const double len = std::hypot(away.x(), away.y());
        const QPointF label =
            to + (len > 1e-6 ? away / len * 10.0 : QPointF(8, 0)) + QPointF(-3, 4);
        QFont bold = p.font();
        bold.setBold(true);
        p.save();
        p.setFont(bold);
        p.setPen(text);
        p.drawText(label, QString::fromLatin1(names[a]));
        p.restore();
    }
    if (!corrected && correction && (middle - axes).norm() > 0.02 * v.radius) {
        const QPointF c = v.at(middle);
        p.setPen(QPen(text, 1.5));
        p.drawLine(c + QPointF(-5, -5), c + QPointF(5, 5));
        p.drawLine(c + QPointF(-5, 5), c + QPointF(5, -5));
        p.drawText(c + QPointF(7, 12), tr("offset"));
    }
    p.setPen(QPen(mid, 1.2));
    p.drawPath(front);
    drawBucket(2);
    drawBucket(3);

    // The direction to turn next, as an arrow from the middle out past the surface.
    if (m_next && m_next->norm() > 0.0) {
        const Eigen::Vector3d d = m_next->normalized();
        Eigen::Vector3d tip;
        if (corrected)
            tip = 1.2 * field * d;
        else if (correction)
            tip = middle + 1.2 * (correction->output(field * d) - middle);
        else
            tip = middle + 1.2 * (v.radius - (middle - v.centre).norm()) * d;
        const QPointF a = v.at(corrected ? Eigen::Vector3d::Zero() : middle), b = v.at(tip);
        p.setPen(QPen(kArrow, 3.0, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(a, b);
        const QPointF dir = b - a;
        const double len = std::hypot(dir.x(), dir.y());
        if (len > 1.0) {
            const QPointF u = dir / len, n(-u.y(), u.x());
            const QPointF head[] = {b, b - u * 12.0 + n * 6.0, b - u * 12.0 - n * 6.0};
            p.setBrush(kArrow);
            p.drawPolygon(head, 3);
            p.setBrush(Qt::NoBrush);
        }
        // Said beside the tip, inside the view.
        const QString said = tr("turn here");
        QRectF box(b + QPointF(8, -6 - fm.ascent()),
                   QSizeF(fm.horizontalAdvance(said) + 2, fm.height()));
        box.moveRight(std::min(box.right(), area.right()));
        box.moveLeft(std::max(box.left(), area.left()));
        box.moveBottom(std::min(box.bottom(), area.bottom()));
        box.moveTop(std::max(box.top(), draw.top()));
        p.drawText(box, Qt::AlignLeft | Qt::AlignVCenter, said);
    }

    // The scale: a bar of a round field at the depth of the middle (nearer is larger).
    const double perNt = v.scale / v.radius;
    if (perNt > 0.0 && std::isfinite(perNt)) {
        const double want = 0.25 * draw.width() / perNt; // nT for a quarter of the width
        const double decade = std::pow(10.0, std::floor(std::log10(want)));
        const double nt = want >= 5 * decade ? 5 * decade : want >= 2 * decade ? 2 * decade : decade;
        const double length = nt * perNt;
        const QString said = nt >= 1000.0 ? tr("%1 µT").arg(nt / 1000.0) : tr("%1 nT").arg(nt);
        const double y = draw.bottom() - 4;
        const QPointF a(draw.left() + 6, y), b(draw.left() + 6 + length, y);
        p.setPen(QPen(text, 1.5));
        p.drawLine(a, b);
        p.drawLine(a + QPointF(0, -4), a + QPointF(0, 4));
        p.drawLine(b + QPointF(0, -4), b + QPointF(0, 4));
        p.drawText(QPointF(a.x(), y - 6), said);
        m_scaleText[corrected ? 1 : 0] = said;
    }

    // The sample now.
    if (m_live && (!corrected || correction)) {
        const Eigen::Vector3d y = corrected ? correction->correct(*m_live) : *m_live;
        const QPointF at = v.at(y);
        p.setPen(QPen(kLive, 2.5));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(at, 7.0, 7.0);
        p.setBrush(kLive);
        p.drawEllipse(at, 2.5, 2.5);
        p.setBrush(Qt::NoBrush);
    }
}

} // namespace magbench
