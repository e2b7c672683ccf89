#include "CoveragePanel.h"

#include "CoverageMap.h"
#include "StepPicture.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QProgressBar>
#include <QSpacerItem>
#include <QVBoxLayout>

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
    m_coverage->setToolTip(tr("The share of the 100 equal-area cells of field directions that "
                              "hold a sample; the fit needs 70 % by default"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 4, 0, 0);
    // The step is said in the window's banner; here it is kept for what reads it.
    m_step->hide();
    layout->addWidget(m_step);
    auto* how = new QHBoxLayout; // the move drawn, and said
    how->addWidget(m_picture, 0, Qt::AlignTop);
    how->addWidget(m_instruction, 1);
    layout->addLayout(how);
    // The map is painted here: at least a readable strip, and all that is left.
    layout->addItem(new QSpacerItem(0, 72, QSizePolicy::Minimum, QSizePolicy::Expanding));
    layout->addWidget(m_coverage);
    layout->addWidget(m_motion);
    setMinimumWidth(360);
    m_step->setText(tr("Connect a magnetometer to begin"));
}

QRect CoveragePanel::mapRect() const
{
    const int picture = m_picture->isHidden() ? 0 : m_picture->geometry().bottom();
    const int top = std::max(m_instruction->geometry().bottom(), picture) + 8;
    const int bottom = m_coverage->geometry().top() - 8;
    return QRect(0, top, width(), std::max(40, bottom - top));
}

void CoveragePanel::show(const CollectionSession& c, bool stopped)
{
    const auto& steps = CollectionSession::steps();
    m_step->setText(
        tr("Step %1 of %2: %3").arg(c.stepIndex() + 1).arg(steps.size()).arg(c.step().title));
    m_instruction->setText(c.step().instruction);
    // Set once a refresh: a picture shown and hidden in turn would shake the layout.
    m_picture->setStep(c.finished() ? StepPicture::kDone
                       : stopped    ? StepPicture::kNone
                                    : c.stepIndex());
    if (c.finished()) {
        m_step->setText(tr("Done: every gate passes"));
        m_instruction->setText(tr("Save the profile (Ctrl+S), or restart the collection (Ctrl+R) "
                                  "for another sensor."));
    } else if (stopped) { // finished on request: the guidance is over
        m_step->setText(tr("Finished on request"));
        m_instruction->setText(tr("The collection stopped with the gates as they stand. Restart "
                                  "(Ctrl+R) to collect again."));
    }
    m_coverage->setValue(static_cast<int>(std::lround(100.0 * c.coverage())));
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
    m_motion->setToolTip(tr("A recording is on show: its samples were all fitted, the robust "
                            "loss weighing down the outliers"));
    if (m_tooFast) {
        m_tooFast = false;
        m_motion->setStyleSheet(QString());
    }
    m_picture->setStep(StepPicture::kNone);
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
    drawCoverageMap(p, r, m_counts, CoverageMapStyle::fromPalette(pal));
    const double radius = std::sqrt(r.width() * r.height() / SphereCoverage::kCells) * 0.3;
    p.setBrush(Qt::NoBrush);
    if (m_next) {
        // The next move: a ring around the middle of the largest empty region.
        const QPointF c = coverageMapPoint(*m_next, r);
        p.setPen(QPen(QColor(220, 50, 50), 3));
        p.drawEllipse(c, radius * 1.8, radius * 1.8);
        p.drawText(c + QPointF(radius * 2, 4), tr("turn here"));
    }
}

} // namespace magbench
