#pragma once

#include <QWidget>

class QLabel;
class QTableWidget;

namespace magbench {

struct CalibrationResult;

/// The fit in full: the model ladder with the recommendation, the chosen model's parameters ± σ
/// in natural units, their correlations and the identifiability verdict.
class ResultPanel : public QWidget
{
    Q_OBJECT

public:
    explicit ResultPanel(QWidget* parent = nullptr);
    void show(const CalibrationResult& result, const QString& source);
    /// Nothing fitted: a new session.
    void clear();

    QString headline() const;
    QString verdict() const;
    int ladderRows() const;
    int parameterRows() const;
    /// A cell's text of the parameter table (column 0 name, 1 value, 2 σ).
    QString parameterText(int row, int column) const;

private:
    QLabel* m_headline;
    QTableWidget* m_ladder;
    QTableWidget* m_parameters;
    QTableWidget* m_correlation;
    QLabel* m_verdict;
};

} // namespace magbench
