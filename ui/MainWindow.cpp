#include "MainWindow.h"

#include "ConnectionPanel.h"
#include "CoveragePanel.h"
#include "GatesPanel.h"
#include "HistoryPanel.h"
#include "LivePlot.h"
#include "PaperView.h"
#include "ResultPanel.h"

#include "analysis/LiveTraces.h"

#include "analysis/ShakeAnalysis.h"
#include "io/Units.h"
#include "profile/CalibrationProfile.h"

#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QProgressDialog>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace magbench {
namespace {

/// What the plots can show of the live stream (s); 0 is all of it.
constexpr double kSpans[] = {30.0, 300.0, 3600.0, 0.0};

} // namespace

MainWindow::MainWindow(BenchController& controller, QWidget* parent)
    : QMainWindow(parent), m_controller(controller), m_connection(new ConnectionPanel),
      m_coverage(new CoveragePanel), m_gates(new GatesPanel),
      m_field(new LivePlot(tr("Total field |B|"), tr("nT"))),
      m_shake(new LivePlot(tr("Shake error (adjacent-sample |ΔB|)"), tr("nT"))),
      m_xyz(new LivePlot(tr("Raw x, y, z"), tr("nT"))),
      m_residuals(new LivePlot(tr("Residuals of the fit (|B| − reference)"), tr("samples"), nullptr,
                               tr("residual (nT)"))),
      m_writer(new CalibrationWriter(controller.session(), this)), m_refresh(new QTimer(this))
{
    setWindowTitle(tr("MagBench — magnetometer calibration"));
    m_rawSeries = m_field->addSeries(tr("raw"), QColor(200, 80, 60));
    m_correctedSeries = m_field->addSeries(tr("corrected"), QColor(40, 120, 200));
    m_referenceSeries = m_field->addSeries(tr("reference"), QColor(128, 128, 128));
    m_rawShake = m_shake->addSeries(tr("raw"), QColor(200, 80, 60));
    m_correctedShake = m_shake->addSeries(tr("corrected"), QColor(40, 120, 200));
    m_x = m_xyz->addSeries(tr("x"), QColor(200, 60, 60));
    m_y = m_xyz->addSeries(tr("y"), QColor(60, 160, 60));
    m_z = m_xyz->addSeries(tr("z"), QColor(60, 90, 200));
    m_residualSeries = m_residuals->addSeries(tr("samples per bin"), QColor(40, 120, 200));

    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->addWidget(m_connection);
    leftLayout->addWidget(m_coverage, 1);
    leftLayout->addWidget(m_gates, 1);
    auto* plots = new QTabWidget;
    auto* live = new QWidget;
    auto* liveLayout = new QVBoxLayout(live);
    liveLayout->addWidget(m_field);
    liveLayout->addWidget(m_shake);
    plots->addTab(live, tr("Field and shake"));
    plots->addTab(m_xyz, tr("Raw axes"));
    plots->addTab(m_residuals, tr("Residuals"));
    m_result = new ResultPanel;
    plots->addTab(m_result, tr("Fit result"));
    m_historyPanel = new HistoryPanel(m_history);
    plots->addTab(m_historyPanel, tr("History"));
    {
        // The history lives where the settings say, else in the user's data directory.
        QString error;
        if (!m_history.open(QSettings().value("history/spec").toString(), &error))
            statusBar()->showMessage(tr("No calibration history: %1").arg(error));
        m_historyPanel->refresh();
    }
    connect(m_historyPanel, &HistoryPanel::openRequested, this,
            [this](const CalibrationProfile& p) {
                m_verify = p;
                statusBar()->showMessage(
                    tr("Verifying with the stored calibration of %1.").arg(p.sensorId));
            });
    m_paper = new PaperView;
    plots->addTab(m_paper, tr("The paper"));
    // How much time the plots show: the whole session is kept, so any span is at hand.
    m_span = new QComboBox;
    m_span->addItems({tr("Last 30 s"), tr("Last 5 min"), tr("Last hour"), tr("Everything")});
    m_span->setToolTip(tr("How much of the live stream the plots show"));
    m_span->setObjectName("plotSpan");
    plots->setCornerWidget(m_span, Qt::TopRightCorner);
    setPlotSpan(QSettings().value("plots/span", kSpans[0]).toDouble());
    connect(m_span, &QComboBox::currentIndexChanged, this, [this](int i) {
        QSettings().setValue("plots/span", kSpans[i]);
        refresh();
    });
    auto* split = new QSplitter;
    // On a small screen the left column scrolls rather than squeezing its texts together.
    auto* leftScroll = new QScrollArea;
    leftScroll->setWidget(left);
    leftScroll->setWidgetResizable(true);
    leftScroll->setFrameShape(QFrame::NoFrame);
    leftScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    leftScroll->setMinimumWidth(left->sizeHint().width() + 16);
    split->addWidget(leftScroll);
    split->addWidget(plots);
    split->setStretchFactor(1, 1);
    setCentralWidget(split);
    setMinimumSize(900, 600);

    auto* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open profile to verify…"), QKeySequence::Open, this,
                    &MainWindow::openProfileDialog);
    file->addAction(tr("&Calibrate a recording…"), QKeySequence(tr("Ctrl+L")), this,
                    &MainWindow::openRecordingDialog);
    file->addAction(tr("&Save profile…"), QKeySequence::Save, this, &MainWindow::saveProfileAs);
    file->addAction(tr("&Export for firmware…"), QKeySequence(tr("Ctrl+E")), this,
                    &MainWindow::exportDialog);
    file->addAction(tr("Calibration &certificate (PDF)…"), QKeySequence::Print, this,
                    &MainWindow::certificateDialog);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    auto* device = menuBar()->addMenu(tr("&Device"));
    device->addAction(tr("&Simulated magnetometer"), QKeySequence(tr("Ctrl+M")), this,
                      [this] { startSimulated(); });
    device->addAction(tr("&Disconnect"), QKeySequence(tr("Ctrl+D")), &m_controller,
                      &BenchController::disconnectDevice);
    device->addAction(tr("&Finish now"), QKeySequence(tr("Ctrl+Return")), this,
                      &MainWindow::finishNow);
    device->addAction(tr("&Write calibration to device"), QKeySequence(tr("Ctrl+W")), this,
                      &MainWindow::writeToDeviceAsked);
    device->addAction(tr("&Restart collection"), QKeySequence(tr("Ctrl+R")), &m_controller,
                      &BenchController::restartCollection);
    m_busy = new QProgressBar;
    m_busy->setRange(0, 0); // busy: a fit runs in the background
    m_busy->setMaximumWidth(120);
    m_busy->setFormat(tr("fitting"));
    m_busy->hide();
    statusBar()->addPermanentWidget(m_busy);
    connect(m_gates, &GatesPanel::finishRequested, this, &MainWindow::finishNow);
    connect(m_gates, &GatesPanel::saveRequested, this, &MainWindow::saveProfileAs);
    connect(m_gates, &GatesPanel::certificateRequested, this, &MainWindow::certificateDialog);
    connect(m_gates, &GatesPanel::writeRequested, this, &MainWindow::writeToDeviceAsked);
    connect(m_writer, &CalibrationWriter::progress, this,
            [this](const QString& m) { statusBar()->showMessage(m); });
    connect(m_writer, &CalibrationWriter::finished, this, [this](const WriteBackResult& r) {
        m_writeBack = r;
        statusBar()->showMessage(r.message);
        if (!r.confirmed)
            QMessageBox::warning(this, tr("Calibration not confirmed"), r.message);
    });

    connect(m_connection, &ConnectionPanel::simulateRequested, this, [this] { startSimulated(); });
    connect(m_connection, &ConnectionPanel::disconnectRequested, &m_controller,
            &BenchController::disconnectDevice);
    connect(m_connection, &ConnectionPanel::connectRequested, this,
            [this](const SessionOptions& o) {
                QString error;
                if (!m_controller.connectPort(o, &error))
                    m_connection->setStatus(LinkState::Failed, error);
            });
    connect(&m_controller, &BenchController::stateChanged, m_connection,
            &ConnectionPanel::setStatus);
    connect(&m_controller, &BenchController::stateChanged, this,
            [this](LinkState state, const QString& message) {
                if (state == LinkState::Open && m_file) {
                    m_file.reset(); // back to the live view
                    m_fileTraces.reset();
                    m_plotted.reset();
                    m_filePath.clear();
                }
                statusBar()->showMessage(message);
            });
    connect(&m_controller, &BenchController::reconnecting, this, [this](const QString& message) {
        m_connection->setStatus(LinkState::Failed, message);
        statusBar()->showMessage(message);
    });
    connect(&m_controller, &BenchController::fitUpdated, this, &MainWindow::showFit);
    connect(&m_controller, &BenchController::finished, this, [this] {
        statusBar()->showMessage(tr("Every gate passes: save the profile (Ctrl+S)."));
    });
    connect(m_refresh, &QTimer::timeout, this, &MainWindow::refresh);
    m_refresh->start(33); // ~30 Hz, whatever the sample rate

    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    statusBar()->showMessage(tr("Connect a magnetometer, or try the simulated one (Ctrl+M)."));
}

