#pragma once

#include "analysis/CloudPoints.h"
#include "model/AffineModel.h"

#include <Eigen/Core>

#include <QWidget>

#include <optional>
#include <vector>

class QComboBox;
class QLabel;

namespace magbench {

/// The samples in 3-D, drawn with QPainter and its own projection (no GPU): the raw samples as
/// a point cloud around the fitted ellipsoid (a wireframe), and the corrected ones on the sphere
/// of the reference field, side by side or one of them. Each sample is coloured by whether the
/// fit kept it (within three times the fit's rms, or its robust δ) or found it far off; the live
/// sample is a marker and the direction to turn next an arrow. Drag to turn it, R or Home resets.
///
/// The window hands it what it holds at each refresh; it copies only what changed, thins the
/// samples to kMaxPoints, and draws when it is shown.
class CloudView : public QWidget
{
    Q_OBJECT

public:
    enum class Mode { Raw, Corrected, Both };
    /// Samples drawn at most per view; more are thinned (evenly over their order).
    static constexpr int kMaxPoints = 4000;

    explicit CloudView(QWidget* parent = nullptr);

    /// Nothing on show: the empty state.
    void clear();
    /// The samples the fit uses (nT, raw), in order; copied (thinned) when their number changed
    /// since the last call or after clear().
    void setSamples(const std::vector<Eigen::Vector3d>& rawNt);
    /// The correction on show and the field it corrects to (nT); `outlierNt`: a sample whose
    /// corrected |B| is further than this from the field is drawn as one the fit did not keep
    /// (0: none is).
    void setFit(const std::optional<AffineModel>& correction, double fieldNt, double outlierNt);
    /// Where to turn next, in the sensor frame (the coverage's frame: corrected once there is a
    /// fit); none when there is no next move.
    void setNextDirection(const std::optional<Eigen::Vector3d>& direction);
    /// The latest sample (nT, raw); none when nothing streams.
    void setLiveSample(const std::optional<Eigen::Vector3d>& rawNt);

    void setMode(Mode mode);
    Mode mode() const { return m_mode; }
    /// Back to the first view.
    void resetView();
    bool rotated() const;

    /// The sample points the last paint drew (over both views when both are shown).
    int drawnPoints() const { return m_drawnPoints; }
    /// The scale bar's label last drawn ("10 µT"), of the raw or the corrected view.
    QString scaleText(bool corrected) const { return m_scaleText[corrected ? 1 : 0]; }
    /// Of them, those drawn as not kept by the fit.
    int drawnOutliers() const { return m_drawnOutliers; }
    /// The samples held, after thinning (each view draws this many).
    int shownSamples() const { return static_cast<int>(m_points.raw().size()); }
    /// The samples given, before thinning.
    int givenSamples() const { return m_points.given(); }
    bool hasFit() const { return m_points.correction().has_value(); }
    bool hasNextMove() const { return m_next.has_value(); }
    QString emptyText() const;

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    struct Panel;
    void drawPanel(QPainter& p, const QRectF& area, bool corrected);
    QString m_scaleText[2]; ///< the scale bar's label last drawn, raw and corrected

    QComboBox* m_modeBox;
    QLabel* m_hint;
    Mode m_mode = Mode::Both;
    Eigen::Matrix3d m_rotation;
    std::optional<QPoint> m_drag;

    CloudPoints m_points{kMaxPoints}; ///< the samples, thinned, corrected when drawn
    std::optional<Eigen::Vector3d> m_next, m_live;
    int m_drawnPoints = 0, m_drawnOutliers = 0;
};

} // namespace magbench
