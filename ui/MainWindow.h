#pragma once

#include "BenchSettings.h"
#include "Certificate.h"

#include "analysis/LiveTraces.h"
#include "calibration/BenchController.h"
#include "calibration/LineShift.h"
#include "calibration/RecordingCalibration.h"
#include "device/CalibrationWriter.h"
#include "device/ParameterWriter.h"
#include "device/VehicleWritePlan.h"
#include "export/FirmwareExport.h"
#include "calibration/AsFound.h"
#include "history/BenchHistory.h"
#include "history/CalibrationHistory.h"
#include "io/DisplayUnits.h"
#include "profile/CalibrationProfile.h"

#include <atomic>
#include <limits>
#include <optional>

#include <QElapsedTimer>
#include <QMainWindow>
#include <QPointer>
#include <QProgressDialog>
#include <QThreadPool>

class QAction;
class QComboBox;
class QLabel;
class QMenu;
class QProgressBar;
class QStackedWidget;
class QTabWidget;
class QTimer;

namespace magbench {

class CloudView;
class ConnectionPanel;
class CoveragePanel;
class GatesPanel;
class HistoryPanel;
class LinePanel;
class LivePlot;
class PaperView;
class ResultPanel;
class VerdictBanner;

/// What writing the calibration on show into the connected device would do: whether it can
/// at all, what the operator is told, and what is unusual about it (each needs "Write anyway").
struct WriteCheck
{
    bool possible = false;
    QString whyNot; ///< when it is not possible, in a sentence
    QString port, device, connectionSensor, calibration, verdict;
    QString held; ///< what the device's last echo says it holds; empty if it has not said
    QStringList unusual;
    QStringList notes; ///< what the packet changes (a frame turned to a symmetric matrix)
    /// The confirmation's text: the port, both sensor ids, the verdict and residual, and why it
    /// is unusual when it is.
    QString text() const;
};

/// The workstation window: panels and plots over a BenchController. It shows and asks; the
/// controller does the work. Plots are refreshed from the session's buffer at 30 Hz.
///
/// What is on show is one thing: the live session of the connected source, or a calibrated
/// recording; connecting, opening a recording and Restart each start it afresh. A profile being
/// verified is an overlay on it, with its own banner, until it is closed. Every action asks
/// what is on show whether it may act (the action bar is enabled from the same answers).
class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    /// Where the calibration on show comes from.
    enum class Origin { None, LiveSession, Recording, Profile };

    explicit MainWindow(BenchController& controller, QWidget* parent = nullptr);
    ~MainWindow() override;
    /// The size of a first run on a screen with this much room: 1280×820 where it fits, less
    /// where it does not (the title bar and the panel's share kept), never under 1024×640.
    static QSize defaultSize(const QSize& available);
    /// Whether the size on closing is kept for the next start (not one given by --size).
    void setGeometryRemembered(bool remembered) { m_rememberGeometry = remembered; }

    // --- sources: each starts a new session on show ---
    /// Starts the built-in simulated magnetometer (the operator follows the guidance).
    void startSimulated(double rateHz = 200.0);
    /// Reads and calibrates a recording off the GUI thread, with a progress dialog that can
    /// cancel; the result replaces the live view until a device is connected or Restart. The
    /// bench's units unless `units` names them (a stored session's are nT).
    void calibrateRecordingFile(const QString& path, const QString& units = {});
    /// File → Sessions…: the sessions kept, newest first, each to open as a recording.
    void sessionsDialog();
    /// The session on show (the engine's): what it is of, its recording, what left it.
    const CalibrationSession& work() const { return m_controller.work(); }
    /// Starts the collection afresh; a recording on show is put away.
    void restart();
    /// Finishes the collection on request, the gates as they stand; false (and says why in the
    /// status bar) when there is too little to fit.
    bool finishNow();

    // --- the bench ---
    const BenchSettings& benchSettings() const { return m_bench; }
    /// Takes bench settings for the sessions started from now on; kept in the settings when
    /// `remember`. False with the reason when the reference cannot be evaluated.
    bool setBenchSettings(const BenchSettings& settings, bool remember, QString* error);
    /// The bench settings dialog; applied when accepted.
    void benchSettingsDialog();
    /// The number of times the PASS sound was played.
    int chimes() const { return m_chimes; }

