#include "CoveragePanel.h"

#include "CoverageMap.h"
#include "StepPicture.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QProgressBar>
#include <QSpacerItem>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace magbench {

CoveragePanel::CoveragePanel(QWidget* parent)
    : QWidget(parent), m_step(new QLabel), m_instruction(new QLabel), m_coverage(new QProgressBar),
      m_motion(new QLabel), m_picture(new StepPicture), m_counts(SphereCoverage::kCells, 0)
{
    QFont big = m_step->font();
    big.setPointSizeF(big.pointSizeF() * 1.3);
    big.setBold(true);
    m_step->setFont(big);
    m_instruction->setWordWrap(true);
    m_motion->setWordWrap(true);
    m_motion->setMinimumHeight(2 * m_motion->fontMetrics().lineSpacing()); // room for a hint
    m_coverage->setRange(0, 100);
    m_coverage->setFormat(tr("coverage %p %"));
    m_coverage->setToolTip(tr("The coverage gate's figure: the share of the 100 equal-area "
                              "cells of field directions that hold a sample, corrected by the "
                              "latest fit; the fit needs 70 % by default"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 4, 0, 0);
    // The step is said in the window's banner; here it is kept for what reads it.
    m_step->hide();
    layout->addWidget(m_step);
    auto* how = new QHBoxLayout; // the move drawn, and said
    how->addWidget(m_picture, 0, Qt::AlignTop);
    how->addWidget(m_instruction, 1);
    layout->addLayout(how);
    // The map is painted here, with its axis labels and legend: at least a readable strip, and
    // all that is left.
    const int line = fontMetrics().height();
    layout->addItem(
        new QSpacerItem(0, 72 + 2 * line + 8, QSizePolicy::Minimum, QSizePolicy::Expanding));
    setToolTip(tr("The field directions seen so far, in the sensor's frame. Across: the heading "
                  "about z (+x, +y, −x, −y); up and down: from +z (top) to −z (bottom). Each "
                  "cell is the same share of the sphere."));
    layout->addWidget(m_coverage);
    layout->addWidget(m_motion);
    setMinimumWidth(360);
    m_step->setText(tr("Connect a magnetometer to begin"));
}

QRect CoveragePanel::areaRect() const
{
    const int picture = m_picture->isHidden() ? 0 : m_picture->geometry().bottom();
    const int top = std::max(m_instruction->geometry().bottom(), picture) + 8;
    const int bottom = m_coverage->geometry().top() - 6;
    return QRect(0, top, width(), std::max(40, bottom - top));
}

QRect CoveragePanel::mapRect() const
{
    // Room on the left for the elevation labels, below for the heading labels and the legend.
    const QFontMetrics fm = fontMetrics();
    const QRect a = areaRect();
    const int left = fm.horizontalAdvance(QStringLiteral("−90°")) + 6;
    const int below = 2 * fm.height() + 6;
    return QRect(a.left() + left, a.top(), std::max(40, a.width() - left - fm.height() / 2),
                 std::max(24, a.height() - below));
}

double CoveragePanel::ringRadius() const
{
    const QRect r = mapRect();
    const double cell = std::sqrt(double(r.width()) * r.height() / SphereCoverage::kCells);
    return std::clamp(cell * 0.55, 6.0, r.height() / 2.0 - 2.0);
}

QRectF CoveragePanel::nextMoveRing() const
{
    if (!m_next)
        return {};
    // Around the target, kept whole inside the map: never clipped at the panel's edge nor over
    // the coverage bar (a ring is a region, not a point: a cell's shift does not mislead).
    const QRectF r = mapRect();
    const double radius = ringRadius(), edge = radius + 2.0;
    QPointF c = coverageMapPoint(*m_next, r);
    c.setX(std::clamp(c.x(), r.left() + edge, std::max(r.left() + edge, r.right() - edge)));
    c.setY(std::clamp(c.y(), r.top() + edge, std::max(r.top() + edge, r.bottom() - edge)));
    return QRectF(c - QPointF(radius, radius), QSizeF(2 * radius, 2 * radius));
}

std::vector<CoveragePanel::LegendEntry> CoveragePanel::legend() const
{
    const CoverageMapStyle style = CoverageMapStyle::fromPalette(palette());
    const QString thin =
        style.thinBelow <= 2 ? tr("one sample") : tr("1–%1 samples").arg(style.thinBelow - 1);
    std::vector<LegendEntry> out = {
        {tr("empty"), style.empty, {}}, {thin, style.thin, {}}, {tr("covered"), style.filled, {}}};
    // In a row under the heading labels, left to right.
    const QFontMetrics fm = fontMetrics();
    const QRect a = areaRect();
    const int h = fm.height(), box = std::max(8, h - 4);
    int x = mapRect().left();
    const int y = a.bottom() - h + 1;
    for (LegendEntry& e : out) {
        e.swatch = QRect(x, y + (h - box) / 2, box, box);
        x += box + 4 + fm.horizontalAdvance(e.text) + 14;
    }
    return out;
}

QStringList CoveragePanel::axisLabels() const
{
    // The heading of the field about z at 0°, 90°, 180°, 270°, 360°, and its elevation.
    return {QStringLiteral("+x"), QStringLiteral("+y"),  QStringLiteral("−x"),
            QStringLiteral("−y"), QStringLiteral("+x"),  QStringLiteral("90°"),
            QStringLiteral("0°"), QStringLiteral("−90°")};
}

void CoveragePanel::show(const CollectionSession& c, double coverage, bool stopped)
{
    const auto& steps = CollectionSession::steps();
    m_step->setText(
        tr("Step %1 of %2: %3").arg(c.stepIndex() + 1).arg(steps.size()).arg(c.step().title));
    m_instruction->setText(c.step().instruction);
    // Set once a refresh: a picture shown and hidden in turn would shake the layout.
    m_picture->setStep(c.finished() ? StepPicture::kDone
                       : stopped    ? StepPicture::kNone
                                    : c.stepIndex());
    // Once the collection is over the banner says PASS or FAIL: the picture's room goes to the
    // gates (all in view at 1024×640).
    const bool guiding = !(c.finished() || stopped);
    if (m_picture->isVisible() != guiding && isVisible())
        m_picture->setVisible(guiding);
    if (c.finished()) {
        m_step->setText(tr("Done: every gate passes"));
        m_instruction->setText(tr("Save the profile (Ctrl+S), or restart the collection (Ctrl+R) "
                                  "for another sensor."));
    } else if (stopped) { // finished on request: the guidance is over
        m_step->setText(tr("Finished on request"));
        m_instruction->setText(tr("The collection stopped with the gates as they stand. Restart "
                                  "(Ctrl+R) to collect again."));
    }
    m_coverage->setValue(static_cast<int>(std::lround(100.0 * coverage)));
    const MotionReading m = c.motion();
    const bool over = c.finished() || stopped;
    // Once the collection is over no sample reaches the meter: it says so, rather than
    // standing on the last rate as if the sensor still turned.
    const bool warn = !over && m.tooFast;
    m_motion->setText(
        over ? tr("idle: the collection is over, the sensor may rest · %1 of %2 samples kept")
                   .arg(c.accepted())
                   .arg(c.received())
             : tr("turning %1°/s · jitter %2 nT · %3 of %4 samples kept%5")
                   .arg(m.rateDegPerS, 0, 'f', 0)
                   .arg(m.jitterNt, 0, 'f', 1)
                   .arg(c.accepted())
                   .arg(c.received())
                   .arg(m.hint.isEmpty() ? QString() : QStringLiteral(" — ") + m.hint));
    if (warn != m_tooFast) { // a style sheet set 30 times a second would relayout each time
        m_tooFast = warn;
        m_motion->setStyleSheet(warn ? QStringLiteral("color: #b36b00; font-weight: bold")
                                     : QString());
    }
    m_motion->setToolTip(
        tr("How fast the field direction turns in the sensor (°/s; under %1°/s while a step "
           "says \"slowly\", under %2°/s otherwise), how much |B| jumps between samples, and "
           "the samples kept: a sample is kept for the fit only when its direction is at least "
           "%3° from every one kept so far, so holding still or going over covered directions "
           "adds nothing. All samples are plotted and recorded.")
            .arg(c.options().slowlyDegPerS, 0, 'f', 0)
            .arg(c.options().tooFastDegPerS, 0, 'f', 0)
            .arg(c.options().minSpacingDeg, 0, 'f', 0));
    for (int i = 0; i < SphereCoverage::kCells; ++i)
        m_counts[static_cast<std::size_t>(i)] = c.cells().count(i);
    m_next = stopped || c.finished() || c.accepted() == 0 ? std::nullopt : c.nextDirection();
    update();
}

void CoveragePanel::showRecording(const SphereCoverage& cells, double coverage, int samples)
{
    m_step->setText(tr("A recording, calibrated"));
    m_instruction->setText(tr("The corrected field directions of its %1 samples. Connect a "
                              "device to collect live again.")
                               .arg(samples));
    m_coverage->setValue(static_cast<int>(std::lround(100.0 * coverage)));
    m_motion->setText(tr("%1 samples, from a file: no motion to measure").arg(samples));
    m_motion->setToolTip(tr("A recording is on show: all of its samples were fitted"));
    if (m_tooFast) {
        m_tooFast = false;
        m_motion->setStyleSheet(QString());
    }
    m_picture->setStep(StepPicture::kNone);
    if (m_picture->isVisible() && isVisible())
        m_picture->setVisible(false);
    for (int i = 0; i < SphereCoverage::kCells; ++i)
        m_counts[static_cast<std::size_t>(i)] = cells.count(i);
    m_next.reset();
    update();
}

QString CoveragePanel::stepText() const
{
    return m_step->text();
}
QString CoveragePanel::motionText() const
{
    return m_motion->text();
}
QString CoveragePanel::motionToolTip() const
{
    return m_motion->toolTip();
}
int CoveragePanel::pictureStep() const
{
    return m_picture->step();
}
int CoveragePanel::coveragePercent() const
{
    return m_coverage->value();
}

void CoveragePanel::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF r = mapRect();
    const QPalette pal = palette();
    const CoverageMapStyle style = CoverageMapStyle::fromPalette(pal);
    drawCoverageMap(p, r, m_counts, style);

    // The axes: heading across (where the field points in the sensor's xy plane), elevation
    // from +z to −z (the map is equal-area, so the latitudes are not evenly spaced).
    const QFontMetrics fm = fontMetrics();
    const QStringList labels = axisLabels();
    p.setPen(pal.color(QPalette::WindowText));
    for (int i = 0; i < 5; ++i) {
        const double x = r.left() + r.width() * i / 4.0;
        const double w = fm.horizontalAdvance(labels[i]);
        const double left = std::clamp(x - w / 2, 0.0, width() - w);
        p.drawText(QPointF(left, r.bottom() + 2 + fm.ascent()), labels[i]);
    }
    const double lx = r.left() - 4;
    auto leftLabel = [&](const QString& text, double y) {
        p.drawText(QRectF(0, y - fm.height() / 2.0, lx, fm.height()),
                   Qt::AlignRight | Qt::AlignVCenter, text);
    };
    leftLabel(labels[5], r.top() + fm.height() / 2.0);
    leftLabel(labels[6], r.center().y());
    leftLabel(labels[7], r.bottom() - fm.height() / 2.0);

    // The legend: the same colours as the cells.
    for (const LegendEntry& e : legend()) {
        p.fillRect(e.swatch, e.colour);
        p.setPen(QPen(style.frame, 1));
        p.setBrush(Qt::NoBrush);
        p.drawRect(QRectF(e.swatch).adjusted(0.5, 0.5, -0.5, -0.5));
        p.setPen(pal.color(QPalette::WindowText));
        p.drawText(QPointF(e.swatch.right() + 5, e.swatch.center().y() + fm.ascent() / 2.0 - 1),
                   e.text);
    }

    if (m_next) {
        // The next move: a ring around the middle of the largest empty region, its words on
        // the side with room.
        const QRectF ring = nextMoveRing();
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(QColor(220, 50, 50), 3));
        p.drawEllipse(ring);
        const QString said = tr("turn here");
        const double w = fm.horizontalAdvance(said);
        const bool right = ring.right() + 4 + w <= r.right();
        const QPointF at(right ? ring.right() + 4 : ring.left() - 4 - w,
                         ring.center().y() + fm.ascent() / 2.0 - 1);
        p.setPen(Qt::NoPen);
        p.setBrush(style.background);
        p.drawRoundedRect(QRectF(at.x() - 2, at.y() - fm.ascent(), w + 4, fm.height()), 3, 3);
        p.setPen(QColor(220, 50, 50));
        p.drawText(at, said);
    }
}

} // namespace magbench