MainWindow::~MainWindow()
{
    if (m_cancel)
        *m_cancel = true; // a running recording job stops at its next iteration
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    QSettings().setValue("window/geometry", saveGeometry());
    event->accept();
}

void MainWindow::startSimulated(double rateHz)
{
    QString error;
    if (!m_controller.connectSimulated(BenchController::simulatedBench(rateHz), &error))
        m_connection->setStatus(LinkState::Failed, error);
}

void MainWindow::setPlotSpan(double seconds)
{
    const auto* it = std::find(std::begin(kSpans), std::end(kSpans), seconds);
    m_span->setCurrentIndex(it == std::end(kSpans) ? 0 : static_cast<int>(it - std::begin(kSpans)));
}

double MainWindow::plotSpan() const
{
    return kSpans[m_span->currentIndex()];
}

void MainWindow::syncLiveTraces()
{
    const DeviceSession& session = m_controller.session();
    const auto& samples = session.samples();
    if (session.generation() != m_liveGeneration || samples.size() < m_live.size()) {
        m_live.clear();
        m_liveGeneration = session.generation();
    }
    for (std::size_t i = m_live.size(); i < samples.size(); ++i)
        m_live.append(samples[i].t, samples[i].sample.nt);
    // Live samples are in nT, as the profiles' and the fit's corrections are.
    const CalibrationResult* fit = currentResult();
    m_live.setCorrection(m_verify ? std::optional(m_verify->correction)
                         : fit    ? std::optional(fit->fit.correction)
                                  : std::nullopt);
}

