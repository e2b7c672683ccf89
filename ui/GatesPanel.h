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
    /// The table of gates is in view (there is a fit); before one, only the line above it.
    bool tableShown() const;
    /// A gate's tooltip: its figures, what it checks and what to do when it fails.
    static QString gateToolTip(const Gate& g);

private:
    QTableWidget* m_table;
    QLabel* m_verdict;
};

} // namespace magbench
