// A flight controller's compass over MAVLink (issue 25): MagBench as the vehicle's ground
// station (core's VehicleLink, a new one for each connection), the compass chosen in the
// connection panel, and Write to device as parameters by PARAM_SET, each proved by read-back
// (ParameterWriter), under the one rule of what may be written (planVehicleWrite).
#include "MainWindow.h"

#include "BenchSettings.h"
#include "ConnectionPanel.h"

#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>
#include <QTimer>

#include <cmath>

namespace magbench {
namespace {

constexpr double kOwnFieldSeconds = 3.0; ///< of the vehicle's own |B|, before and after a write
constexpr int kSettleMs = 300;           ///< for the new calibration to be in what it sends

QString valueText(double v, std::uint8_t type)
{
    return type == 9 ? QString::number(v, 'g', 7) : QString::number(static_cast<qint64>(v));
}

} // namespace

void MainWindow::newVehicleLink(int compass)
{
    // A VehicleLink identifies its vehicle once: each connection gets its own (the writer
    // follows it). Nothing of the last vehicle outlives its link.
    delete m_parameterWriter;
    delete m_vehicle;
    VehicleLinkOptions o;
    o.compass = compass;
    o.systemId = static_cast<std::uint8_t>(BenchSettings::load().mavlinkSystemId);
    m_vehicle = new VehicleLink(m_controller.session(), o, this);
    m_parameterWriter = new ParameterWriter(*m_vehicle, this);
    connectVehicleSignals();
}

void MainWindow::connectVehicleSignals()
{
    connect(m_vehicle, &VehicleLink::identified, this, [this](const QString& summary) {
        statusBar()->showMessage(tr("%1; %2").arg(summary, m_vehicle->unitsNote()));
        updateLink();
        updateActions();
        // The other compasses' frames are counted as they come: the list once more, later.
        QTimer::singleShot(1500, m_vehicle, [this] { updateLink(); });
    });
    connect(m_vehicle, &VehicleLink::problem, this, [this](const QString& message) {
        // Said until the next connection, as a recording's failure is.
        const int generation = m_controller.session().generation();
        const QString before =
            generation == m_warningGeneration ? m_connection->warning() : QString();
        m_warningGeneration = generation;
        m_connection->setWarning(before.isEmpty() ? message : before + QLatin1Char('\n') + message);
        statusBar()->showMessage(message);
    });
    connect(m_vehicle, &VehicleLink::statusText, this, [this](int severity, const QString& text) {
        if (severity <= 4) // MAV_SEVERITY_WARNING and worse
            statusBar()->showMessage(tr("The vehicle says: %1").arg(text));
    });
    connect(m_parameterWriter, &ParameterWriter::progress, this,
            [this](const QString& m) { statusBar()->showMessage(m); });
    connect(m_parameterWriter, &ParameterWriter::finished, this, &MainWindow::vehicleWriteEnded);
}

bool MainWindow::vehicleWritePath() const
{
    const auto protocol = m_controller.session().protocol();
    return m_vehicle && m_vehicle->active() && protocol && *protocol == Protocol::Mavlink;
}

bool MainWindow::vehicleBusy()
{
    if (!m_parameterWriter->running())
        return false;
    statusBar()->showMessage(tr("A write into the vehicle is under way: change the connection "
                                "once it has ended."));
    return true;
}

void MainWindow::chooseCompass(int compass)
{
    const int now = m_vehicle->options().compass;
    if (compass == now || !m_vehicle->active())
        return;
    SessionOptions o = m_controller.session().options();
    o.recordPath.clear(); // a new session: a flight recording of its own
    o.protocol = Protocol::Mavlink;
    const int sessions = m_sessionGeneration;
    connectTo(o); // asks first when unsaved samples would go, as any connection does
    if (m_sessionGeneration == sessions) // not reconnected (Cancel, or a port gone)
        m_connection->setCompass(now);
}

VehicleWritePlan MainWindow::vehiclePlan(const CalibrationProfile& p) const
{
    QString label;
    switch (origin()) {
    case Origin::Recording:
        label = QFileInfo(work().recordingPath()).fileName();
        break;
    case Origin::Profile:
        label = m_verify->label;
        break;
    default: // only ever said at the start of a sentence: the live session is of this vehicle
        label = tr("This connection's calibration");
        break;
    }
    return planVehicleWrite(p, label, *m_vehicle->compass(), false);
}

WriteCheck MainWindow::checkVehicleWrite(WriteCheck w, const CalibrationProfile& p) const
{
    w.device = m_vehicle->summary();
    const auto refuse = [&](const QString& why) {
        w.possible = false;
        w.whyNot = why;
        return w;
    };
    if (!m_vehicle->autopilot())
        return refuse(
            tr("No ArduPilot or PX4 vehicle has answered on %1 (%2): there is nothing to write "
               "the calibration into. Use File → Export for a parameter file instead.")
                .arg(w.port, m_vehicle->summary()));
    if (!m_vehicle->compass())
        return refuse(tr("The vehicle is not identified yet (%1): wait until its compass and "
                         "device id are read.")
                          .arg(m_vehicle->summary()));
    const VehicleWritePlan plan = vehiclePlan(p);
    if (!plan.ok)
        return refuse(plan.refusal);
    QStringList held;
    for (const FirmwareParameter& f : plan.parameters) {
        const auto it = m_vehicle->parameters().find(f.name);
        held << (it == m_vehicle->parameters().end()
                     ? tr("%1 (not read yet)").arg(f.name)
                     : tr("%1 = %2").arg(f.name, valueText(it->second.value, it->second.type)));
    }
    w.held = held.join(QStringLiteral(", "));
    w.notes = plan.notes;
    w.notes << tr("%1 parameters go in by PARAM_SET, each proved by reading it back; if one is not "
                  "confirmed, every parameter already sent is put back as it was.")
                   .arg(plan.parameters.size());
    return w;
}

OwnField MainWindow::ownFieldOverLast(double seconds, double fieldNt) const
{
    const DeviceSession& s = m_controller.session();
    const std::size_t first = s.firstKept(), count = s.sampleCount();
    std::size_t i = count;
    if (count > first) {
        const double end = s.samples()[count - 1 - first].t;
        while (i > first && s.samples()[i - 1 - first].t >= end - seconds)
            --i;
    }
    return ownField(s, i, fieldNt);
}

bool MainWindow::writeToVehicle(QString* error, bool anyway)
{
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
    if (!p)
        return false;
    const VehicleWritePlan plan = vehiclePlan(*p);
    if (!plan.ok) {
        *error = plan.refusal;
        return false;
    }
    VehicleWrite v;
    v.session = work().identity();
    v.compass = m_vehicle->compass()->describe();
    v.fieldNt = p->referenceFieldNt;
    v.before = ownFieldOverLast(kOwnFieldSeconds, v.fieldNt);
    m_vehicleWrite = v;
    m_controller.work().writeStarted();
    m_parameterWriter->write(plan.parameters);
    updateActions(); // not again while this one runs
    updateVerdict();
    return true;
}

void MainWindow::vehicleWriteEnded(const ParameterWriteResult& r)
{
    if (!m_vehicleWrite)
        return;
    m_vehicleWrite->result = r;
    // The session's record of what left it: a write that sent nothing is not a write.
    if (!r.refused) {
        WriteBackResult said;
        said.confirmed = r.confirmed;
        said.attempts = 0;
        for (const VehicleParameterChange& c : r.changes)
            said.attempts += c.sends;
        said.message = r.message;
        if (m_vehicleWrite->session == work().identity())
            m_controller.work().markWritten(m_controller.session().options().serial.port, said);
    }
    if (r.confirmed) {
        // The vehicle's own |B| with its new calibration, once it is in what it sends.
        const quint64 session = m_vehicleWrite->session;
        QTimer::singleShot(kSettleMs + int(kOwnFieldSeconds * 1000), this, [this, session] {
            if (!m_vehicleWrite || m_vehicleWrite->session != session)
                return;
            m_vehicleWrite->after = ownFieldOverLast(kOwnFieldSeconds, m_vehicleWrite->fieldNt);
            updateVerdict();
        });
    }
    statusBar()->showMessage(r.message);
    updateActions();
    updateVerdict();
    lineWriteEnded(); // line mode waits for this as for a MotionCal echo
    if (!r.confirmed && !lineMode())
        QMessageBox::warning(this, r.refused ? tr("Not written") : tr("Calibration not confirmed"),
                             r.message);
}

std::optional<ParameterWriteResult> MainWindow::lastVehicleWrite() const
{
    if (!m_vehicleWrite || m_vehicleWrite->session != work().identity())
        return std::nullopt;
    return m_vehicleWrite->result;
}

QString MainWindow::vehicleWriteOutcome() const
{
    if (!m_vehicleWrite || m_vehicleWrite->session != work().identity())
        return QString();
    const VehicleWrite& v = *m_vehicleWrite;
    if (!v.result)
        return tr("Writing the calibration into %1…").arg(v.compass);
    const ParameterWriteResult& r = *v.result;
    if (r.refused)
        return tr("NOT written into %1: %2").arg(v.compass, r.message);
    QStringList each;
    for (const VehicleParameterChange& c : r.changes) {
        if (c.sends == 0 && !r.confirmed)
            continue; // not reached: nothing of it changed
        const QString before = c.before ? valueText(*c.before, c.type) : tr("?");
        const QString back = c.readBack ? valueText(*c.readBack, c.type) : tr("nothing");
        each << (c.confirmed  ? tr("%1 %2 → %3 (read back %4)")
                 : c.restored ? tr("%1 %2 → %3 (read back %4, put back)")
                              : tr("%1 %2 → %3 (read back %4, NOT put back)"))
                    .arg(c.name, before, valueText(c.sent, c.type), back);
    }
    // The writer's own words after the verdict, once.
    QString why = r.message;
    const QString prefix = tr("Not confirmed: ");
    if (why.startsWith(prefix))
        why = why.mid(prefix.size());
    QString text =
        r.confirmed
            ? tr("Written into %1 and confirmed by read-back: %2.").arg(v.compass, each.join("; "))
            : tr("NOT confirmed by %1: %2 Parameter by parameter: %3.")
                  .arg(v.compass, why, each.join("; "));
    if (r.confirmed) {
        text += QLatin1Char(' ') + tr("The vehicle's own |B| before: %1.").arg(v.before.text());
        text += QLatin1Char(' ') +
                (v.after ? tr("After: %1.").arg(v.after->text())
                         : tr("After: measuring for %1 s…").arg(kOwnFieldSeconds, 0, 'f', 0));
    }
    return text;
}

} // namespace magbench