void MainWindow::refresh()
{
    m_busy->setVisible(m_controller.refitRunning() || m_job);
    if (m_file) { // a calibrated recording is on show, all of it
        if (m_fileTraces && !m_fileTraces->empty())
            plot(*m_fileTraces, m_fileTraces->firstTime(), m_fileTraces->lastTime(),
                 m_file->result.fit.fieldNt);
        return;
    }
    m_coverage->show(m_controller.collection());
    syncLiveTraces();
    m_live.advance(); // a new fit is drawn a step at a time over a long session
    if (m_live.empty())
        return;
    const double span = plotSpan(), t1 = m_live.lastTime();
    const double t0 = span > 0.0 ? std::max(m_live.firstTime(), t1 - span) : m_live.firstTime();
    const CalibrationResult* fit = currentResult();
    const double reference = m_verify ? m_verify->referenceFieldNt : fit ? fit->fit.fieldNt : 0.0;
    plot(m_live, t0, t1, reference);
    if (m_verify && m_live.updating()) { // a long session takes the profile a step at a time
        m_verificationRms = std::numeric_limits<double>::quiet_NaN();
        statusBar()->showMessage(
            tr("Verifying with %1: applying it to the session so far…").arg(m_verify->sensorId));
    } else if (m_verify) {
        m_verificationRms = m_live.correctedRms(reference, t0, t1);
        statusBar()->showMessage(tr("Verifying with %1: |B| rms %2 nT against %3 nT")
                                     .arg(m_verify->sensorId)
                                     .arg(m_verificationRms, 0, 'f', 1)
                                     .arg(reference, 0, 'f', 1));
    }
}

