// What is on show: the sources (a port, the simulated magnetometer, a recording), each starting
// a new session; the banners, the link's line and the actions that follow from them. The bench
// settings: MainWindowBench.cpp; the profile verified over it: MainWindowVerify.cpp.
#include "MainWindow.h"

#include "CloudView.h"
#include "ConnectionPanel.h"
#include "CoveragePanel.h"
#include "GatesPanel.h"
#include "LivePlot.h"
#include "ResultPanel.h"
#include "VerdictBanner.h"

#include "calibration/ModelChoice.h"
#include "io/Units.h"

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMessageBox>
#include <QProgressDialog>
#include <QStatusBar>

#include <cmath>

namespace magbench {
namespace {

/// The failing gates of a result with their values and thresholds, then what to do about the
/// first: short enough for a banner.
QString failures(const CalibrationResult& r, bool live)
{
    if (!r.ok)
        return QObject::tr("the fit failed: %1").arg(r.error);
    QStringList failed;
    QString todo;
    for (const Gate& g : r.gates) {
        if (g.pass)
            continue;
        failed << g.brief();
        if (todo.isEmpty())
            todo = g.hint;
    }
    QString text = QObject::tr("%1.").arg(failed.join(QObject::tr("; ")));
    // A recording cannot be turned any more: what to do is to record again.
    if (!todo.isEmpty() && live)
        text += QObject::tr(" %1.").arg(todo.left(1).toUpper() + todo.mid(1));
    else if (!todo.isEmpty())
        text += QObject::tr(" Record the sensor again so that: %1.").arg(todo);
    // A part of the sphere: what the calibration can claim there, and that it claims nothing
    // outside it.
    if (!r.scope.isEmpty())
        text += QLatin1Char(' ') + r.scope;
    return text;
}

} // namespace

QString MainWindow::nT(double v)
{
    return QString::number(v, 'f', std::abs(v) >= 1000.0 ? 0 : 1);
}

// --- sources ------------------------------------------------------------------------------

void MainWindow::startSimulated(double rateHz)
{
    if (vehicleBusy() || !mayPutAway(tr("Starting the simulated magnetometer")))
        return;
    newVehicleLink(m_connection->compass()); // nothing of a vehicle before stays
    QString error;
    if (!m_controller.connectSimulated(BenchController::simulatedBench(rateHz), &error))
        m_connection->setStatus(LinkState::Failed, error);
}

void MainWindow::connectTo(SessionOptions options)
{
    // A text stream's units are the bench's; the other protocols carry their own.
    if (m_bench.units == QLatin1String("auto")) {
        options.guessTextUnits = true;
    } else if (const auto u = units::parse(m_bench.units, {}, nullptr)) {
        options.text.ntPerUnit = u->ntPerUnit;
    }
    // A port that is not there changes nothing: said, and the session stays on show.
    QString error;
    if (vehicleBusy())
        return;
    if (!SerialLink::precheck(options.serial.port, &error)) {
        error += QLatin1Char(' ') + tr("Pick a port from the list (Refresh updates it), or type "
                                       "its path. Nothing of the session on show changed.");
        m_connection->setStatus(LinkState::Failed, error);
        statusBar()->showMessage(error);
        return;
    }
    if (!mayPutAway(tr("Connecting to %1").arg(options.serial.port)))
        return;
    VehicleLink::prepare(options, m_connection->compass());
    newVehicleLink(m_connection->compass()); // a vehicle is asked afresh on each connection
    if (!m_controller.connectPort(options, &error)) {
        m_connection->setStatus(LinkState::Failed, error);
        statusBar()->showMessage(error);
    }
}

void MainWindow::clearSession()
{
    // A sensor saved is done: the next session's calibration must not be saved under its id by
    // mistake (the save asks for the new one).
    if (!m_savedSensor.isEmpty() && m_connection->sensorId() == m_savedSensor) {
        m_connection->setSensorId(QString());
        statusBar()->showMessage(
            tr("%1 is saved; type the next sensor's id (the sensor id is cleared).")
                .arg(m_savedSensor));
    }
    m_savedSensor.clear();
    m_sessionLot.clear(); // line mode sets the next sensor's after the session begins
    // What the sessions folder's limit did as this session began: said, never silent.
    const PruneResult& pruned = m_controller.lastPrune();
    if (!pruned.removed.isEmpty() || pruned.unsavedOverLimit > 0)
        statusBar()->showMessage(
            pruned.unsavedOverLimit > 0
                ? tr("The sessions folder holds %1 MB, over its limit, with %2 unsaved sessions "
                     "it does not remove: see File → Sessions….")
                      .arg(pruned.totalBytes / 1e6, 0, 'f', 1)
                      .arg(pruned.unsavedOverLimit)
                : tr("The sessions folder's limit removed the %1 oldest saved sessions.")
                      .arg(pruned.removed.size()));
    m_sessionShake.reset();
    m_sessionShakeTried = false;
    ++m_sessionGeneration;
    // The plots start again from the new session's first sample (a Restart on the same
    // connection kept drawing the last 30 s of the one before).
    m_live.clear();
    m_liveGeneration = m_controller.session().generation();
    m_liveTaken = m_controller.session().sampleCount();
    if (m_verify)
        m_verify->recording.reset();
    m_plotted.reset();
    m_gates->clear();
    m_result->clear();
    m_cloud->clear();
    m_residuals->setPoints(m_residualSeries, {});
    m_coverage->show(m_controller.collection(), work().coverage(), false);
    m_verificationRms = std::numeric_limits<double>::quiet_NaN();
    updateBenchLine();
    updateLink();
    updateVerdict();
    updateActions();
}

void MainWindow::restart()
{
    if (!mayPutAway(tr("Restart")))
        return;
    const bool hadRecording = shownRun() != nullptr;
    m_controller.restartCollection(); // a new session: clearSession() follows
    const PruneResult& pruned = m_controller.lastPrune();
    if (pruned.removed.isEmpty() && pruned.unsavedOverLimit == 0) // else that is said
        statusBar()->showMessage(hadRecording
                                     ? tr("The recording is put away: back to the live view.")
                                     : tr("Restarted: a new collection from nothing."));
}

bool MainWindow::finishNow()
{
    if (shownRun()) {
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
    refresh();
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

void MainWindow::calibrateRecordingFile(const QString& path, const QString& unitsGiven)
{
    if (m_job || !mayPutAway(tr("Opening a recording")))
        return; // one at a time; the dialog is modal anyway
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    m_job = new QProgressDialog(tr("Reading %1…").arg(path), tr("Cancel"), 0,
                                CalibrationOptions::kProgressSteps, this);
    m_job->setWindowTitle(tr("Calibrating a recording"));
    m_job->setWindowModality(Qt::WindowModal);
    m_job->setMinimumDuration(300); // a quick file never flashes a dialog
    m_job->setAutoClose(false);
    m_job->setValue(0);
    connect(m_job, &QProgressDialog::canceled, this, [cancel = m_cancel] { *cancel = true; });
    // The bench's reference and units, never a simulated session's.
    CalibrationOptions options = benchOptions().calibration;
    const QString referenceSource = options.referenceSource;
    const QString units = unitsGiven.isEmpty() ? m_bench.units : unitsGiven;
    options.fit.cancel = [cancel = m_cancel] { return cancel->load(); };
    // Progress comes from the worker thread; the dialog is touched only here. setValue() on a
    // modal dialog runs the event loop, where the job may end and the dialog go: nothing of it
    // is touched after.
    // The job may end inside that event loop: then the dialog is put away once setValue() has
    // returned (deleted inside it, setValue() went on reading its bar: a crash, seen when a
    // short file ended between two updates).
    options.progress = [this, job = m_job](int step, int, const QString& what) {
        QMetaObject::invokeMethod(this, [this, job, step, what] {
            if (!job || m_job != job)
                return;
            ++m_progressDepth;
            job->setLabelText(what);
            job->setValue(step);
            if (--m_progressDepth == 0 && job && m_job != job)
                job->deleteLater();
        });
    };
    // The pool is waited for before this window goes, and Qt drops calls queued to a deleted
    // object, so the worker may name `this`.
    m_pool.start([this, path, options, units, referenceSource] {
        auto run =
            std::make_shared<const RecordingCalibration>(calibrateRecording(path, units, options));
        // The plots' traces too: a long recording takes a moment, and not the window's.
        auto traces = run->ok ? std::make_shared<const LiveTraces>(plotTraces(*run)) : nullptr;
        QMetaObject::invokeMethod(this, [this, run, traces, path, referenceSource] {
            recordingDone(run, traces, path, referenceSource);
        });
    });
}

void MainWindow::recordingDone(std::shared_ptr<const RecordingCalibration> run,
                               std::shared_ptr<const LiveTraces> traces, const QString& path,
                               const QString& referenceSource)
{
    const bool cancelled = m_cancel && *m_cancel;
    // The progress dialog goes before anything is said: no message under a dialog at 0 %.
    if (QProgressDialog* job = m_job) {
        m_job = nullptr;
        // cancel() stops its timer too: hidden only, it showed itself again over the message
        // ("reading … 0 %" over an error whose OK did nothing).
        QObject::disconnect(job, &QProgressDialog::canceled, nullptr, nullptr);
        job->cancel();
        job->hide();
        if (m_progressDepth == 0) // else the update on the stack puts it away
            job->deleteLater();
    }
    m_cancel.reset();
    if (!run->ok) {
        statusBar()->showMessage(cancelled ? tr("Cancelled.") : run->error);
        if (!cancelled)
            QMessageBox::warning(this, tr("Not calibrated"), run->error);
        return;
    }
    // A new session on show: the recording's, with nothing of the live one.
    m_controller.showRecording(run, std::move(traces), path,
                               run->result.fit.fieldKnown ? referenceSource : QString());
    if (m_verify)
        verifyProfile(m_verify->profile, m_verify->label); // now over the recording
    m_plotted.reset();
    showResult(run->result, tr("Recording"), true);
    m_coverage->showRecording(run->result.cells, run->result.coverage,
                              static_cast<int>(run->rawNt.size()));
    updateBenchLine();
    refresh();
    statusBar()->showMessage(tr("Recording calibrated: %1 samples, %2. Save the profile (Ctrl+S); "
                                "Restart or connect a device to go back to the live view.")
                                 .arg(run->rawNt.size())
                                 .arg(run->result.passed ? tr("PASS") : tr("FAIL")));
}

// --- banners, the link's line, the actions -------------------------------------------------

MainWindow::Origin MainWindow::origin() const
{
    if (m_verify)
        return Origin::Profile;
    if (shownRun())
        return Origin::Recording;
    return currentResult() ? Origin::LiveSession : Origin::None;
}

QString MainWindow::whatLeft() const
{
    // What became of the calibration: saved (or not yet), and what the device said of a write.
    const CalibrationSession& w = work();
    QStringList said;
    said << (w.unsaved() ? tr("Save the profile next (Ctrl+S).")
                         : tr("Saved as %1 (sensor %2).")
                               .arg(QFileInfo(w.savedPath()).fileName(), w.savedSensor()));
    if (const QString written = writeOutcome(); !written.isEmpty())
        said << written;
    return said.join(QLatin1Char(' '));
}

QString MainWindow::writeOutcome() const
{
    if (const QString vehicle = vehicleWriteOutcome(); !vehicle.isEmpty())
        return vehicle; // parameters into a flight controller (MainWindowVehicle.cpp)
    const auto& last = work().lastWrite();
    if (!last)
        return QString();
    const QString held = m_writer->heldNow();
    // Sent is not held: the writer's own words after the verdict, once.
    QString why = last->message;
    const QString prefix = tr("Not confirmed: ");
    if (why.startsWith(prefix))
        why = why.mid(prefix.size());
    return last->alreadyHeld
               ? tr("Already held: the device echoed this calibration, nothing was sent.")
           : last->confirmed
               ? tr("Written into the device and confirmed by its echo%1.")
                     .arg(held.isEmpty() ? QString() : tr(": it holds %1").arg(held))
               : tr("Sent to the device, NOT confirmed — what it holds is not known: %1").arg(why);
}

void MainWindow::updateVerdict()
{
    using Kind = VerdictBanner::Kind;
    if (shownRun()) {
        const CalibrationResult& r = shownRun()->result;
        const QString found = asFoundLines();
        m_verdict->say(r.passed ? Kind::Pass : Kind::Fail,
                       tr("A recording, calibrated — %1").arg(r.passed ? tr("PASS") : tr("FAIL")),
                       (r.passed ? tr("%1, residual %2 nT over %3 samples. %4")
                                       .arg(rungText(r.fit.model, r.fit.weighting).shown,
                                            nT(r.fit.residualRms))
                                       .arg(r.fit.samples)
                                       .arg(whatLeft())
                                 : failures(r, false)) +
                           (found.isEmpty() ? QString() : QLatin1Char('\n') + found));
        return;
    }
    const CollectionSession& c = m_controller.collection();
    if (m_controller.stopped()) {
        const auto& fit = c.fit();
        // As found and as left, when the history holds the sensor: two lines under it.
        const QString found = asFoundLines();
        const QString after = found.isEmpty() ? QString() : QLatin1Char('\n') + found;
        if (fit && fit->ok && fit->passed)
            m_verdict->say(Kind::Pass, tr("PASS"),
                           tr("%1, residual %2 nT over %3 samples. %4")
                                   .arg(rungText(fit->fit.model, fit->fit.weighting).shown,
                                        nT(fit->fit.residualRms))
                                   .arg(fit->fit.samples)
                                   .arg(whatLeft()) +
                               after);
        else
            m_verdict->say(Kind::Fail, tr("FAIL"),
                           (fit ? failures(*fit, true) : tr("Nothing was fitted.")) +
                               QLatin1Char(' ') + tr("Restart (Ctrl+R) to collect again.") + after);
        return;
    }
    const LinkState link = m_controller.session().link().state();
    if (m_controller.reconnectingNow() && !portOpen(link)) {
        // Never "step 3, roll" to a device that is gone.
        m_verdict->say(Kind::Neutral, tr("Device lost — waiting for it"),
                       tr("%1 The %2 samples kept so far stay; the collection goes on when it "
                          "is back, or press Finish now (Ctrl+Return) to fit them.")
                           .arg(m_controller.session().link().message())
                           .arg(c.accepted()));
        return;
    }
    const bool linked = portOpen(link);
    if (m_controller.source() == BenchController::Source::None || !linked) {
        // Never "step 2, turn here" with nothing connected to turn.
        const QString why =
            link == LinkState::Failed ? m_controller.session().link().message() + ' ' : QString();
        m_verdict->say(Kind::Neutral, tr("Not connected"),
                       why + (c.accepted() > 0
                                  ? tr("The %1 samples kept so far are on show; connect to "
                                       "start a new collection.")
                                        .arg(c.accepted())
                                  : tr("Connect a magnetometer, or try the simulated one "
                                       "(Ctrl+M).")));
        return;
    }
    if (c.received() == 0) {
        // What stands in the way, when something does: bytes that do not decode, a silence.
        const DeviceSession& session = m_controller.session();
        const QString why = !session.undecodableMessage().isEmpty() ? session.undecodableMessage()
                            : session.link().state() == LinkState::NoData ? session.link().message()
                                                                          : session.formatSummary();
        m_verdict->say(Kind::Neutral, tr("Waiting for samples"), why);
        return;
    }
    m_verdict->say(
        Kind::Neutral,
        tr("Step %1 of %2").arg(c.stepIndex() + 1).arg(CollectionSession::steps().size()),
        tr("%1 · coverage %2 %").arg(c.step().title).arg(std::lround(100.0 * work().coverage())));
}

void MainWindow::updateLink()
{
    const DeviceSession& session = m_controller.session();
    const LinkState state = m_controller.session().link().state();
    const bool connected = portOpen(state) || m_controller.reconnectingNow();
    // The port the link opened last (a lost device may come back elsewhere). A pty has no baud
    // rate worth saying: the simulator is named by what it speaks.
    const auto protocol = session.protocol();
    const QString port = session.link().settings().port;
    const bool vehicle = m_vehicle && m_vehicle->active(); // a flight controller's ground station
    const QString summary =
        m_controller.source() == BenchController::Source::Simulated
            ? tr("Simulated magnetometer on %1 · %2")
                  .arg(port, protocol ? protocol::displayName(*protocol) : tr("starting"))
        : vehicle ? tr("%1 · %2").arg(port, m_vehicle->summary())
                  : tr("%1 · %2").arg(port, session.formatSummary());
    m_connection->setVehicle(vehicle, vehicle ? m_vehicle->compasses()
                                              : std::vector<VehicleLink::Compass>{});
    m_connection->setConnected(connected, summary, port);
    m_connectAction->setEnabled(!connected);
    m_disconnectAction->setEnabled(connected);
}

void MainWindow::updateActions()
{
    const Origin o = origin();
    const bool any = o != Origin::None;
    m_saveAction->setEnabled(any && o != Origin::Profile);
    m_saveAction->setToolTip(!any ? tr("Nothing to save yet: collect until the gates appear.")
                             : o == Origin::Profile
                                 ? tr("The profile on show is saved already; close the "
                                      "verification to save the live fit.")
                                 : tr("Save the calibration on show as a profile (Ctrl+S)."));
    m_certificateAction->setEnabled(any);
    m_exportAction->setEnabled(any);
    const WriteCheck w = checkWrite();
    m_writeAction->setEnabled(w.possible);
    m_writeAction->setToolTip(w.possible ? tr("Write the calibration on show into the device on "
                                              "%1; asks first (Ctrl+U).")
                                               .arg(w.port)
                                         : w.whyNot);
    const bool collecting = !shownRun() && m_controller.source() != BenchController::Source::None &&
                            !m_controller.stopped();
    m_finishAction->setEnabled(collecting && m_controller.collection().accepted() >= 20);
    m_finishAction->setToolTip(collecting ? tr("Fit what is collected and stop, the gates as they "
                                               "stand (Ctrl+Return).")
                                          : tr("Nothing is being collected."));
    m_restartAction->setEnabled(shownRun() ||
                                m_controller.source() != BenchController::Source::None);
}

void MainWindow::onPassed()
{
    statusBar()->showMessage(tr("Every gate passes: save the profile (Ctrl+S)."));
    if (m_bench.sound && !shownRun()) {
        QApplication::beep();
        ++m_chimes;
    }
    refresh();
}

} // namespace magbench
