// The session on show is the operator's work: nothing of it is put away without asking (Quit,
// Restart, a connection, a recording), every live session is kept in the sessions folder, and
// the figures of a finished session are those of its recorded samples, as its certificate's.
#include "MainWindow.h"

#include "SessionsDialog.h"

#include "analysis/AttitudeShake.h"

#include <QCloseEvent>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>

namespace magbench {

bool MainWindow::mayPutAway(const QString& action)
{
    const CalibrationSession& w = work();
    if (!w.unsaved())
        return true;
    const bool loud = w.writtenUnsaved();
    const bool calibrated = w.result() != nullptr;
    QMessageBox box(loud ? QMessageBox::Warning : QMessageBox::Question,
                    loud ? tr("Written into the device, not saved") : tr("Unsaved work"),
                    tr("%1 puts this session away.").arg(action), QMessageBox::NoButton, this);
    box.setObjectName("unsavedWork");
    box.setInformativeText(w.unsavedText());
    QPushButton* save = nullptr;
    if (calibrated) {
        save = box.addButton(tr("Save…"), QMessageBox::AcceptRole);
        save->setObjectName("save");
    }
    QPushButton* discard = box.addButton(
        calibrated ? (loud ? tr("Discard (the device keeps it)") : tr("Discard")) : tr("Go on"),
        QMessageBox::DestructiveRole);
    discard->setObjectName("discard");
    QPushButton* cancel = box.addButton(QMessageBox::Cancel);
    cancel->setObjectName("cancel");
    box.setDefaultButton(loud || !save ? cancel : save);
    box.exec();
    if (box.clickedButton() == discard)
        return true;
    if (save && box.clickedButton() == save) {
        if (m_verify)
            closeVerification(); // the session's calibration is saved, not the one verified
        saveProfileAs();
        return !work().unsaved();
    }
    statusBar()->showMessage(tr("%1: not done, the session stays on show.").arg(action));
    return false;
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    // The window manager's close is Quit: asked the same.
    if (!mayPutAway(tr("Quitting"))) {
        event->ignore();
        return;
    }
    if (m_rememberGeometry) // a size given on the command line is not the user's
        QSettings().setValue("window/geometry", saveGeometry());
    event->accept();
}

void MainWindow::applySessionStore()
{
    m_controller.setSessionStore(m_bench.sessionsDir,
                                 static_cast<qint64>(m_bench.sessionsLimitMb) * 1000 * 1000);
}

void MainWindow::sessionsDialog()
{
    const auto& store = m_controller.sessionStore();
    if (!store) {
        QMessageBox::information(this, tr("Sessions"),
                                 tr("No sessions folder is set (File → Bench settings)."));
        return;
    }
    SessionsDialog dialog(
        *store,
        work().origin() == CalibrationSession::Origin::Live ? work().recordingPath() : QString(),
        this);
    if (dialog.exec() == QDialog::Accepted && !dialog.chosen().isEmpty())
        calibrateRecordingFile(dialog.chosen(), QStringLiteral("nT")); // as the recorder wrote it
}

void MainWindow::updateSessionShake()
{
    // Once, when the session is final (a recording, a finished collection): its figure is of
    // the samples its certificate and `calibrate --json` use, in double precision. Read back
    // and computed off the GUI thread (a long session's recording is large); a figure of a
    // session that went meanwhile is dropped.
    if (m_sessionShakeTried || work().origin() == CalibrationSession::Origin::None ||
        !work().final())
        return;
    m_sessionShakeTried = true;
    const CalibrationResult* fit = work().result();
    if (!fit)
        return;
    m_pool.start([this, source = work().sampleSource(m_controller.recordedNow()),
                  correction = fit->fit.correction, session = m_sessionGeneration] {
        QString error;
        std::optional<ShakeFigure> figure;
        if (const auto samples = readSessionSamples(source, &error))
            figure = shake::attitude(samples->output, correction, 1.0);
        QMetaObject::invokeMethod(this, [this, figure, error, session] {
            if (session != m_sessionGeneration)
                return;
            if (!figure) {
                statusBar()->showMessage(error); // the plotted span's figure stays
                return;
            }
            m_sessionShake = figure;
            m_plotted.reset(); // the legend says it at the next refresh
            m_shakeAtMs = -1;
        });
    });
}

} // namespace magbench
