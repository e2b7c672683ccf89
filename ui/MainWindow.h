#pragma once

#include "calibration/BenchController.h"

#include <QMainWindow>

class QTimer;

namespace magbench {

class ConnectionPanel;
class CoveragePanel;
class GatesPanel;
class LivePlot;

/// The workstation window: panels and plots over a BenchController. It shows and asks; the
/// controller does the work. Plots are refreshed from the session's buffer at 30 Hz.
class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    explicit MainWindow(BenchController& controller, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Starts the built-in simulated magnetometer (the operator follows the guidance).
    void startSimulated(double rateHz = 200.0);
    /// Saves the current calibration; false with a message when there is none or it fails.
    bool saveProfile(const QString& path, QString* error);

    ConnectionPanel* connectionPanel() const { return m_connection; }
    CoveragePanel* coveragePanel() const { return m_coverage; }
    GatesPanel* gatesPanel() const { return m_gates; }
    LivePlot* fieldPlot() const { return m_field; }

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void refresh();
    void showFit();
    void saveProfileAs();

    BenchController& m_controller;
    ConnectionPanel* m_connection;
    CoveragePanel* m_coverage;
    GatesPanel* m_gates;
    LivePlot* m_field;
    LivePlot* m_shake;
    LivePlot* m_xyz;
    QTimer* m_refresh;
    int m_rawSeries = 0, m_correctedSeries = 0, m_referenceSeries = 0;
    int m_rawShake = 0, m_correctedShake = 0;
    int m_x = 0, m_y = 0, m_z = 0;
};

} // namespace magbench
