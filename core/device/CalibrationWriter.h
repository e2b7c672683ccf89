#pragma once

#include "CalibrationPacket.h"
#include "Protocol.h"
#include "SerialSettings.h"

#include <QElapsedTimer>
#include <QMetaType>
#include <QObject>
#include <QTimer>

#include <optional>

namespace magbench {

class DeviceSession;

/// How a write-back ended.
struct WriteBackResult
{
    bool confirmed = false;
    bool alreadyHeld = false;     ///< the device echoed this calibration already: nothing was sent
    int attempts = 0;             ///< packets sent (0 when already held or not sendable)
    double worstDifference = 0.0; ///< largest |echoed − sent| over the numbers echoed
    double secondsToEcho = 0.0;   ///< from the first send to the echo that confirmed it
    QString replaced; ///< what the device held before, when it said so (a phrase); else empty
    /// The device's accelerometer and gyro offsets: kept as it echoed them before the write, or
    /// (when it echoed nothing) sent as zero; said in `message` either way.
    bool imuOffsetsKept = false;
    QString message; ///< for the technician
};

/// The rule of a confirmed write-back, in one place: the **latest** Cal1: and the **latest**
/// Cal2: heard both repeat what was sent. A matching line does not outlive a later one that
/// differs (a reboot, a stale echo, a half stored); other lines are not looked at.
class EchoVerdict
{
public:
    struct Line
    {
        int count = 0;        ///< lines of this kind heard
        bool matches = false; ///< the latest one repeats what was sent
        QString problem;      ///< why the latest one does not
        std::optional<DeviceEvent> latest;
    };

    EchoVerdict() = default;
    explicit EchoVerdict(const CalibrationPacket& sent) : m_sent(sent) {}
    /// One event; false (and nothing changes) when it is not a Cal1: or Cal2: line.
    bool hear(const DeviceEvent& event);
    bool confirmed() const { return m_cal1.matches && m_cal2.matches; }
    const Line& cal1() const { return m_cal1; }
    const Line& cal2() const { return m_cal2; }
    /// The largest |echoed − sent| of the latest two lines.
    double worst() const { return std::max(m_worst1, m_worst2); }

private:
    CalibrationPacket m_sent;
    Line m_cal1, m_cal2;
    double m_worst1 = 0.0, m_worst2 = 0.0;
};

/// Whether one echo line (Cal1: or Cal2:) repeats its part of a packet, to the decimals the
/// firmware prints (Cal1 with 3, Cal2 with 4, rounded by Arduino's Print). *worst: the largest
/// difference seen; *why: the first number that differs.
bool echoLineConfirms(const CalibrationPacket& sent, const DeviceEvent& line,
                      double* worst = nullptr, QString* why = nullptr);
/// Both lines of an echo.
bool echoConfirms(const CalibrationPacket& sent, const DeviceEvent& cal1, const DeviceEvent& cal2,
                  double* worst = nullptr, QString* why = nullptr);
/// What an echo says the device holds, in words: its hard iron, field and soft-iron diagonal.
QString heldInWords(const DeviceEvent& cal1, const DeviceEvent& cal2);

/// Writes a calibration packet to a MotionCal-protocol device (NXPMotionSense, Adafruit
/// Sensor_Calibration) through an open session, the way their firmware echoes:
///
/// 1. It listens first (up to `listenMs`, unless the session heard a whole echo that recently):
///    a device that echoes this calibration already is not written again ("already held"), and
///    what it held otherwise is said (`replaced`).
///    The accelerometer and gyro offsets the device echoed are sent back as they were; when it
///    echoed none they go as zero, and the result says so.
/// 2. It sends the packet once, then waits up to `timeoutMs` until the latest Cal1: and the
///    latest Cal2: both repeat it (EchoVerdict). An echo of the old values, or of other ones, is
///    not a reason to send again: the firmware reads one byte per loop pass and echoes in a
///    cycle of its own, so a stale line comes first.
/// 3. Then it listens on for up to `settleMs`: a later line that differs (a reboot, a half
///    stored) takes the match back; the next whole matching pair, or the end of that time with
///    nothing said against it, confirms.
/// 4. Only when no matching echo came within the timeout is the packet sent again, at most
///    `attempts` times in all.
class CalibrationWriter : public QObject
{
    Q_OBJECT

public:
    /// Covers the slowest known echo: the Adafruit sketch at a 20 ms loop pass reads the packet in
    /// 1.4 s and may print a whole new echo 2 s later (167 passes, 3.4 s); 6 s covers a pass of
    /// up to 30 ms (5 s).
    static constexpr int kDefaultTimeoutMs = 6000;
    /// A whole echo cycle (about 100 passes: 2 s at 20 ms), and a little.
    static constexpr int kDefaultListenMs = 2500;
    /// After a match: a whole echo cycle, in which a later line may still take it back.
    static constexpr int kDefaultSettleMs = 2500;

    explicit CalibrationWriter(DeviceSession& session, QObject* parent = nullptr);

    /// Starts; `finished` follows once. Does nothing while one runs.
    void write(const CalibrationPacket& packet, int attempts = 3, int timeoutMs = kDefaultTimeoutMs,
               int listenMs = kDefaultListenMs, int settleMs = kDefaultSettleMs);
    bool running() const { return m_phase != Phase::Idle; }
    /// What the device's last whole echo in this session says it holds ("" if it has not said),
    /// with how long ago.
    QString heldNow() const;

Q_SIGNALS:
    void progress(const QString& message);
    void finished(const magbench::WriteBackResult& result);

private:
    enum class Phase { Idle, Listening, Waiting, Settling };
    struct Heard
    {
        std::optional<DeviceEvent> line;
        qint64 atMs = 0;
    };

    void onEvent(const DeviceEvent& event);
    void onState(LinkState state, const QString& message);
    void onTimeout();
    void afterListening();
    void send();
    void finish(bool confirmed, const QString& message);
    void confirm(bool twice);
    QString imuOffsetsText() const;
    bool heardWithin(int ms) const;
    QString heardSinceSending() const;

    DeviceSession& m_session;
    CalibrationPacket m_packet;
    QTimer m_timer;
    QElapsedTimer m_clock;
    Phase m_phase = Phase::Idle;
    Heard m_cal1, m_cal2; ///< the last of each this session
    int m_generation = -1;
    int m_sent = 0, m_maxAttempts = 3, m_timeoutMs = kDefaultTimeoutMs, m_listenMs = 0;
    int m_settleMs = kDefaultSettleMs;
    qint64 m_firstSentAtMs = 0, m_sentAtMs = 0, m_matchedAtMs = 0;
    EchoVerdict m_verdict;                    ///< the lines since the first send
    int m_cal1AtMatch = 0, m_cal2AtMatch = 0; ///< their counts when they last came to match
    int m_takenBack = 0;                      ///< matches a later line took back
    long long m_samplesAtSend = 0, m_bytesAtSend = 0;
    std::optional<std::pair<DeviceEvent, DeviceEvent>> m_before; ///< the echo before sending
    double m_worst = 0.0;
    WriteBackResult m_result;
};

} // namespace magbench

Q_DECLARE_METATYPE(magbench::WriteBackResult)
