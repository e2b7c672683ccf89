#pragma once

#include <QWidget>

namespace magbench {

/// The picture of a guidance step: the sensor as a board with its nose marked, and arrows for
/// the move (turn about the vertical, tip the nose, roll, tumble), or a tick when it is done.
/// Drawn with the palette's colours, so it reads on light and dark.
class StepPicture : public QWidget
{
    Q_OBJECT

public:
    /// What it shows: a step of CollectionSession::steps() (0–3), kDone, or kNone (blank).
    static constexpr int kDone = -1;
    static constexpr int kNone = -2;

    explicit StepPicture(QWidget* parent = nullptr);

    void setStep(int step);
    int step() const { return m_step; }

    QSize sizeHint() const override;

protected:
    void paintEvent(QPaintEvent*) override;

private:
    int m_step = kNone;
};

} // namespace magbench
