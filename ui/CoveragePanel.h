#pragma once

#include "calibration/CollectionSession.h"

#include <QColor>
#include <QStringList>
#include <QWidget>

class QLabel;
class QProgressBar;

namespace magbench {

/// The guidance: the step and its instruction, the coverage map of field directions in the
/// sensor's frame (100 equal-area cells: filled, thin, empty) with the next move, and the motion
/// meter with its hint.
class StepPicture;

class CoveragePanel : public QWidget
{
    Q_OBJECT

public:
    explicit CoveragePanel(QWidget* parent = nullptr);

    /// Shows the collection as it stands, its coverage the one figure the gate, the banner and
    /// the certificate give (CalibrationSession::coverage()); `stopped`: it ended (finished on
    /// request, or every gate passed), so there is no step and no next move.
    void show(const CollectionSession& collection, double coverage, bool stopped = false);
    /// Shows the coverage of a calibrated recording: no steps, no next move.
    void showRecording(const SphereCoverage& cells, double coverage, int samples);

    QString stepText() const;
    QString motionText() const;
    QString motionToolTip() const;
    /// The motion meter warns (in colour) that the sensor turns too fast for the step.
    bool motionWarning() const { return m_tooFast; }
    /// The step the picture shows (StepPicture's numbering).
    int pictureStep() const;
    int coveragePercent() const;
    /// A next move is drawn on the map ("turn here").
    bool hasNextMove() const { return m_next.has_value(); }

    /// What the map's colours mean, as drawn under it.
    struct LegendEntry
    {
        QString text;
        QColor colour;
        QRect swatch; ///< where its swatch is drawn, in the panel
    };
    std::vector<LegendEntry> legend() const;
    /// The labels of the map's axes (heading across, elevation up and down), as drawn.
    QStringList axisLabels() const;
    /// Where the map is drawn, and the next-move ring around its target (empty without one).
    QRect mapArea() const { return mapRect(); }
    QRectF nextMoveRing() const;

protected:
    void paintEvent(QPaintEvent*) override;

private:
    /// The room between the instruction and the coverage bar: the map, its labels, the legend.
    QRect areaRect() const;
    QRect mapRect() const;
    double ringRadius() const;

    QLabel* m_step;
    QLabel* m_instruction;
    QProgressBar* m_coverage;
    QLabel* m_motion;
    StepPicture* m_picture;
    std::vector<int> m_counts;
    std::optional<Eigen::Vector3d> m_next;
    bool m_tooFast = false;
};

} // namespace magbench