    // --- what is on show ---
    Origin origin() const;
    /// The calibration on show as a profile; empty with a message when there is none.
    std::optional<CalibrationProfile> currentProfile(QString* error) const;
    /// Opens a profile and applies it to what is on show (the live stream or the recording), to
    /// verify a sensor, under a banner with a Close button. False with a message that names the
    /// problem.
    bool openProfile(const QString& path, QString* error);
    void verifyProfile(const CalibrationProfile& profile, const QString& label);
    /// Back to the live fit (or the recording's): the verified profile is put away.
    void closeVerification();
    bool verifying() const { return m_verify.has_value(); }
    /// The rms of the verified |B| against the reference over the plotted window (nT); NaN
    /// without a profile or samples.
    double verificationRms() const { return m_verificationRms; }

    // --- what leaves the window ---
    /// Saves the calibration on show and adds it to the history; false with a message when
    /// there is none, it has no sensor id (the history keeps calibrations by sensor), or it
    /// fails. A history that cannot be written is said in the status bar. `disposition`
    /// "rejected" records a sensor rejected at a FAIL (line mode).
    bool saveProfile(const QString& path, QString* error, const QString& disposition = {});
    /// The calibration certificate of the calibration on show, with its samples, as PDF.
    bool writeCertificate(const QString& path, QString* error);
    /// What that certificate is drawn from: the profile, and the samples of the session on
    /// show (a live one's from its flight recording, as the window's figures).
    std::optional<CertificateInput> certificateInput(QString* error);
    /// Exports the calibration on show for a firmware (options: the instance); the export's
    /// notes in *notes.
    bool exportProfile(const QString& path, ExportFormat format, QString* error,
                       QStringList* notes = nullptr, const ExportOptions& options = {});
    WriteCheck checkWrite() const;
    /// Writes the calibration on show into the connected device (MotionCal packet, confirmed
    /// by its echo). Refused with the reason when checkWrite() says it cannot, or when it is
    /// unusual and not `anyway`. The end comes in the status bar and lastWriteBack().
    bool writeToDevice(QString* error, bool anyway = false);
    const std::optional<WriteBackResult>& lastWriteBack() const { return work().lastWrite(); }
    /// The flight controller on the link (MainWindowVehicle.cpp): a new one for each
    /// connection, inert unless the link is MAVLink.
    VehicleLink* vehicleLink() const { return m_vehicle; }
    /// The last parameter write into the vehicle of the session on show, as it ended.
    std::optional<ParameterWriteResult> lastVehicleWrite() const;

    // --- views ---
    /// Brings the plot tab with this title to the front; false when there is none.
    bool showTab(const QString& title);
    /// The titles of the plot tabs, in order.
    QStringList tabTitles() const;
    /// How much of the live stream the plots show (s); 0 for all of it. Kept in the settings.
    void setPlotSpan(double seconds);
    double plotSpan() const;
    bool recordingJobRunning() const { return m_job != nullptr; }
    /// The unit fields are shown in (View → Units); files and profiles stay in nT. Kept in the
    /// settings ("display/unit").
    DisplayUnit displayUnit() const { return m_unit; }
    void setDisplayUnit(DisplayUnit unit);

    ConnectionPanel* connectionPanel() const { return m_connection; }
    CoveragePanel* coveragePanel() const { return m_coverage; }
    GatesPanel* gatesPanel() const { return m_gates; }
    LivePlot* fieldPlot() const { return m_field; }
    /// The strip under the field plot: corrected |B| − reference, at its own scale.
    LivePlot* fieldResidualPlot() const { return m_fieldResidual; }
    LivePlot* axesPlot() const { return m_xyz; }
    LivePlot* residualPlot() const { return m_residuals; }
    PaperView* paperView() const { return m_paper; }
    CloudView* cloudView() const { return m_cloud; }
    ResultPanel* resultPanel() const { return m_result; }
    HistoryPanel* historyPanel() const { return m_historyPanel; }
    /// The bench's history (MainWindowHistory.cpp): opened from the bench settings; calibrations
    /// that wait for a shared server are sent every 30 s, and the status bar says how many wait.
    BenchHistory& benchHistory() { return m_benchHistory; }
    void openHistory();
    /// Sends what waits for the shared history now; the status bar follows.
    void syncHistory();
    QString waitingText() const;
    LivePlot* shakePlot() const { return m_shake; }
    /// Whether shakeFigure() is already that of the final session's samples (it is computed
    /// off the GUI thread once the session is final).
    bool sessionShakeShown() const { return m_sessionShake && !m_verify; }
    /// The paper's shake error per 1° of turn the legend gives: of the session's samples once
    /// it is final (the certificate's figure), else of what the plots show (shake::attitude).
    const ShakeFigure& shakeFigure() const
    {
        return sessionShakeShown() ? *m_sessionShake : m_shakeFigure;
    }
    VerdictBanner* verdictBanner() const { return m_verdict; }
    VerdictBanner* verifyBanner() const { return m_verifyBanner; }
    QLabel* benchLine() const { return m_benchLine; }
    QAction* saveAction() const { return m_saveAction; }
    QAction* certificateAction() const { return m_certificateAction; }
    QAction* exportAction() const { return m_exportAction; }
    QAction* writeAction() const { return m_writeAction; }
    QAction* finishAction() const { return m_finishAction; }
    QAction* restartAction() const { return m_restartAction; }
    QAction* connectAction() const { return m_connectAction; }
    QAction* disconnectAction() const { return m_disconnectAction; }
    /// The Help menu's quick guide (the steps, the gates, the shortcuts) and About.
    void showGuide();
    void showAbout();
    /// File → Export: the dialog of targets, after the checks of what is exported.
    void exportDialog();

