#pragma once

#include "calibration/BenchController.h"
#include "profile/CalibrationProfile.h"

#include <limits>
#include <optional>

#include <QMainWindow>

class QTimer;

namespace magbench {

class ConnectionPanel;
class CoveragePanel;
class GatesPanel;
class LivePlot;
class PaperView;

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
    /// Opens a profile and applies it to the live stream, to verify a sensor: the corrected |B|
    /// then comes from the profile. False with a message that names the problem.
    bool openProfile(const QString& path, QString* error);
    /// The rms of the verified |B| against the profile's reference over the plotted window (nT);
    /// NaN without a profile or samples.
    double verificationRms() const { return m_verificationRms; }

    ConnectionPanel* connectionPanel() const { return m_connection; }
    CoveragePanel* coveragePanel() const { return m_coverage; }
    GatesPanel* gatesPanel() const { return m_gates; }
    LivePlot* fieldPlot() const { return m_field; }
    LivePlot* residualPlot() const { return m_residuals; }
    PaperView* paperView() const { return m_paper; }

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void refresh();
    void showFit();
    void saveProfileAs();
    void openProfileDialog();

    BenchController& m_controller;
    ConnectionPanel* m_connection;
    CoveragePanel* m_coverage;
    GatesPanel* m_gates;
    LivePlot* m_field;
    LivePlot* m_shake;
    LivePlot* m_xyz;
    LivePlot* m_residuals;
    int m_residualSeries = 0;
    PaperView* m_paper = nullptr;
    QTimer* m_refresh;
    int m_rawSeries = 0, m_correctedSeries = 0, m_referenceSeries = 0;
    int m_rawShake = 0, m_correctedShake = 0;
    int m_x = 0, m_y = 0, m_z = 0;
    std::optional<CalibrationProfile> m_verify;
    double m_verificationRms = std::numeric_limits<double>::quiet_NaN();
};

} // namespace magbench
