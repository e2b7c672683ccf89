#pragma once

#include "SerialSettings.h"

#include <QByteArray>
#include <QObject>
#include <QStringList>
#include <QThread>

#include <atomic>

namespace magbench {

class SerialWorker;

/// A serial port in its own thread (QGroundControl's SerialLink/SerialWorker pair): open,
/// close, reopen, bounded writes that never block, and every failure once as a state with a
/// message. Signals arrive in the thread that owns the link.
class SerialLink : public QObject
{
    Q_OBJECT

public:
    /// Writes waiting beyond this are refused rather than queued without bound.
    static constexpr qint64 kMaxPendingBytes = 64 * 1024;

    explicit SerialLink(QObject* parent = nullptr);
    ~SerialLink() override;

    void open(const SerialSettings& settings);
    void close();
    /// Queues bytes for the port; false (nothing queued) when too much is already waiting.
    bool write(const QByteArray& bytes);

    LinkState state() const { return m_state; }
    QString message() const { return m_message; }
    /// Why the link failed, while state() is Failed.
    LinkFailure failure() const { return m_failure; }
    /// The settings of the last open().
    const SerialSettings& settings() const { return m_settings; }

    /// The ports the system lists, as paths (/dev/ttyUSB0, …), with what the system says of
    /// them (QSerialPortInfo's description, manufacturer and serial number; each may be empty).
    struct PortInfo
    {
        QString path, description, manufacturer, serialNumber;
    };
    static QList<PortInfo> availablePorts();

    /// Whether `port` can be opened at all, asked without opening it (opening resets many
    /// boards): false with the message open() would give when it names nothing (no such port)
    /// or a device this user may not open. A port that passes may still fail to open (busy).
    static bool precheck(const QString& port, QString* error);
    /// "PORT: permission denied" with what to do about it: join the serial-port group, or, for
    /// root (whom no group helps), look for the program that holds the port.
    static QString permissionDenied(const QString& port);

Q_SIGNALS:
    void stateChanged(magbench::LinkState state, const QString& message);
    void bytesReceived(const QByteArray& bytes, qint64 receivedNs);

private:
    QThread m_thread;
    SerialWorker* m_worker; ///< owned by m_thread's event loop, deleted when it finishes
    std::atomic<qint64> m_pending{0};
    LinkState m_state = LinkState::Closed;
    QString m_message;
    LinkFailure m_failure = LinkFailure::None;
    SerialSettings m_settings;
};

} // namespace magbench
