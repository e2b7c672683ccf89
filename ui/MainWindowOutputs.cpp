// What leaves the window: the profile saved (and kept in the history), the calibration
// certificate, the firmware exports and the write into the connected device.
#include "MainWindow.h"

#include "Certificate.h"
#include "ConnectionPanel.h"
#include "HistoryPanel.h"
#include "io/AtomicFile.h"
#include "profile/CalibrationProfile.h"

#include <QFileDialog>
#include <QMessageBox>
#include <QStatusBar>

namespace magbench {

bool MainWindow::saveProfile(const QString& path, QString* error)
{
    const auto p = currentProfile(error);
    if (!p || !p->save(path, error))
        return false;
    QString why;
    const auto id = m_history.isOpen() ? m_history.add(*p, &why) : std::nullopt;
    if (id) {
        m_historyPanel->refresh(p->sensorId);
        statusBar()->showMessage(tr("Saved %1; calibration %2 of %3 in the history.")
                                     .arg(path)
                                     .arg(*id)
                                     .arg(p->sensorId));
    } else {
        statusBar()->showMessage(
            tr("Saved %1, but not in the history: %2")
                .arg(path, m_history.isOpen() ? why : tr("the history is not open")));
    }
    return true;
}

bool MainWindow::writeCertificate(const QString& path, QString* error)
{
    const auto p = currentProfile(error);
    if (!p)
        return false;
    CertificateInput input{*p, {}, {}};
    if (m_file) {
        input.rawNt = m_file->rawNt;
        if (m_file->recording.time.size() == m_file->rawNt.size())
            input.t = m_file->recording.time;
    } else {
        input.rawNt = m_controller.collection().acceptedSamples();
    }
    return writeCertificatePdf(input, path, error);
}

void MainWindow::certificateDialog()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Calibration certificate"),
                                                      QString(), tr("PDF (*.pdf)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!writeCertificate(path, &error))
        QMessageBox::warning(this, tr("No certificate"), error);
    else
        statusBar()->showMessage(tr("Certificate written to %1").arg(path));
}

bool MainWindow::exportProfile(const QString& path, ExportFormat format, QString* error,
                               QStringList* notes)
{
    const auto p = currentProfile(error);
    if (!p)
        return false;
    const ExportResult r = magbench::exportProfile(*p, format);
    if (!r.ok) {
        *error = r.error;
        return false;
    }
    if (notes)
        *notes = r.notes;
    return writeFileAtomically(path, r.bytes, error);
}

bool MainWindow::writeToDevice(QString* error)
{
    const auto p = currentProfile(error);
    if (!p)
        return false;
    if (m_controller.session().link().state() != LinkState::Open) {
        *error = tr("No device is connected: connect the magnetometer the calibration is for.");
        return false;
    }
    if (m_controller.session().protocol() != Protocol::MotionCal &&
        m_controller.session().protocol() != Protocol::Uni) {
        *error = tr("This device does not speak the MotionCal protocol, so it cannot take the "
                    "calibration over serial; use File → Export for firmware instead.");
        return false;
    }
    const ExportResult r = magbench::exportProfile(*p, ExportFormat::MotionCal);
    const auto packet = r.ok ? CalibrationPacket::fromBytes(r.bytes, error) : std::nullopt;
    if (!packet) {
        if (!r.ok)
            *error = r.error;
        return false;
    }
    if (m_writer->running()) {
        *error = tr("A write is already under way.");
        return false;
    }
    m_writeBack.reset();
    m_writer->write(*packet);
    return true;
}

void MainWindow::writeToDeviceAsked()
{
    QString error;
    if (!writeToDevice(&error))
        QMessageBox::warning(this, tr("Not written"), error);
}

void MainWindow::exportDialog()
{
    struct Choice
    {
        ExportFormat format;
        QString filter;
    };
    const std::vector<Choice> choices{
        {ExportFormat::MotionCal, tr("MotionCal / NXPMotionSense / Adafruit packet (*.bin)")},
        {ExportFormat::ArduPilot, tr("ArduPilot Mission Planner parameters (*.param)")},
        {ExportFormat::Px4, tr("PX4 QGroundControl parameters (*.params)")},
        {ExportFormat::CHeader, tr("C header (*.h)")},
        {ExportFormat::Json, tr("MagBench profile (*.json)")},
    };
    QStringList filters;
    for (const auto& c : choices)
        filters << c.filter;
    QString chosen;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export for firmware"), QString(),
                                                      filters.join(";;"), &chosen);
    if (path.isEmpty())
        return;
    const auto it = std::find_if(choices.begin(), choices.end(),
                                 [&](const Choice& c) { return c.filter == chosen; });
    QString error;
    QStringList notes;
    if (!exportProfile(path, it == choices.end() ? ExportFormat::Json : it->format, &error, &notes))
        QMessageBox::warning(this, tr("Not exported"), error);
    else
        QMessageBox::information(this, tr("Exported"),
                                 tr("Written %1.").arg(path) + "\n\n" + notes.join("\n\n"));
}

std::optional<CalibrationProfile> MainWindow::currentProfile(QString* error) const
{
    const CalibrationResult* fit = currentResult();
    if (!fit) {
        *error = tr("There is no calibration yet: collect until the gates appear.");
        return std::nullopt;
    }
    CalibrationProfile p = CalibrationProfile::fromCalibration(
        *fit, m_file ? m_file->units : InputUnits{}, m_connection->sensorId(),
        fit->fit.fieldKnown ? QStringLiteral("given")
                            : QStringLiteral("unknown (scale not absolute)"));
    p.operatorName = m_connection->operatorName();
    if (m_file)
        p.recording = m_filePath;
    return p;
}

void MainWindow::saveProfileAs()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Save calibration profile"),
                                                      QString(), tr("Profiles (*.json)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!saveProfile(path, &error)) // which says where it went, history included
        QMessageBox::warning(this, tr("Not saved"), error);
}

} // namespace magbench
