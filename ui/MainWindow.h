#pragma once

#include "analysis/LiveTraces.h"
#include "calibration/BenchController.h"
#include "calibration/RecordingCalibration.h"
#include "device/CalibrationWriter.h"
#include "export/FirmwareExport.h"
#include "history/CalibrationHistory.h"
#include "profile/CalibrationProfile.h"

#include <atomic>
#include <limits>
#include <optional>

#include <QMainWindow>
#include <QThreadPool>

class QComboBox;
class QProgressBar;
class QProgressDialog;
class QTimer;

namespace magbench {

class ConnectionPanel;
class CoveragePanel;
class GatesPanel;
class HistoryPanel;
class LivePlot;
class PaperView;
class ResultPanel;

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
    /// Saves the current calibration and adds it to the history; false with a message when
    /// there is none or it fails (a history that cannot be written is said in the status bar).
    bool saveProfile(const QString& path, QString* error);
    /// The calibration certificate of the calibration on show, with its samples, as PDF.
    bool writeCertificate(const QString& path, QString* error);
    /// Opens a profile and applies it to the live stream, to verify a sensor: the corrected |B|
    /// then comes from the profile. False with a message that names the problem.
    bool openProfile(const QString& path, QString* error);
    /// Reads and calibrates a recording off the GUI thread, with a progress dialog that can
    /// cancel; the result replaces the live view until a device is connected again.
    void calibrateRecordingFile(const QString& path);
    /// Finishes the collection on request, the gates as they stand; false (and says why in the
    /// status bar) when there is too little to fit.
    bool finishNow();
    /// The calibration on show as a profile; empty with a message when there is none.
    std::optional<CalibrationProfile> currentProfile(QString* error) const;
    /// Exports the calibration on show for a firmware; the export's notes in *notes.
    bool exportProfile(const QString& path, ExportFormat format, QString* error,
                       QStringList* notes = nullptr);
    /// Writes the calibration on show into the connected device (MotionCal packet, confirmed
    /// by its echo); false with a message when it cannot start. The end comes as a message box
    /// and in lastWriteBack().
    bool writeToDevice(QString* error);
    const std::optional<WriteBackResult>& lastWriteBack() const { return m_writeBack; }
    /// Brings the plot tab with this title to the front; false when there is none.
    bool showTab(const QString& title);
    /// How much of the live stream the plots show (s); 0 for all of it. Kept in the settings.
    void setPlotSpan(double seconds);
    double plotSpan() const;
    bool recordingJobRunning() const { return m_job != nullptr; }
    /// The rms of the verified |B| against the profile's reference over the plotted window (nT);
    /// NaN without a profile or samples.
    double verificationRms() const { return m_verificationRms; }

    ConnectionPanel* connectionPanel() const { return m_connection; }
    CoveragePanel* coveragePanel() const { return m_coverage; }
    GatesPanel* gatesPanel() const { return m_gates; }
    LivePlot* fieldPlot() const { return m_field; }
    LivePlot* residualPlot() const { return m_residuals; }
    PaperView* paperView() const { return m_paper; }
    ResultPanel* resultPanel() const { return m_result; }
    HistoryPanel* historyPanel() const { return m_historyPanel; }
    LivePlot* shakePlot() const { return m_shake; }

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void refresh();
    void showFit();
    void saveProfileAs();
    void openProfileDialog();
    void openRecordingDialog();
    void exportDialog();
    void certificateDialog();
    void writeToDeviceAsked();
    void recordingDone(std::shared_ptr<const RecordingCalibration> run,
                       std::shared_ptr<const LiveTraces> traces, const QString& path);
    void showResult(const CalibrationResult& result, const QString& source);
    /// Takes the session's new samples into the live traces (a new connection starts them
    /// again) and gives them the current correction.
    void syncLiveTraces();
    /// Plots |B|, shake and the axes of the traces over [t0, t1], the reference as a line.
    void plot(const LiveTraces& traces, double t0, double t1, double reference);
    /// The calibration on show: the recording's when one is loaded, else the live one.
    const CalibrationResult* currentResult() const;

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
    ResultPanel* m_result = nullptr;
    QProgressBar* m_busy = nullptr;
    QProgressDialog* m_job = nullptr;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    std::shared_ptr<const RecordingCalibration> m_file; ///< a calibrated recording on show
    QString m_filePath;
    CalibrationWriter* m_writer;
    std::optional<WriteBackResult> m_writeBack;
    CalibrationHistory m_history;
    HistoryPanel* m_historyPanel = nullptr;
    QThreadPool m_pool;
    QTimer* m_refresh;
    int m_rawSeries = 0, m_correctedSeries = 0, m_referenceSeries = 0;
    int m_rawShake = 0, m_correctedShake = 0;
    int m_x = 0, m_y = 0, m_z = 0;
    LiveTraces m_live; ///< the whole live session, ready to plot at any span
    int m_liveGeneration = -1;
    std::shared_ptr<const LiveTraces> m_fileTraces; ///< the calibrated recording on show
    QComboBox* m_span = nullptr;
    /// What the plots were last drawn from: the same again is not drawn again (a stopped
    /// stream, a recording on show).
    struct PlotKey
    {
        const LiveTraces* traces = nullptr;
        std::uint64_t revision = 0;
        double t0 = 0, t1 = 0, reference = 0;
        int columns = 0;
        bool axes = false;
        bool operator==(const PlotKey&) const = default;
    };
    std::optional<PlotKey> m_plotted;
    std::optional<CalibrationProfile> m_verify;
    double m_verificationRms = std::numeric_limits<double>::quiet_NaN();
};

} // namespace magbench
