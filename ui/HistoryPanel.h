#pragma once

#include "profile/CalibrationProfile.h"

#include <QPointF>
#include <QWidget>

class QComboBox;
class QLabel;
class QTableWidget;

namespace magbench {

class CalibrationHistory;
class LivePlot;

/// The calibration history of one sensor at a time: its calibrations, two of them compared
/// (changes in units of their σ), and one parameter's drift over time.
class HistoryPanel : public QWidget
{
    Q_OBJECT

public:
    explicit HistoryPanel(CalibrationHistory& history, QWidget* parent = nullptr);

    /// Reads the sensors again and shows this one (or the first).
    void refresh(const QString& sensorId = QString());
    /// Compares two calibrations of the table by row.
    void compareRows(int a, int b);
    void showDrift(const QString& parameter);

    int calibrationRows() const;
    int comparisonRows() const;
    QString comparisonText(int row, int column) const;
    LivePlot* driftPlot() const { return m_drift; }
    /// The calibrations the drift chart draws (x in its axis' unit, y the value).
    const std::vector<QPointF>& driftPoints() const { return m_driftPoints; }
    QString message() const;
    /// The line above it all: which history, and a warning when its file is damaged.
    QString whereText() const;

Q_SIGNALS:
    /// "Open to verify": the stored profile of the selected calibration.
    void openRequested(const magbench::CalibrationProfile& profile);

private:
    void showWhere();
    void showSensor();

    CalibrationHistory& m_history;
    QLabel* m_where;
    QComboBox* m_sensor;
    QTableWidget* m_list;
    QTableWidget* m_compare;
    QComboBox* m_parameter;
    LivePlot* m_drift;
    QLabel* m_message;
    std::vector<qint64> m_ids;
    std::vector<QPointF> m_driftPoints;
    int m_value = 0, m_upper = 0, m_lower = 0;
};

} // namespace magbench
