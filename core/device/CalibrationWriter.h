#pragma once

#include "CalibrationPacket.h"
#include "Protocol.h"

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
    int attempts = 0;
    double worstDifference = 0.0; ///< largest |echoed − sent| over the numbers echoed
    QString message;              ///< for the technician, one sentence
};

/// Whether the firmware's Cal1:/Cal2: echo repeats a packet, to the decimals it prints (Cal1
/// with 3, Cal2 with 4, rounded by Arduino's Print). *worst: the largest difference seen.
bool echoConfirms(const CalibrationPacket& sent, const DeviceEvent& cal1, const DeviceEvent& cal2,
                  double* worst = nullptr, QString* why = nullptr);

/// Writes a calibration packet to a MotionCal-protocol device (NXPMotionSense, Adafruit
/// Sensor_Calibration) through an open session, waits for the firmware's echo, checks it, and
/// tries again when the echo is missing or wrong.
class CalibrationWriter : public QObject
{
    Q_OBJECT

public:
    explicit CalibrationWriter(DeviceSession& session, QObject* parent = nullptr);

    /// Starts; `finished` follows once, confirmed or not. Does nothing while one runs.
    void write(const CalibrationPacket& packet, int attempts = 3, int timeoutMs = 2000);
    bool running() const { return m_running; }

Q_SIGNALS:
    void progress(const QString& message);
    void finished(const magbench::WriteBackResult& result);

private:
    void attempt();
    void onEvent(const DeviceEvent& event);
    void onTimeout();
    void finish(bool confirmed, const QString& message);

    DeviceSession& m_session;
    CalibrationPacket m_packet;
    QTimer m_timer;
    std::optional<DeviceEvent> m_cal1;
    int m_attempts = 0, m_maxAttempts = 3;
    bool m_running = false;
    double m_worst = 0.0;
    QString m_lastProblem;
};

} // namespace magbench

Q_DECLARE_METATYPE(magbench::WriteBackResult)
