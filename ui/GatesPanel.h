#pragma once

#include "analysis/QualityGates.h"

#include <QWidget>

class QLabel;
class QTableWidget;

namespace magbench {

/// The quality gates as traffic lights, each with value and threshold, under a line that says
/// which fit they are of. The actions that follow a calibration are the window's action bar.
class GatesPanel : public QWidget
{
    Q_OBJECT

public:
    explicit GatesPanel(QWidget* parent = nullptr);
    void setGates(const std::vector<Gate>& gates, const QString& summary);
    /// No gates: a new session, nothing fitted yet.
    void clear();
    QString verdict() const;
    int rows() const;

private:
    QTableWidget* m_table;
    QLabel* m_verdict;
};

} // namespace magbench
