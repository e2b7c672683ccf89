#pragma once

#include "SerialSettings.h"

#include <QByteArray>
#include <QElapsedTimer>
#include <QObject>

#include <atomic>
#include <memory>

class QSerialPort;
class QTimer;

namespace magbench {

/// The half of a SerialLink that lives in the port's own thread: it alone creates and touches
/// the QSerialPort. Everything reaches it as queued calls.
class SerialWorker : public QObject
{
    Q_OBJECT

public:
    explicit SerialWorker(std::atomic<qint64>* pendingBytes);
    ~SerialWorker() override;

    void open(const SerialSettings& settings);
    void close();
    void write(const QByteArray& bytes);

Q_SIGNALS:
    void stateChanged(magbench::LinkState state, const QString& message,
                      magbench::LinkFailure failure);
    /// Bytes as they arrive, with the steady-clock time (ns) they were read.
    void bytesReceived(const QByteArray& bytes, qint64 receivedNs);

private:
    void onReadyRead();
    void onError(int error);
    void onSilence();
    void setState(LinkState state, const QString& message, LinkFailure failure = LinkFailure::None);

    std::unique_ptr<QSerialPort> m_port;
    QTimer* m_watchdog = nullptr;
    QElapsedTimer m_lastBytes; ///< since the last byte, or the opening
    SerialSettings m_settings;
    LinkState m_state = LinkState::Closed;
    std::atomic<qint64>* m_pending;
};

} // namespace magbench
