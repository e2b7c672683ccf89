#include "CalibrationWriter.h"

#include "DeviceSession.h"

#include <cmath>

#include <QCoreApplication>

namespace magbench {
namespace {

/// What a packet's Cal1: and Cal2: lines hold, in the order the firmware prints them.
void expectedLines(const CalibrationPacket& sent, double cal1[10], double cal2[9])
{
    for (int i = 0; i < 3; ++i) {
        cal1[i] = sent.accelOffsets[i];
        cal1[3 + i] = sent.gyroOffsets[i];
        cal1[6 + i] = sent.hardIron[i];
    }
    cal1[9] = sent.field;
    const auto& w = sent.invW;
    const double soft[9] = {w[0], w[3], w[4], w[3], w[1], w[5], w[4], w[5], w[2]};
    std::copy(soft, soft + 9, cal2);
}

QString number(double v, int digits)
{
    return QString::number(v, 'f', digits);
}

} // namespace

bool echoLineConfirms(const CalibrationPacket& sent, const DeviceEvent& line, double* worst,
                      QString* why)
{
    double cal1[10], cal2[9];
    expectedLines(sent, cal1, cal2);
    const bool isCal1 = line.kind == DeviceEvent::Kind::Cal1;
    const double* expected = isCal1 ? cal1 : cal2;
    const int n = isCal1 ? 10 : 9;
    const int digits = isCal1 ? 3 : 4;
    const char* name = isCal1 ? "Cal1" : "Cal2"; // notr
    if ((line.kind != DeviceEvent::Kind::Cal1 && line.kind != DeviceEvent::Kind::Cal2) ||
        line.values.size() != static_cast<std::size_t>(n)) {
        if (why)
            *why = QCoreApplication::translate("device", "%1 has %2 numbers, not %3")
                       .arg(QLatin1String(name))
                       .arg(line.values.size())
                       .arg(n);
        return false;
    }
    // Half a unit of the last printed decimal, and a little for float printing.
    const double tolerance = 0.5 * std::pow(10.0, -digits) * 1.001;
    bool ok = true;
    double largest = 0.0;
    for (int i = 0; i < n; ++i) {
        const double got = line.values[static_cast<std::size_t>(i)];
        const double d = std::abs(got - expected[i]);
        largest = std::max(largest, std::isfinite(d) ? d : INFINITY);
        if (!(d <= tolerance + 1e-7 * std::abs(expected[i])) && ok) {
            ok = false;
            if (why)
                *why = QCoreApplication::translate("device", "%1 number %2 is %3, %4 was sent")
                           .arg(QLatin1String(name))
                           .arg(i + 1)
                           .arg(got)
                           .arg(expected[i]);
        }
    }
    if (worst)
        *worst = std::max(*worst, largest);
    return ok;
}

bool echoConfirms(const CalibrationPacket& sent, const DeviceEvent& cal1, const DeviceEvent& cal2,
                  double* worst, QString* why)
{
    if (cal1.kind != DeviceEvent::Kind::Cal1 || cal2.kind != DeviceEvent::Kind::Cal2 ||
        cal1.values.size() != 10 || cal2.values.size() != 9) {
        if (why)
            *why = QCoreApplication::translate("device",
                                               "the echo has %1 and %2 numbers, not 10 and 9")
                       .arg(cal1.values.size())
                       .arg(cal2.values.size());
        return false;
    }
    double largest = 0.0;
    QString first, second;
    const bool ok1 = echoLineConfirms(sent, cal1, &largest, &first);
    const bool ok2 = echoLineConfirms(sent, cal2, &largest, &second);
    if (worst)
        *worst = largest;
    if (why && !(ok1 && ok2))
        *why = ok1 ? second : first;
    return ok1 && ok2;
}

QString heldInWords(const DeviceEvent& cal1, const DeviceEvent& cal2)
{
    if (cal1.values.size() != 10 || cal2.values.size() != 9)
        return {};
    const auto& a = cal1.values;
    const auto& b = cal2.values;
    return QCoreApplication::translate(
               "device", "hard iron (%1, %2, %3) µT, field %4 µT, soft-iron diagonal (%5, %6, %7)")
        .arg(number(a[6], 3), number(a[7], 3), number(a[8], 3), number(a[9], 3), number(b[0], 4),
             number(b[4], 4), number(b[8], 4));
}

bool EchoVerdict::hear(const DeviceEvent& event)
{
    const bool isCal1 = event.kind == DeviceEvent::Kind::Cal1;
    if (!isCal1 && event.kind != DeviceEvent::Kind::Cal2)
        return false;
    Line& line = isCal1 ? m_cal1 : m_cal2;
    double worst = 0.0;
    ++line.count;
    line.problem.clear();
    line.matches = echoLineConfirms(m_sent, event, &worst, &line.problem);
    line.latest = event;
    (isCal1 ? m_worst1 : m_worst2) = line.matches ? worst : 0.0;
    return true;
}

CalibrationWriter::CalibrationWriter(DeviceSession& session, QObject* parent)
    : QObject(parent), m_session(session)
{
    m_clock.start();
    m_timer.setSingleShot(true);
    connect(&m_timer, &QTimer::timeout, this, &CalibrationWriter::onTimeout);
    connect(&m_session, &DeviceSession::eventReceived, this, &CalibrationWriter::onEvent);
    connect(&m_session, &DeviceSession::stateChanged, this, &CalibrationWriter::onState);
}

bool CalibrationWriter::heardWithin(int ms) const
{
    const qint64 now = m_clock.elapsed();
    return m_generation == m_session.generation() && m_cal1.line && m_cal2.line &&
           now - m_cal1.atMs <= ms && now - m_cal2.atMs <= ms;
}

QString CalibrationWriter::heldNow() const
{
    if (m_generation != m_session.generation() || !m_cal1.line || !m_cal2.line)
        return {};
    const qint64 ago = m_clock.elapsed() - std::min(m_cal1.atMs, m_cal2.atMs);
    return tr("%1 (its echo %2 s ago)")
        .arg(heldInWords(*m_cal1.line, *m_cal2.line))
        .arg(QString::number(static_cast<double>(ago) / 1000.0, 'f', 1));
}

void CalibrationWriter::write(const CalibrationPacket& packet, int attempts, int timeoutMs,
                              int listenMs, int settleMs)
{
    if (running())
        return;
    m_packet = packet;
    m_maxAttempts = std::max(1, attempts);
    m_timeoutMs = std::max(1, timeoutMs);
    m_settleMs = std::max(0, settleMs);
    m_sent = 0;
    m_worst = 0.0;
    m_verdict = EchoVerdict(packet);
    m_takenBack = 0;
    m_before.reset();
    m_result = {};
    const LinkState state = m_session.link().state();
    if (!portOpen(state)) {
        m_phase = Phase::Waiting; // so that finish() reports
        finish(false, tr("The calibration could not be sent: the port is not open."));
        return;
    }
    m_listenMs = std::max(0, listenMs);
    m_phase = Phase::Listening;
    if (m_listenMs == 0 || heardWithin(m_listenMs)) {
        afterListening();
        return;
    }
    Q_EMIT progress(tr("Reading what the device holds (up to %1 s)…")
                        .arg(QString::number(m_listenMs / 1000.0, 'f', 1)));
    m_timer.start(m_listenMs);
}

void CalibrationWriter::afterListening()
{
    m_timer.stop();
    if (m_listenMs > 0 && heardWithin(m_listenMs)) {
        m_before = std::make_pair(*m_cal1.line, *m_cal2.line);
        // Its accelerometer and gyro offsets stay what it holds: this writes the magnetometer.
        if (m_before->first.values.size() == 10) {
            for (int i = 0; i < 3; ++i) {
                m_packet.accelOffsets[i] = static_cast<float>(m_before->first.values[i]);
                m_packet.gyroOffsets[i] = static_cast<float>(m_before->first.values[3 + i]);
            }
            m_result.imuOffsetsKept = true;
        }
        m_verdict = EchoVerdict(m_packet);
        double worst = 0.0;
        if (echoConfirms(m_packet, m_before->first, m_before->second, &worst)) {
            m_worst = worst;
            m_result.alreadyHeld = true;
            finish(true, tr("Already held: nothing changed. The device echoes this calibration "
                            "already (largest difference %1, within its printed decimals), so "
                            "nothing was sent and its memory was not rewritten.")
                             .arg(worst, 0, 'g', 3));
            return;
        }
        m_result.replaced = heldInWords(m_before->first, m_before->second);
    }
    send();
}

void CalibrationWriter::send()
{
    const LinkState state = m_session.link().state();
    if (!portOpen(state)) {
        finish(false,
               m_sent == 0
                   ? tr("The calibration could not be sent: the port is not open.")
                   : tr("The port closed after the calibration was sent (sends: %1).").arg(m_sent));
        return;
    }
    if (m_sent == 0) {
        m_samplesAtSend = static_cast<long long>(m_session.sampleCount());
        m_bytesAtSend = m_session.bytesReceived();
        m_firstSentAtMs = m_clock.elapsed();
    }
    ++m_sent;
    Q_EMIT progress(tr("Writing the calibration (attempt %1 of %2); waiting up to %3 s for the "
                       "device's echo…")
                        .arg(m_sent)
                        .arg(m_maxAttempts)
                        .arg(QString::number(m_timeoutMs / 1000.0, 'f', 1)));
    if (!m_session.link().write(m_packet.toBytes())) {
        finish(false, tr("The calibration could not be sent: the port does not take data."));
        return;
    }
    m_phase = Phase::Waiting;
    m_sentAtMs = m_clock.elapsed();
    m_timer.start(m_timeoutMs);
}

void CalibrationWriter::onEvent(const DeviceEvent& event)
{
    const bool cal1 = event.kind == DeviceEvent::Kind::Cal1;
    if (!cal1 && event.kind != DeviceEvent::Kind::Cal2)
        return;
    if (m_generation != m_session.generation()) { // a new stream: what was heard is another's
        m_generation = m_session.generation();
        m_cal1 = {};
        m_cal2 = {};
    }
    (cal1 ? m_cal1 : m_cal2) = Heard{event, m_clock.elapsed()};
    if (m_phase == Phase::Listening) {
        if (heardWithin(m_listenMs))
            afterListening();
        return;
    }
    if (m_phase != Phase::Waiting && m_phase != Phase::Settling)
        return;
    m_verdict.hear(event);
    if (!m_verdict.confirmed()) {
        if (m_phase == Phase::Settling) { // taken back by a later line: wait on, afresh
            ++m_takenBack;
            m_phase = Phase::Waiting;
            Q_EMIT progress(tr("A later line takes the match back (%1): waiting on.")
                                .arg(cal1 ? m_verdict.cal1().problem : m_verdict.cal2().problem));
            m_timer.start(m_timeoutMs);
        }
        return;
    }
    if (m_phase == Phase::Waiting) {
        m_phase = Phase::Settling;
        m_matchedAtMs = m_clock.elapsed();
        m_cal1AtMatch = m_verdict.cal1().count;
        m_cal2AtMatch = m_verdict.cal2().count;
        if (m_settleMs == 0) {
            confirm(false);
            return;
        }
        m_timer.start(m_settleMs);
        return;
    }
    // Settling: a second whole pair that matches confirms at once.
    if (m_verdict.cal1().count > m_cal1AtMatch && m_verdict.cal2().count > m_cal2AtMatch)
        confirm(true);
}

void CalibrationWriter::confirm(bool twice)
{
    m_worst = m_verdict.worst();
    m_result.secondsToEcho = static_cast<double>(m_matchedAtMs - m_firstSentAtMs) / 1000.0;
    const QString seconds = QString::number(m_result.secondsToEcho, 'f', 1);
    QString message =
        m_sent == 1
            ? tr("Confirmed: the device echoed the calibration %1 s after it was sent (attempt "
                 "1 of %2; largest difference %3, within its printed decimals).")
                  .arg(seconds)
                  .arg(m_maxAttempts)
                  .arg(m_worst, 0, 'g', 3)
            : tr("Confirmed: the device echoed the calibration %1 s after it was first sent, %2 "
                 "s after the last of %3 sends (attempt %3 of %4; largest difference %5, within "
                 "its printed decimals). No echo came within %6 s of the earlier sends, so it may "
                 "have stored the same packet up to %3 times.")
                  .arg(seconds)
                  .arg(QString::number(static_cast<double>(m_matchedAtMs - m_sentAtMs) / 1000.0,
                                       'f', 1))
                  .arg(m_sent)
                  .arg(m_maxAttempts)
                  .arg(m_worst, 0, 'g', 3)
                  .arg(QString::number(m_timeoutMs / 1000.0, 'f', 1));
    message += QLatin1Char(' ');
    if (twice)
        message += tr("Its next Cal1:/Cal2: echo said the same.");
    else if (m_settleMs > 0)
        message += tr("No line in the %1 s after said otherwise.")
                       .arg(QString::number(m_settleMs / 1000.0, 'f', 1));
    if (m_takenBack > 0)
        message +=
            QLatin1Char(' ') +
            tr("An earlier match was taken back by a later line %n time(s).", "", m_takenBack);
    if (!m_result.replaced.isEmpty())
        message += QLatin1Char(' ') + tr("It replaced: %1.").arg(m_result.replaced);
    else if (m_listenMs > 0)
        message += QLatin1Char(' ') +
                   tr("What it held before is not known: it echoed no whole Cal1:/Cal2: pair "
                      "in the %1 s before the write.")
                       .arg(QString::number(m_listenMs / 1000.0, 'f', 1));
    message += QLatin1Char(' ') + imuOffsetsText();
    finish(true, message);
}

QString CalibrationWriter::imuOffsetsText() const
{
    if (m_result.imuOffsetsKept)
        return tr("Its accelerometer and gyro offsets were kept as it echoed them (%1, %2, %3 / "
                  "%4, %5, %6).")
            .arg(number(m_packet.accelOffsets[0], 3), number(m_packet.accelOffsets[1], 3),
                 number(m_packet.accelOffsets[2], 3), number(m_packet.gyroOffsets[0], 3),
                 number(m_packet.gyroOffsets[1], 3), number(m_packet.gyroOffsets[2], 3));
    return tr("Its accelerometer and gyro offsets were set to zero: it echoed none before the "
              "write (listen longer to keep them).");
}

void CalibrationWriter::onState(LinkState state, const QString& message)
{
    if (portOpen(state))
        return;
    // Lost or closed: what comes after may be another device on the same port.
    m_cal1 = {};
    m_cal2 = {};
    if (!running())
        return;
    finish(false, m_sent == 0 ? tr("Not written: the link was lost (%1).").arg(message)
                              : tr("Not confirmed: the link was lost (%1) after the calibration "
                                   "was sent (sends: %2); whether the device stored it is not "
                                   "known.")
                                    .arg(message)
                                    .arg(m_sent));
}

QString CalibrationWriter::heardSinceSending() const
{
    const long long samples = static_cast<long long>(m_session.sampleCount()) - m_samplesAtSend;
    const long long bytes = m_session.bytesReceived() - m_bytesAtSend;
    if (bytes <= 0)
        return tr("nothing at all (not a byte)");
    QStringList parts;
    parts << tr("samples: %1").arg(samples);
    const EchoVerdict::Line& c1 = m_verdict.cal1();
    const EchoVerdict::Line& c2 = m_verdict.cal2();
    if (c1.count + c2.count == 0) {
        parts << tr("no Cal1:/Cal2: line");
    } else {
        auto line = [this](const char* name, const EchoVerdict::Line& l, bool isCal1) {
            const QString n = QLatin1String(name);
            if (l.count == 0)
                return tr("%1 ×0").arg(n);
            if (l.matches)
                return tr("%1 ×%2 (the latest matching)").arg(n).arg(l.count);
            const bool old =
                m_before && l.latest &&
                l.latest->values == (isCal1 ? m_before->first.values : m_before->second.values);
            return tr("%1 ×%2 (the latest: %3)")
                .arg(n)
                .arg(l.count)
                .arg(old ? tr("the old values") : l.problem);
        };
        parts << line("Cal1:", c1, true) << line("Cal2:", c2, false); // notr
    }
    return tr("%1 bytes — %2").arg(bytes).arg(parts.join(tr(", ")));
}

void CalibrationWriter::onTimeout()
{
    if (m_phase == Phase::Listening) {
        afterListening();
        return;
    }
    if (m_phase == Phase::Settling) {
        confirm(false);
        return;
    }
    if (m_phase != Phase::Waiting)
        return;
    if (m_sent < m_maxAttempts) {
        Q_EMIT progress(tr("No matching echo within %1 s: sending again.")
                            .arg(QString::number(m_timeoutMs / 1000.0, 'f', 1)));
        send();
        return;
    }
    finish(false,
           tr("Not confirmed: the calibration was sent (sends: %1), and no matching "
              "Cal1:/Cal2: echo came within %2 s of the last (the latest Cal1: and the latest "
              "Cal2: must both repeat it). Heard since the first send: %3. The device may not run "
              "NXPMotionSense/Adafruit calibration firmware, or "
              "echo more slowly than that.")
                   .arg(m_sent)
                   .arg(QString::number(m_timeoutMs / 1000.0, 'f', 1))
                   .arg(heardSinceSending()) +
               QLatin1Char(' ') + imuOffsetsText());
}

void CalibrationWriter::finish(bool confirmed, const QString& message)
{
    if (!running())
        return;
    m_timer.stop();
    m_phase = Phase::Idle;
    WriteBackResult r = m_result;
    r.confirmed = confirmed;
    r.attempts = m_sent;
    r.worstDifference = m_worst;
    r.message = message;
    Q_EMIT finished(r);
}

} // namespace magbench
