#include "device/ParameterWriter.h"

#include <algorithm>
#include <cmath>

namespace magbench {

ParameterWriter::ParameterWriter(VehicleLink& vehicle, QObject* parent)
    : QObject(parent), m_vehicle(vehicle)
{
    qRegisterMetaType<magbench::ParameterWriteResult>("magbench::ParameterWriteResult");
    m_timer.setSingleShot(true);
    connect(&m_timer, &QTimer::timeout, this, &ParameterWriter::onTimeout);
    connect(&vehicle, &VehicleLink::parameterReceived, this, &ParameterWriter::onParameter);
}

void ParameterWriter::write(const std::vector<FirmwareParameter>& parameters, int timeoutMs,
                            int resends)
{
    if (running())
        return;
    m_result = {};
    m_changes.clear();
    m_failed = false;
    m_failure.clear();
    m_timeoutMs = std::max(50, timeoutMs);
    m_resends = std::clamp(resends, 0, 10);
    for (const FirmwareParameter& p : parameters) {
        VehicleParameterChange c;
        c.name = p.name;
        c.type = p.type;
        c.sent = p.value;
        m_changes.push_back(c);
        if (!std::isfinite(p.value) || p.name.isEmpty() || p.name.size() > 16) {
            m_result.refused = true;
            m_result.message = tr("%1 = %2 cannot be sent (a parameter is a name of at most 16 "
                                  "characters and a finite number): nothing was sent.")
                                   .arg(p.name)
                                   .arg(p.value);
        }
    }
    if (!m_vehicle.autopilot() && !m_result.refused) {
        m_result.refused = true;
        m_result.message = tr("No ArduPilot or PX4 vehicle has answered on this link: nothing "
                              "was sent.");
    }
    if (m_changes.empty() && !m_result.refused) {
        m_result.refused = true;
        m_result.message = tr("No parameters to write: nothing was sent.");
    }
    if (m_result.refused) {
        m_result.changes = m_changes;
        QTimer::singleShot(0, this, [this] { Q_EMIT finished(m_result); });
        return;
    }
    Q_EMIT progress(tr("Reading the %1 parameters the vehicle holds now…").arg(m_changes.size()));
    startPhase(Phase::Reading);
}

void ParameterWriter::startPhase(Phase phase)
{
    m_phase = phase;
    m_index = 0;
    m_tries = 0;
    if (phase == Phase::Restoring) // only what was sent is put back
        while (m_index < m_changes.size() && m_changes[m_index].sends == 0)
            ++m_index;
    if (m_index >= m_changes.size()) {
        finish();
        return;
    }
    ask();
}

double ParameterWriter::wanted() const
{
    const VehicleParameterChange& c = m_changes[m_index];
    return m_phase == Phase::Restoring ? c.before.value_or(0.0) : c.sent;
}

void ParameterWriter::ask()
{
    VehicleParameterChange& c = m_changes[m_index];
    ++m_tries;
    if (m_phase == Phase::Writing || m_phase == Phase::Restoring) {
        if (m_phase == Phase::Writing)
            ++c.sends;
        m_vehicle.setParameter(c.name, wanted(), c.type);
    } else {
        m_vehicle.requestParameter(c.name);
    }
    m_timer.start(m_timeoutMs);
}

bool ParameterWriter::matches(const VehicleParameter& v, double value, std::uint8_t type) const
{
    return v.bits == m_vehicle.packedBits(value, type);
}

QString ParameterWriter::valueText(double v, std::uint8_t type) const
{
    return type == 9 ? QString::number(v, 'g', 9) : QString::number(static_cast<qint64>(v));
}

void ParameterWriter::onParameter(const QString& name, const VehicleParameter& value)
{
    if (m_phase == Phase::Idle || m_index >= m_changes.size() || name != m_changes[m_index].name)
        return;
    VehicleParameterChange& c = m_changes[m_index];
    switch (m_phase) {
    case Phase::Reading:
        c.before = value.value;
        next();
        return;
    case Phase::Writing:
    case Phase::Verifying:
        c.readBack = value.value;
        c.confirmed = matches(value, c.sent, c.type);
        if (c.confirmed)
            next(); // else: wait for a matching answer until the timeout, then send again
        return;
    case Phase::Restoring:
        c.readBack = value.value;
        c.restored = matches(value, wanted(), c.type);
        if (c.restored)
            next();
        return;
    case Phase::Idle:
        return;
    }
}

void ParameterWriter::onTimeout()
{
    if (m_phase == Phase::Idle)
        return;
    VehicleParameterChange& c = m_changes[m_index];
    if (m_tries <= m_resends) {
        ask();
        return;
    }
    switch (m_phase) {
    case Phase::Reading:
        m_result.refused = true;
        m_result.message = tr("The vehicle does not have %1 (it did not answer %2 requests): "
                              "nothing was sent.")
                               .arg(c.name)
                               .arg(m_tries);
        finish();
        return;
    case Phase::Writing:
    case Phase::Verifying:
        m_failed = true;
        m_failure =
            c.readBack ? tr("%1: sent %2, the vehicle answered %3 (%4 tries)")
                             .arg(c.name, valueText(c.sent, c.type), valueText(*c.readBack, c.type))
                             .arg(m_tries)
                       : tr("%1: sent %2, the vehicle did not answer (%3 tries)")
                             .arg(c.name, valueText(c.sent, c.type))
                             .arg(m_tries);
        c.confirmed = false;
        Q_EMIT progress(tr("Not confirmed: %1. Putting back what was changed…").arg(m_failure));
        startPhase(Phase::Restoring);
        return;
    case Phase::Restoring:
        next(); // not restored: said at the end
        return;
    case Phase::Idle:
        return;
    }
}

void ParameterWriter::next()
{
    m_timer.stop();
    ++m_index;
    m_tries = 0;
    if (m_phase == Phase::Restoring)
        while (m_index < m_changes.size() && m_changes[m_index].sends == 0)
            ++m_index;
    if (m_index < m_changes.size()) {
        ask();
        return;
    }
    switch (m_phase) {
    case Phase::Reading:
        Q_EMIT progress(tr("Writing %1 parameters…").arg(m_changes.size()));
        startPhase(Phase::Writing);
        return;
    case Phase::Writing:
        Q_EMIT progress(tr("Reading them back…"));
        for (VehicleParameterChange& c : m_changes)
            c.confirmed = false; // the read-back decides
        startPhase(Phase::Verifying);
        return;
    case Phase::Verifying:
    case Phase::Restoring:
    case Phase::Idle:
        finish();
        return;
    }
}

void ParameterWriter::finish()
{
    m_timer.stop();
    const Phase ended = m_phase;
    m_phase = Phase::Idle;
    m_result.changes = m_changes;
    if (m_result.refused) {
        Q_EMIT finished(m_result);
        return;
    }
    if (!m_failed && ended == Phase::Verifying) {
        m_result.confirmed =
            std::all_of(m_changes.begin(), m_changes.end(),
                        [](const VehicleParameterChange& c) { return c.confirmed; });
        if (m_result.confirmed) {
            m_result.message =
                tr("Written and confirmed by read-back: all %1 parameters.").arg(m_changes.size());
            Q_EMIT finished(m_result);
            return;
        }
    }
    QStringList notBack;
    for (const VehicleParameterChange& c : m_changes)
        if (c.sends > 0 && !c.restored)
            notBack << c.name;
    m_result.restored = notBack.isEmpty();
    m_result.message =
        m_result.restored
            ? tr("Not confirmed: %1. Every parameter that was sent is back as it was, "
                 "confirmed by read-back: the vehicle holds its old calibration.")
                  .arg(m_failure)
            : tr("Not confirmed: %1. %2 could not be put back: the vehicle may hold a mix of "
                 "the old and the new calibration; write again or restore them by hand.")
                  .arg(m_failure, notBack.join(QStringLiteral(", ")));
    Q_EMIT finished(m_result);
}

} // namespace magbench
