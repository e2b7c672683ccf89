// What leaves the window: the profile saved (and kept in the history), the calibration
// certificate, the firmware exports and the write into the connected device — each of the
// calibration on show, each guarded: a FAIL, a missing sensor id or another sensor's
// calibration is asked about in words that say what is unusual.
#include "MainWindow.h"

#include "Certificate.h"
#include "ConnectionPanel.h"
#include "ExportDialog.h"
#include "HistoryPanel.h"
#include "field/ReferenceField.h"
#include "io/AtomicFile.h"
#include "io/OutputGuard.h"
#include "io/SafeText.h"
#include "profile/CalibrationProfile.h"

#include <QDate>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>

#include <cmath>

namespace magbench {
namespace {

QString verdictOf(const CalibrationProfile& p)
{
    const double rms = p.quality.value("residual_rms_nT").toDouble(NAN);
    const QString residual =
        std::isfinite(rms) ? QObject::tr(", residual %1 nT").arg(rms, 0, 'f', 1) : QString();
    return (p.passed() ? QObject::tr("PASS") : QObject::tr("FAIL")) + residual;
}

} // namespace

QString WriteCheck::text() const
{
    QStringList lines{
        QObject::tr("Write this calibration into the device?"),
        QString(),
        QObject::tr("Port: %1 — %2").arg(port, device),
        QObject::tr("Connected sensor: %1")
            .arg(connectionSensor.isEmpty() ? QObject::tr("no sensor id typed") : connectionSensor),
        QObject::tr("Calibration: %1").arg(calibration),
        QObject::tr("Verdict: %1").arg(verdict),
        QString(),
        held.isEmpty() ? QObject::tr("The device holds now: not echoed yet (it is read before "
                                     "writing; a device that holds this calibration already is "
                                     "not written again).")
                       : QObject::tr("The device holds now: %1. It is replaced.").arg(held),
    };
    for (const QString& n : notes)
        lines << QString() << n;
    if (!unusual.isEmpty()) {
        lines << QString() << QObject::tr("This is unusual:");
        for (const QString& u : unusual)
            lines << QStringLiteral("• ") + u;
        lines << QString()
              << QObject::tr("Write it only if you are sure it belongs in this device.");
    }
    return lines.join(QLatin1Char('\n'));
}

bool MainWindow::outputAllowed(const QString& path, bool replacesProfile, QString* error) const
{
    // The window's files go through the guard of every command: never over what is on show,
    // its recording, a history database, or (but for a profile saved over one, which the save
    // dialog asked about) a calibration profile.
    OutputRequest r;
    r.path = path;
    r.inputs << work().recordingPath();
    if (m_verify)
        r.inputs << m_verify->profile.recording;
    r.inputs.removeAll(QString());
    r.databases = BenchHistorySettings::databaseFiles(m_benchHistory.spec());
    r.mayReplaceProfile = replacesProfile;
    const QString why = outputRefusal(r);
    if (!why.isEmpty() && error)
        *error = tr("Not written: %1.").arg(why);
    return why.isEmpty();
}

bool MainWindow::saveProfile(const QString& path, QString* error, const QString& disposition)
{
    if (!outputAllowed(path, true, error))
        return false;
    auto p = currentProfile(error);
    if (!p)
        return false;
    if (origin() != Origin::Profile)
        p->disposition = disposition; // a stored profile is saved as it was
    if (p->sensorId.isEmpty()) {
        *error = tr("The calibration has no sensor id: type the sensor's serial number first (the "
                    "history keeps calibrations by sensor, and two sensors under one name would "
                    "look like drift).");
        return false;
    }
    const bool ofSession = origin() != Origin::Profile;
    // The profile names the samples it was made from by their checksum.
    QString why;
    if (ofSession && !work().sealRecording(&*p, m_controller.recordedNow(), &why))
        statusBar()->showMessage(tr("The recording is named without a checksum: %1").arg(why));
    if (!p->save(path, error))
        return false;
    if (ofSession) {
        m_savedSensor = p->sensorId;
        if (!m_controller.noteSaved(path, p->sensorId, &why))
            statusBar()->showMessage(why);
    }
    statusBar()->showMessage(tr("Saved %1; %2.").arg(path, fileInHistory(*p)));
    updateVerdict();
    return true;
}

std::optional<CertificateInput> MainWindow::certificateInput(QString* error)
{
    const auto p = currentProfile(error);
    if (!p)
        return std::nullopt;
    CertificateInput input{*p, {}, {}};
    input.decisionRule = m_bench.decisionRule; // the bench's rule, stated on the certificate
    if (origin() != Origin::Profile) {
        // The samples its figures are of: a recording's, or the live session's flight recording
        // up to its finish — the ones the window's figures are of.
        QString why;
        if (auto samples = work().samples(m_controller.recordedNow(), &why)) {
            input.rawNt = std::move(samples->output);
            if (samples->time.size() == input.rawNt.size())
                input.t = std::move(samples->time);
        } else {
            statusBar()->showMessage(tr("The certificate has no plots: %1").arg(why));
        }
    } // a stored profile: its samples are not here
    return input;
}

bool MainWindow::writeCertificate(const QString& path, QString* error)
{
    if (!outputAllowed(path, false, error))
        return false;
    const auto input = certificateInput(error);
    return input && writeCertificatePdf(*input, path, error);
}

bool MainWindow::askAnyway(const QString& title, const QString& text, const QString& anyway)
{
    QMessageBox box(QMessageBox::Warning, title, text, QMessageBox::NoButton, this);
    QPushButton* yes = box.addButton(anyway, QMessageBox::AcceptRole);
    yes->setObjectName("anyway");
    box.setDefaultButton(box.addButton(QMessageBox::Cancel));
    box.exec();
    return box.clickedButton() == yes;
}

bool MainWindow::ensureSensorId(const QString& purpose)
{
    if (origin() == Origin::Profile || !m_connection->sensorId().isEmpty())
        return true;
    bool ok = false;
    const QString id = QInputDialog::getText(this, tr("Sensor id"),
                                             tr("Which sensor is this? Type its serial number for "
                                                "%1 (the history keeps calibrations "
                                                "by sensor).")
                                                 .arg(purpose),
                                             QLineEdit::Normal, QString(), &ok)
                           .trimmed();
    if (!ok || id.isEmpty()) {
        statusBar()->showMessage(tr("Not done: no sensor id."));
        return false;
    }
    m_connection->setSensorId(id);
    return true;
}

QString MainWindow::askSavePath(const QString& title, const QString& filter,
                                const QString& extension, QString* chosenFilter)
{
    QString error;
    const auto p = currentProfile(&error);
    const QString sensor = p ? p->sensorId : m_connection->sensorId();
    QSettings settings;
    const QString dir = settings.value("files/lastDir").toString();
    // A second calibration of the day is not proposed the first one's name: _2, _3, … (the
    // dialog would ask before overwriting, but a proposal is what a busy bench accepts).
    const QString stem = QStringLiteral("%1_%2").arg(safetext::fileNamePart(sensor),
                                                     QDate::currentDate().toString(Qt::ISODate));
    const QString ext = extension.isEmpty() ? QString() : QLatin1Char('.') + extension;
    const QString proposed =
        dir.isEmpty() ? stem + ext : unusedPath(QDir(dir).filePath(stem + ext));
    QString path = QFileDialog::getSaveFileName(this, title, proposed, filter, chosenFilter);
    if (path.isEmpty())
        return path;
    settings.setValue("files/lastDir", QFileInfo(path).absolutePath());
    if (!extension.isEmpty() && QFileInfo(path).suffix().isEmpty())
        path += QLatin1Char('.') + extension;
    return path;
}

void MainWindow::certificateDialog()
{
    if (!ensureSensorId(tr("the certificate")))
        return;
    const QString path = askSavePath(tr("Calibration certificate"), tr("PDF (*.pdf)"), "pdf");
    if (path.isEmpty())
        return;
    QString error;
    if (!writeCertificate(path, &error))
        QMessageBox::warning(this, tr("No certificate"), error);
    else
        statusBar()->showMessage(tr("Certificate written to %1").arg(path));
}

bool MainWindow::exportProfile(const QString& path, ExportFormat format, QString* error,
                               QStringList* notes, const ExportOptions& options)
{
    const auto p = currentProfile(error);
    if (!p)
        return false;
    const ExportResult r = magbench::exportProfile(*p, format, options);
    if (!r.ok) {
        *error = r.error;
        return false;
    }
    if (notes)
        *notes = r.notes;
    if (!outputAllowed(path, false, error) || !writeFileAtomically(path, r.bytes, error))
        return false;
    if (origin() != Origin::Profile)
        m_controller.work().markExported(path);
    return true;
}

WriteCheck MainWindow::checkWrite() const
{
    WriteCheck w;
    DeviceSession& session = m_controller.session();
    const LinkState state = session.link().state();
    w.port = m_controller.source() == BenchController::Source::Simulated
                 ? tr("%1, the simulated magnetometer").arg(session.options().serial.port)
                 : session.options().serial.port;
    w.device = session.formatSummary();
    w.connectionSensor = m_connection->sensorId();
    const Origin o = origin();
    if (o == Origin::None) {
        w.whyNot = tr("There is no calibration on show to write.");
        return w;
    }
    if (!portOpen(state)) {
        w.whyNot = tr("No device is connected: connect the magnetometer the calibration is for.");
        return w;
    }
    const auto protocol = session.protocol();
    const bool vehicle = vehicleWritePath(); // a flight controller: MainWindowVehicle.cpp
    if (!vehicle &&
        (!protocol || (*protocol != Protocol::MotionCal && *protocol != Protocol::Uni))) {
        w.whyNot = protocol ? tr("This device speaks %1, which cannot take a calibration over "
                                 "serial; use File → Export for firmware instead.")
                                  .arg(protocol::displayName(*protocol))
                            : tr("The device's format is not known yet.");
        return w;
    }
    if (m_writer->running() || (m_parameterWriter && m_parameterWriter->running())) {
        w.whyNot = tr("A write is already under way.");
        return w;
    }
    w.possible = true;
    QString error;
    const auto p = currentProfile(&error);
    const QString sensor = p->sensorId.isEmpty() ? tr("no sensor id") : p->sensorId;
    switch (o) {
    case Origin::LiveSession:
        w.calibration =
            tr("this connection's live session (sensor %1), model %2").arg(sensor, p->model);
        break;
    case Origin::Recording:
        w.calibration = tr("the recording %1 (sensor %2), model %3")
                            .arg(QFileInfo(work().recordingPath()).fileName(), sensor, p->model);
        w.unusual << tr("It is the calibration of a recording (%1), not of the sensor connected "
                        "now: a recording is often of another sensor.")
                         .arg(QFileInfo(work().recordingPath()).fileName());
        break;
    case Origin::Profile:
        w.calibration = tr("the profile %1 (sensor %2, %3), model %4")
                            .arg(m_verify->label, sensor,
                                 p->created.toLocalTime().toString("yyyy-MM-dd"), p->model);
        if (p->sensorId != w.connectionSensor)
            w.unusual << tr("It is the stored calibration of sensor %1, but the connected sensor "
                            "is %2.")
                             .arg(sensor, w.connectionSensor.isEmpty() ? tr("not named")
                                                                       : w.connectionSensor);
        break;
    case Origin::None:
        break;
    }
    w.verdict = verdictOf(*p);
    if (!p->passed())
        w.unusual << tr("Its verdict is FAIL: %1.").arg(p->failedGates(false).join(tr("; ")));
    if (vehicle)
        return checkVehicleWrite(w, *p);
    w.held = m_writer->heldNow();
    w.notes = magbench::exportProfile(*p, ExportFormat::MotionCal).notes;
    return w;
}

bool MainWindow::writeToDevice(QString* error, bool anyway)
{
    if (vehicleWritePath())
        return writeToVehicle(error, anyway); // parameters by PARAM_SET, proved by read-back
    const WriteCheck w = checkWrite();
    if (!w.possible) {
        *error = w.whyNot;
        return false;
    }
    if (!w.unusual.isEmpty() && !anyway) {
        *error = tr("Not written: %1").arg(w.unusual.join(' '));
        return false;
    }
    const auto p = currentProfile(error);
    const ExportResult r = magbench::exportProfile(*p, ExportFormat::MotionCal);
    const auto packet = r.ok ? CalibrationPacket::fromBytes(r.bytes, error) : std::nullopt;
    if (!packet) {
        if (!r.ok)
            *error = r.error;
        return false;
    }
    m_controller.work().writeStarted();
    m_writer->write(*packet);
    updateActions(); // not again while this one runs
    return true;
}

void MainWindow::writeToDeviceAsked()
{
    const WriteCheck w = checkWrite();
    QString error;
    if (!w.possible) {
        QMessageBox::warning(this, tr("Not written"), w.whyNot);
        return;
    }
    // Always asked: what goes where, and what is unusual about it in words.
    QMessageBox box(w.unusual.isEmpty() ? QMessageBox::Question : QMessageBox::Warning,
                    tr("Write to device"), w.text(), QMessageBox::NoButton, this);
    box.setObjectName("writeConfirmation");
    QPushButton* write = box.addButton(w.unusual.isEmpty() ? tr("Write") : tr("Write anyway"),
                                       QMessageBox::AcceptRole);
    write->setObjectName(w.unusual.isEmpty() ? "write" : "writeAnyway");
    QPushButton* cancel = box.addButton(QMessageBox::Cancel);
    box.setDefaultButton(w.unusual.isEmpty() ? write : cancel);
    box.exec();
    if (box.clickedButton() != write) {
        statusBar()->showMessage(tr("Not written."));
        return;
    }
    if (!writeToDevice(&error, true))
        QMessageBox::warning(this, tr("Not written"), error);
}

void MainWindow::exportDialog()
{
    QString error;
    const auto p = currentProfile(&error);
    if (!p) {
        QMessageBox::warning(this, tr("Not exported"), error);
        return;
    }
    if (!ensureSensorId(tr("the firmware file")))
        return;
    if (!p->passed() &&
        !askAnyway(tr("Export a FAIL calibration?"),
                   tr("This calibration did not pass: %1.\n\nA firmware file of it puts a failed "
                      "calibration into a device.")
                       .arg(p->failedGates().join(tr("; "))),
                   tr("Export anyway")))
        return;
    // The dialog chooses the target, its instance and the file; the writing is exportProfile's.
    QSettings settings;
    const QString dir = settings.value("files/lastDir").toString();
    const QString sensor = origin() == Origin::Profile ? p->sensorId : m_connection->sensorId();
    const QString stem = QStringLiteral("%1_%2").arg(safetext::fileNamePart(sensor),
                                                     QDate::currentDate().toString(Qt::ISODate));
    ExportDialog dialog(dir.isEmpty() ? stem : QDir(dir).filePath(stem), this);
    if (p->vehicle && p->vehicle->deviceId != 0)
        dialog.setDeviceId(p->vehicle->deviceId);
    if (dialog.exec() != QDialog::Accepted)
        return;
    const QString path = dialog.path();
    settings.setValue("files/lastDir", QFileInfo(path).absolutePath());
    QStringList notes;
    if (!exportProfile(path, dialog.format(), &error, &notes, dialog.options())) {
        QMessageBox::warning(this, tr("Not exported"), error);
        return;
    }
    // What was written for what, and where it goes, first; the frame and the warnings after.
    const QString written = ExportDialog::writtenSentence(path, dialog.format(), dialog.options());
    statusBar()->showMessage(written);
    QMessageBox box(QMessageBox::Information, tr("Exported"), written, QMessageBox::Ok, this);
    box.setObjectName("exported");
    box.setInformativeText(
        tr("In %1.").arg(QDir::toNativeSeparators(QFileInfo(path).absolutePath())) +
        (notes.isEmpty() ? QString() : "\n\n" + notes.join("\n\n")));
    box.exec();
}

std::optional<CalibrationProfile> MainWindow::currentProfile(QString* error) const
{
    if (m_verify)
        return m_verify->profile; // the profile on show, as it was stored
    const auto reference = shownReference();
    auto p = work().profile(m_connection->sensorId(), m_connection->operatorName(),
                            reference ? reference->second : QString(), error);
    if (p) {
        p->lot = m_sessionLot; // the lot a line mode sensor was scanned into
        p->bench = m_bench.history.bench;
        p->sensorType = m_bench.sensorType;
        // A flight controller's compass: which one, and what it held as found.
        if (!shownRun() && m_vehicle && m_vehicle->active() && m_vehicle->compass())
            p->vehicle = *m_vehicle->compass();
        // A recording from one says so itself (its "# vehicle:" line), as calibrate reads it.
        if (origin() == Origin::Recording && !work().recordingPath().isEmpty())
            p->vehicle = VehicleCompass::fromRecording(work().recordingPath(), nullptr);
        scoreAsFound(&*p);
    }
    return p;
}

void MainWindow::saveProfileAs()
{
    QString error;
    const auto p = currentProfile(&error);
    if (!p || origin() == Origin::Profile) {
        QMessageBox::warning(this, tr("Not saved"),
                             p ? tr("The profile on show is saved already.") : error);
        return;
    }
    if (!ensureSensorId(tr("the profile")))
        return;
    if (!p->passed() &&
        !askAnyway(tr("Save a FAIL calibration?"),
                   tr("This calibration did not pass: %1.\n\nSaved, it goes into the history "
                      "marked FAIL.")
                       .arg(p->failedGates().join(tr("; "))),
                   tr("Save anyway")))
        return;
    const QString path =
        askSavePath(tr("Save calibration profile"), tr("Profiles (*.json)"), "json");
    if (path.isEmpty())
        return;
    if (!saveProfile(path, &error)) // which says where it went, history included
        QMessageBox::warning(this, tr("Not saved"), error);
}

} // namespace magbench
