#include "CalibrationWriter.h"

#include "DeviceSession.h"

#include <cmath>
#include <cstring>

#include <QCoreApplication>

namespace magbench {

bool echoConfirms(const CalibrationPacket& sent, const DeviceEvent& cal1, const DeviceEvent& cal2,
                  double* worst, QString* why)
{
    double sentCal1[10];
    for (int i = 0; i < 3; ++i) {
        sentCal1[i] = sent.accelOffsets[i];
        sentCal1[3 + i] = sent.gyroOffsets[i];
        sentCal1[6 + i] = sent.hardIron[i];
    }
    sentCal1[9] = sent.field;
    const auto& w = sent.invW;
    const double sentCal2[9] = {w[0], w[3], w[4], w[3], w[1], w[5], w[4], w[5], w[2]};
    auto setWhy = [why](const QString& s) {
        if (why)
            *why = s;
        return false;
    };
    if (cal1.values.size() != 10 || cal2.values.size() != 9)
        return setWhy(
            QCoreApplication::translate("device", "the echo has %1 and %2 numbers, not 10 and 9")
                .arg(cal1.values.size())
                .arg(cal2.values.size()));
    double largest = 0.0;
    bool ok = true;
    QString first;
    // Half a unit of the last printed decimal, and a little for float printing.
    auto check = [&](const double* expected, const std::vector<double>& got, int n, int digits,
                     const char* line) {
        const double tolerance = 0.5 * std::pow(10.0, -digits) * 1.001;
        for (int i = 0; i < n; ++i) {
            const double d = std::abs(got[static_cast<std::size_t>(i)] - expected[i]);
            largest = std::max(largest, std::isfinite(d) ? d : INFINITY);
            if (!(d <= tolerance + 1e-7 * std::abs(expected[i])) && ok) {
                ok = false;
                first = QCoreApplication::translate("device", "%1 number %2 is %3, %4 was sent")
                            .arg(QLatin1String(line))
                            .arg(i + 1)
                            .arg(got[static_cast<std::size_t>(i)])
                            .arg(expected[i]);
            }
        }
    };
    check(sentCal1, cal1.values, 10, 3, "Cal1");
    check(sentCal2, cal2.values, 9, 4, "Cal2");
    if (worst)
        *worst = largest;
    return ok || setWhy(first);
}

CalibrationWriter::CalibrationWriter(DeviceSession& session, QObject* parent)
    : QObject(parent), m_session(session)
{
    m_timer.setSingleShot(true);
    connect(&m_timer, &QTimer::timeout, this, &CalibrationWriter::onTimeout);
    connect(&m_session, &DeviceSession::eventReceived, this, &CalibrationWriter::onEvent);
}

void CalibrationWriter::write(const CalibrationPacket& packet, int attempts, int timeoutMs)
{
    if (m_running)
        return;
    m_packet = packet;
    m_maxAttempts = std::max(1, attempts);
    m_attempts = 0;
    m_running = true;
    m_worst = 0.0;
    m_lastProblem.clear();
    m_timer.setInterval(timeoutMs);
    attempt();
}

void CalibrationWriter::attempt()
{
    ++m_attempts;
    m_cal1.reset();
    Q_EMIT progress(
        tr("Writing the calibration (attempt %1 of %2)…").arg(m_attempts).arg(m_maxAttempts));
    if (m_session.link().state() != LinkState::Open) {
        finish(false, tr("The calibration could not be sent: the port is not open."));
        return;
    }
    if (!m_session.link().write(m_packet.toBytes())) {
        finish(false, tr("The calibration could not be sent: the port does not take data."));
        return;
    }
    m_timer.start();
}

void CalibrationWriter::onEvent(const DeviceEvent& event)
{
    if (!m_running)
        return;
    if (event.kind == DeviceEvent::Kind::Cal1) {
        m_cal1 = event;
        return;
    }
    if (event.kind != DeviceEvent::Kind::Cal2 || !m_cal1)
        return;
    double worst = 0.0;
    QString why;
    const bool ok = echoConfirms(m_packet, *m_cal1, event, &worst, &why);
    m_worst = worst;
    m_cal1.reset();
    if (ok) {
        m_timer.stop();
        finish(true, tr("Confirmed: the device echoed the calibration (largest difference %1, "
                        "within its printed decimals) on attempt %2.")
                         .arg(worst, 0, 'g', 3)
                         .arg(m_attempts));
        return;
    }
    m_lastProblem = tr("the echo differs: %1").arg(why);
    m_timer.stop();
    onTimeout(); // a wrong echo is tried again at once
}

void CalibrationWriter::onTimeout()
{
    if (!m_running)
        return;
    if (m_lastProblem.isEmpty())
        m_lastProblem = tr("no Cal1/Cal2 echo within %1 ms").arg(m_timer.interval());
    if (m_attempts < m_maxAttempts) {
        attempt();
        return;
    }
    finish(false, tr("Not confirmed after %1 attempts: %2. The device may not run "
                     "NXPMotionSense/Adafruit calibration firmware, or the line is noisy.")
                      .arg(m_attempts)
                      .arg(m_lastProblem));
}

void CalibrationWriter::finish(bool confirmed, const QString& message)
{
    m_running = false;
    WriteBackResult r;
    r.confirmed = confirmed;
    r.attempts = m_attempts;
    r.worstDifference = m_worst;
    r.message = message;
    Q_EMIT finished(r);
}

} // namespace magbench
