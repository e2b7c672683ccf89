#pragma once

#include <QWidget>

class QTableWidget;

namespace magbench {

class LivePlot;

/// The paper on screen: its section-2 scenario run live, the raw and corrected 1° sweep, the
/// shake error, and every figure beside the one the paper printed.
class PaperView : public QWidget
{
    Q_OBJECT

public:
    explicit PaperView(QWidget* parent = nullptr);

    int rows() const;
    QString cell(int row, int column) const;

protected:
    void showEvent(QShowEvent* event) override;

private:
    void run();

    QTableWidget* m_table;
    LivePlot* m_field;
    LivePlot* m_shake;
    bool m_done = false;
};

} // namespace magbench