const CalibrationResult* MainWindow::currentResult() const
{
    if (m_file)
        return &m_file->result;
    const auto& fit = m_controller.collection().fit();
    return fit && fit->ok ? &*fit : nullptr;
}

void MainWindow::plot(const LiveTraces& traces, double t0, double t1, double reference)
{
    const int cols = m_field->columns();
    const PlotKey key{&traces, traces.revision(), t0, t1, reference, cols, m_xyz->isVisible()};
    if (m_plotted == key)
        return;
    m_plotted = key;
    for (LivePlot* p : {m_field, m_shake, m_xyz})
        p->setXRange(t0, std::max(t1, t0 + 1.0));
    m_field->setPoints(m_rawSeries, traces.decimate(LiveTraces::Raw, t0, t1, cols));
    m_shake->setPoints(m_rawShake, traces.decimate(LiveTraces::ShakeRaw, t0, t1, cols));
    m_field->setPoints(m_correctedSeries, traces.decimate(LiveTraces::Corrected, t0, t1, cols));
    m_shake->setPoints(m_correctedShake, traces.decimate(LiveTraces::ShakeCorrected, t0, t1, cols));
    m_field->setPoints(m_referenceSeries,
                       traces.corrected()
                           ? std::vector<QPointF>{QPointF(t0, reference), QPointF(t1, reference)}
                           : std::vector<QPointF>{});
    if (key.axes) { // a hidden tab costs nothing
        m_xyz->setPoints(m_x, traces.decimate(LiveTraces::X, t0, t1, cols));
        m_xyz->setPoints(m_y, traces.decimate(LiveTraces::Y, t0, t1, cols));
        m_xyz->setPoints(m_z, traces.decimate(LiveTraces::Z, t0, t1, cols));
    }
}

void MainWindow::showFit()
{
    if (m_file) // the live fit waits until the recording is put away
        return;
    const auto& live = m_controller.collection().fit();
    if (!live)
        return;
    if (!live->ok) {
        m_gates->setGates({}, tr("The fit failed: %1").arg(live->error));
        return;
    }
    showResult(*live, tr("Live collection"));
}

void MainWindow::showResult(const CalibrationResult& result, const QString& source)
{
    const CalibrationResult* fit = &result;
    m_result->show(result, source);
    // The residual histogram, drawn as steps.
    const Histogram h = shake::histogram(fit->fit.residuals, 40);
    if (!h.counts.empty()) {
        std::vector<QPointF> steps;
        const double w = (h.hi - h.lo) / static_cast<double>(h.counts.size());
        for (std::size_t i = 0; i < h.counts.size(); ++i) {
            steps.emplace_back(h.lo + w * i, h.counts[i]);
            steps.emplace_back(h.lo + w * (i + 1), h.counts[i]);
        }
        m_residuals->setXRange(h.lo, std::max(h.hi, h.lo + 1e-9));
        m_residuals->setPoints(m_residualSeries, steps);
    }
    QStringList failed;
    for (const Gate& g : fit->gates) {
        if (!g.pass)
            failed << g.label;
    }
    const QString summary = fit->passed ? tr("PASS — %1, residual %2 nT over %3 samples")
                                              .arg(scalarmodel::name(fit->fit.model))
                                              .arg(fit->fit.residualRms, 0, 'f', 1)
                                              .arg(fit->fit.samples)
                                        : tr("Not yet: %1 (as of the last fit, %2 samples)")
                                              .arg(failed.join(", "))
                                              .arg(fit->fit.samples);
    m_gates->setGates(fit->gates, summary);
}

bool MainWindow::showTab(const QString& title)
{
    auto* tabs = findChild<QTabWidget*>();
    for (int i = 0; tabs && i < tabs->count(); ++i) {
        if (tabs->tabText(i).compare(title, Qt::CaseInsensitive) == 0) {
            tabs->setCurrentIndex(i);
            return true;
        }
    }
    return false;
}