    // --- line mode (MainWindowLine.cpp): one sensor after another ---
    /// View → Line mode: the plots give way to the line panel (the guidance and the gates stay).
    /// Switching in puts the session on show away, asked first when it holds unsaved work;
    /// false when the operator keeps it (Cancel).
    bool setLineMode(bool on);
    bool lineMode() const;
    LinePanel* linePanel() const { return m_linePanel; }
    QAction* lineModeAction() const { return m_lineAction; }
    const LineShift& lineShift() const { return m_shift; }

Q_SIGNALS:
    void displayUnitChanged(magbench::DisplayUnit unit);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    // MainWindow.cpp: layout and the live view
    void buildActions();
    void refresh();
    void showFit();
    /// `final`: the calibration is done (a recording, or a collection that stopped), so a
    /// failing gate is a FAIL and not a "not yet".
    void showResult(const CalibrationResult& result, const QString& source, bool final);
    /// Takes the session's new samples into the live traces (a new connection starts them
    /// again) and gives them the current correction.
    void syncLiveTraces();
    /// Plots |B|, shake and the axes of the traces over [t0, t1], the reference as a line.
    void plot(const LiveTraces& traces, double t0, double t1, double reference);
    /// The level the plots draw the reference line at, its legend set to say what it is.
    double plotReference();
    /// The calibration on show: the recording's when one is loaded, else the live one.
    const CalibrationResult* currentResult() const;
    /// Gives the 3-D view what is on show (when it is shown).
    void updateCloud();

    // MainWindowView.cpp: how the plots read
    /// View → Units.
    void buildViewMenu();
    void buildLanguageMenu(QMenu* view);
    void chooseLanguage(const QString& lang);
    /// The display unit to every plot and to the menu's check marks.
    void applyDisplayUnit();
    /// What the plots say around their data: the empty texts, the x axis (time or sample), and
    /// the span selector shown only where it acts.
    void updatePlotChrome();

    // MainWindowSession.cpp: sources, sessions, the verification, banners and actions
    void connectTo(SessionOptions options);
    /// Everything derived from the last session goes: collection view, gates, fit, verdict.
    void clearSession();
    void recordingDone(std::shared_ptr<const RecordingCalibration> run,
                       std::shared_ptr<const LiveTraces> traces, const QString& path,
                       const QString& referenceSource);
    void openRecordingDialog();
    void openProfileDialog();
    void updateVerification(double t0, double t1);
    void updateVerdict();
    /// Files a saved profile in the bench's history; what became of it, for the status bar.
    QString fileInHistory(const CalibrationProfile& profile);
    /// The profile's as found and as left (once per fit and sensor id; none for a stored one).
    void scoreAsFound(CalibrationProfile* profile) const;
    /// "As found (with calibration …): …\nAs left: …" of the calibration on show; empty when the
    /// history holds none of its sensor.
    QString asFoundLines() const;
    /// What became of the calibration on show: saved as what, and the device's echo of a write.
    QString whatLeft() const;
    /// What the device said of the last write of the session on show; empty before one.
    QString writeOutcome() const;
    void updateLink();
    void updateActions();
    void updateBenchLine();
    void onPassed();
    /// The reference field of what is on show (nT) and its source; empty when unknown.
    std::optional<std::pair<double, QString>> shownReference() const;
    /// A field as the banners show it: whole nT from 1 000 nT on, else one decimal.
    static QString nT(double v);
    CollectionOptions benchOptions() const;

