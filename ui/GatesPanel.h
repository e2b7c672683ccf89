#pragma once

#include "analysis/QualityGates.h"

#include <QWidget>

class QLabel;
class QTableWidget;

namespace magbench {

/// The quality gates as traffic lights, each with value and threshold, and the verdict.
class GatesPanel : public QWidget
{
    Q_OBJECT

public:
    explicit GatesPanel(QWidget* parent = nullptr);
    void setGates(const std::vector<Gate>& gates, const QString& summary);
    QString verdict() const;
    int rows() const;

Q_SIGNALS:
    /// "Finish now": fit what is collected and stop, the gates as they stand.
    void finishRequested();
    void saveRequested();
    void certificateRequested();
    void writeRequested();

private:
    QTableWidget* m_table;
    QLabel* m_verdict;
};

} // namespace magbench