bool MainWindow::finishNow()
{
    if (m_file) {
        statusBar()->showMessage(tr("A recording is on show: connect a device to collect."));
        return false;
    }
    if (!m_controller.finishNow()) {
        statusBar()->showMessage(
            tr("Too little to fit yet: keep turning until at least 20 samples are kept."));
        return false;
    }
    const auto& fit = m_controller.collection().fit();
    statusBar()->showMessage(fit && fit->passed
                                 ? tr("Finished: every gate passes. Save the profile (Ctrl+S).")
                                 : tr("Finished on request: the gates as they stand. Save the "
                                      "profile (Ctrl+S) or restart (Ctrl+R)."));
    return true;
}

void MainWindow::openRecordingDialog()
{
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Calibrate a recording"), QString(),
                                     tr("Recordings (*.csv *.txt);;All files (*)"));
    if (!path.isEmpty())
        calibrateRecordingFile(path);
}

void MainWindow::calibrateRecordingFile(const QString& path)
{
    if (m_job)
        return; // one at a time; the dialog is modal anyway
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    m_job = new QProgressDialog(tr("Reading %1…").arg(path), tr("Cancel"), 0,
                                CalibrationOptions::kProgressSteps, this);
    m_job->setWindowTitle(tr("Calibrating a recording"));
    m_job->setWindowModality(Qt::WindowModal);
    m_job->setMinimumDuration(300); // a quick file never flashes a dialog
    m_job->setValue(0);
    connect(m_job, &QProgressDialog::canceled, this, [cancel = m_cancel] { *cancel = true; });
    CalibrationOptions options = m_controller.options().calibration;
    options.fit.cancel = [cancel = m_cancel] { return cancel->load(); };
    // Progress comes from the worker thread; the dialog is touched only here.
    options.progress = [this](int step, int, const QString& what) {
        QMetaObject::invokeMethod(this, [this, step, what] {
            if (m_job) {
                m_job->setValue(step);
                m_job->setLabelText(what);
            }
        });
    };
    // The pool is waited for before this window goes, and Qt drops calls queued to a deleted
    // object, so the worker may name `this`.
    m_pool.start([this, path, options] {
        auto run = std::make_shared<const RecordingCalibration>(
            calibrateRecording(path, QStringLiteral("auto"), options));
        // The plots' traces too: a long recording takes a moment, and not the window's.
        auto traces = run->ok ? std::make_shared<const LiveTraces>(plotTraces(*run)) : nullptr;
        QMetaObject::invokeMethod(this,
                                  [this, run, traces, path] { recordingDone(run, traces, path); });
    });
}

void MainWindow::recordingDone(std::shared_ptr<const RecordingCalibration> run,
                               std::shared_ptr<const LiveTraces> traces, const QString& path)
{
    const bool cancelled = m_cancel && *m_cancel;
    m_job->deleteLater();
    m_job = nullptr;
    m_cancel.reset();
    if (!run->ok) {
        if (!cancelled)
            QMessageBox::warning(this, tr("Not calibrated"), run->error);
        statusBar()->showMessage(cancelled ? tr("Cancelled.") : run->error);
        return;
    }
    m_file = run;
    m_filePath = QFileInfo(path).absoluteFilePath();
    m_fileTraces = std::move(traces);
    m_plotted.reset(); // new traces, perhaps where the last ones were
    refresh();
    showResult(run->result, tr("Recording"));
    m_coverage->showRecording(run->result.cells, run->result.coverage,
                              static_cast<int>(run->rawNt.size()));
    statusBar()->showMessage(tr("Recording calibrated: %1 samples, %2. Save the profile (Ctrl+S); "
                                "connect a device to go back to the live view.")
                                 .arg(run->rawNt.size())
                                 .arg(run->result.passed ? tr("PASS") : tr("FAIL")));
}

bool MainWindow::openProfile(const QString& path, QString* error)
{
    auto p = CalibrationProfile::load(path, error);
    if (!p)
        return false;
    m_verify = std::move(p);
    return true;
}

void MainWindow::openProfileDialog()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open calibration profile"),
                                                      QString(), tr("Profiles (*.json)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!openProfile(path, &error))
        QMessageBox::warning(this, tr("Not a usable profile"), error);
}

} // namespace magbench