    // MainWindowWork.cpp: the session on show put away only when the operator says so
    /// Asks before `action` puts away a session that holds unsaved work: Save / Discard /
    /// Cancel (a calibration written into a device, loudest). True when it may go.
    bool mayPutAway(const QString& action);
    /// The recording on show; nullptr for a live session.
    const RecordingCalibration* shownRun() const { return work().recording(); }
    /// The shake figure of the final session's samples, as its certificate computes it.
    void updateSessionShake();
    /// The sessions folder and its limit, from the bench settings, to the controller.
    void applySessionStore();

    // MainWindowOutputs.cpp: what leaves the window
    void saveProfileAs();
    void certificateDialog();
    void writeToDeviceAsked();
    /// Asks about something unusual; true when the operator chose `anyway` (Cancel is the
    /// default).
    bool askAnyway(const QString& title, const QString& text, const QString& anyway);
    /// Asks for a sensor id when there is none; false when the operator gives none.
    bool ensureSensorId(const QString& purpose);
    /// A save file dialog that proposes "SENSOR_DATE.ext" and adds the extension when none is
    /// typed; empty when cancelled.
    /// The output guard (outputRefusal) with what the window reads: false and why, or true.
    bool outputAllowed(const QString& path, bool replacesProfile, QString* error) const;
    QString askSavePath(const QString& title, const QString& filter, const QString& extension,
                        QString* chosenFilter = nullptr);

    // MainWindowVehicle.cpp: a flight controller's compass over MAVLink
    /// A new VehicleLink (and its ParameterWriter) on the controller's session, for compass 1…3.
    void newVehicleLink(int compass);
    void connectVehicleSignals();
    /// The link is MAVLink: Write to device is the vehicle's (parameters by PARAM_SET).
    bool vehicleWritePath() const;
    /// A parameter write runs: the link may not change now (said in the status bar).
    bool vehicleBusy();
    /// checkWrite() for a vehicle: the plan's refusal, or what would be written where.
    WriteCheck checkVehicleWrite(WriteCheck w, const CalibrationProfile& profile) const;
    VehicleWritePlan vehiclePlan(const CalibrationProfile& profile) const;
    bool writeToVehicle(QString* error, bool anyway);
    void vehicleWriteEnded(const ParameterWriteResult& result);
    /// The banner's words for the last vehicle write: each parameter old → new, its read-back.
    QString vehicleWriteOutcome() const;
    /// The operator chose another compass while connected: reconnect on it (asked first when
    /// unsaved samples would go).
    void chooseCompass(int compass);
    /// The vehicle's own |B| over the last `seconds` of samples.
    OwnField ownFieldOverLast(double seconds, double fieldNt) const;
    VehicleLink* m_vehicle = nullptr;
    ParameterWriter* m_parameterWriter = nullptr;
    struct VehicleWrite
    {
        quint64 session = 0; ///< CalibrationSession::identity() it belongs to
        QString compass;     ///< VehicleCompass::describe() of where it went
        std::optional<ParameterWriteResult> result; ///< empty while it runs
        OwnField before;
        std::optional<OwnField> after;
        double fieldNt = 0.0; ///< the reference the own |B| is judged against
    };
    std::optional<VehicleWrite> m_vehicleWrite;

    BenchController& m_controller;
    BenchSettings m_bench;
    ConnectionPanel* m_connection;
    CoveragePanel* m_coverage;
    GatesPanel* m_gates;
    VerdictBanner* m_verdict;
    VerdictBanner* m_verifyBanner;
    QLabel* m_benchLine = nullptr;
    LivePlot* m_field;
    LivePlot* m_shake;
    LivePlot* m_xyz;
    LivePlot* m_residuals;
    int m_residualSeries = 0;
    LivePlot* m_fieldResidual;
    int m_fieldResidualSeries = 0, m_fieldResidualZero = 0;
    QTabWidget* m_tabs = nullptr;
    DisplayUnit m_unit = DisplayUnit::NanoTesla;
    /// The recording whose x axis was decided, and whether it has times (else: sample index).
    const RecordingCalibration* m_xAxisFor = nullptr;
    bool m_xAxisTimed = true;
    PaperView* m_paper = nullptr;
    CloudView* m_cloud = nullptr;
    ResultPanel* m_result = nullptr;
    QProgressBar* m_busy = nullptr;
    QPointer<QProgressDialog> m_job;
    int m_progressDepth = 0; ///< progress updates of m_job on the stack (setValue() runs events)
    std::shared_ptr<std::atomic<bool>> m_cancel;
    CalibrationWriter* m_writer;
    /// The bench's history (bench settings), with its queue for a shared server out of reach.
    BenchHistory m_benchHistory;
    CalibrationHistory& m_history = m_benchHistory.history();
    QLabel* m_waiting = nullptr; ///< "3 waiting for the shared history"; hidden when none waits
    QTimer* m_syncTimer = nullptr;
    /// As found and as left of the calibration on show, scored once per fit (the history read).
    struct Scored
    {
        quint64 session = 0; ///< which calibration: its session and revision
        int revision = -1;
        QString sensorId;
        std::optional<AsFound> asFound;
        std::optional<SensorReading> asLeft;
    };
    mutable Scored m_scored;
    bool m_rememberGeometry = true;
    HistoryPanel* m_historyPanel = nullptr;
    QThreadPool m_pool;
    QTimer* m_refresh;
    QAction* m_saveAction = nullptr;
    QAction* m_certificateAction = nullptr;
    QAction* m_exportAction = nullptr;
    QAction* m_writeAction = nullptr;
    QAction* m_finishAction = nullptr;
    QAction* m_restartAction = nullptr;
    QAction* m_connectAction = nullptr;
    QAction* m_disconnectAction = nullptr;
    QAction* m_lineAction = nullptr;
    int m_rawSeries = 0, m_correctedSeries = 0, m_referenceSeries = 0;
    int m_rawShake = 0, m_correctedShake = 0;
    int m_x = 0, m_y = 0, m_z = 0;
    LiveTraces m_live; ///< the live session, ready to plot at any span (older parts decimated)
    int m_liveGeneration = -1;
    std::size_t m_liveTaken = 0;  ///< the session's samples appended to m_live
    int m_warningGeneration = -1; ///< the device session whose recording failed
    int m_chimes = 0;
    /// The sensor id the session on show was saved under: the next session is another sensor's.
    QString m_savedSensor;
    /// The lot the sensor on show was scanned into (line mode); empty when none.
    QString m_sessionLot;

    // MainWindowLine.cpp: line mode
    enum class LinePhase { Idle, Collecting, NotSaved, Writing, Failed };
    void buildLineMode();
    void lineIdEntered(const QString& typed);
    void startLineSensor(const QString& id);
    void lineRetry();
    void lineReject();
    /// From refresh(): the end of the sensor's collection, and what the panel says while it runs.
    void updateLine();
    void linePassed();
    void lineFailed();
    void lineWriteEnded();
    void showLineCounters();
    bool lineConnected() const;
    /// What the panel asks for first: the device, or the sensor id.
    QString linePrompt(bool connected) const;
    LinePanel* m_linePanel = nullptr;
    QStackedWidget* m_rightStack = nullptr;
    LineShift m_shift;
    LinePhase m_linePhase = LinePhase::Idle;
    QElapsedTimer m_lineClock;
    QString m_lineLast; ///< the sensor whose verdict the panel shows
    QString m_lineSaid; ///< what its PASS did (saved, certificate), before the device's part
    std::optional<ShakeFigure> m_sessionShake; ///< of the final session's samples
    bool m_sessionShakeTried = false;
    int m_sessionGeneration = 0; ///< counts the sessions shown: a late figure of one is dropped

    /// A profile applied to what is on show, to verify a sensor.
    struct Verification
    {
        CalibrationProfile profile;
        QString label; ///< the file, or the history entry
        /// The recording on show with this correction, once built off the GUI thread.
        std::shared_ptr<const LiveTraces> recording;
        int generation = 0;
    };
    int m_verifyGeneration = 0;
    std::optional<Verification> m_verify;
    double m_verificationRms = std::numeric_limits<double>::quiet_NaN();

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
    /// The shake figure shown, computed at most once a second while the stream grows.
    ShakeFigure m_shakeFigure;
    const LiveTraces* m_shakeTraces = nullptr;
    bool m_shakeCorrected = false;
    qint64 m_shakeAtMs = -1;
    double m_shakeSpan = 0.0;
    bool m_shakeStale = false; ///< a throttled call left newer samples out
    QString m_correctedLabel = tr("corrected");
    void plotShake(const LiveTraces& traces, double t0, double t1, int columns);
};

} // namespace magbench
