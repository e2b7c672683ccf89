#include "SerialWorker.h"

#include "SerialLink.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QSerialPort>
#include <QTimer>

#include <chrono>

namespace magbench {
namespace {

qint64 nowNs()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

struct Failure
{
    LinkFailure kind;
    QString message;
};

Failure openFailure(const QString& port, QSerialPort::SerialPortError e, const QString& detail)
{
    switch (e) {
    case QSerialPort::DeviceNotFoundError:
        return {LinkFailure::NoSuchPort,
                QCoreApplication::translate("serial", "%1: no such port. Is the device plugged in?")
                    .arg(port)};
    case QSerialPort::PermissionError:
        if (QFileInfo::exists(port))
            return {LinkFailure::Permission, SerialLink::permissionDenied(port)};
        return {LinkFailure::NoSuchPort,
                QCoreApplication::translate("serial", "%1: no such port").arg(port)};
    case QSerialPort::OpenError:
        return {LinkFailure::Busy,
                QCoreApplication::translate("serial", "%1: already open").arg(port)};
    default:
        if (!QFileInfo::exists(port))
            return {LinkFailure::NoSuchPort,
                    QCoreApplication::translate("serial", "%1: no such port").arg(port)};
        return {
            LinkFailure::Other,
            QCoreApplication::translate("serial", "%1: cannot be opened (%2)").arg(port, detail)};
    }
}

} // namespace

SerialWorker::SerialWorker(std::atomic<qint64>* pendingBytes) : m_pending(pendingBytes) {}

SerialWorker::~SerialWorker() = default;

void SerialWorker::setState(LinkState state, const QString& message, LinkFailure failure)
{
    m_state = state;
    Q_EMIT stateChanged(state, message, failure);
}

void SerialWorker::open(const SerialSettings& settings)
{
    close();
    m_settings = settings;
    m_port = std::make_unique<QSerialPort>();
    m_port->setPortName(settings.port);
    if (!m_port->open(QIODevice::ReadWrite)) {
        const Failure why = openFailure(settings.port, m_port->error(), m_port->errorString());
        m_port.reset();
        setState(LinkState::Failed, why.message, why.kind);
        return;
    }
    // Settings after open(): some drivers only accept them on an open port.
    if (!m_port->setBaudRate(settings.baud) || !m_port->setDataBits(settings.dataBits) ||
        !m_port->setParity(settings.parity) || !m_port->setStopBits(settings.stopBits) ||
        !m_port->setFlowControl(settings.flowControl)) {
        const QString why =
            QCoreApplication::translate("serial", "%1: the port refuses these settings (%2)")
                .arg(settings.port, m_port->errorString());
        m_port.reset();
        setState(LinkState::Failed, why, LinkFailure::Settings);
        return;
    }
    if (settings.dtr)
        m_port->setDataTerminalReady(true);
    connect(m_port.get(), &QSerialPort::readyRead, this, &SerialWorker::onReadyRead);
    connect(m_port.get(), &QSerialPort::errorOccurred, this,
            [this](QSerialPort::SerialPortError e) { onError(static_cast<int>(e)); });
    connect(m_port.get(), &QSerialPort::bytesWritten, this,
            [this](qint64 n) { m_pending->fetch_sub(n); });
    if (!m_watchdog) {
        m_watchdog = new QTimer(this);
        m_watchdog->setSingleShot(true);
        m_watchdog->setTimerType(Qt::PreciseTimer); // "no data for 3.0 s", never 2.9
        connect(m_watchdog, &QTimer::timeout, this, &SerialWorker::onSilence);
    }
    m_watchdog->start(settings.noDataTimeoutMs);
    m_lastBytes.start();
    setState(LinkState::Open, QCoreApplication::translate("serial", "%1 open at %2 baud")
                                  .arg(settings.port)
                                  .arg(settings.baud));
    // Bytes that arrived before the connection was made.
    if (m_port->bytesAvailable() > 0)
        onReadyRead();
}

void SerialWorker::close()
{
    if (m_watchdog)
        m_watchdog->stop();
    if (m_port) {
        m_port->disconnect(this);
        m_port->close();
        m_port.reset();
        m_pending->store(0);
        setState(LinkState::Closed,
                 QCoreApplication::translate("serial", "%1 closed").arg(m_settings.port));
    }
}

void SerialWorker::write(const QByteArray& bytes)
{
    if (!m_port || !m_port->isOpen()) {
        m_pending->fetch_sub(bytes.size());
        return;
    }
    if (m_port->write(bytes) < 0)
        m_pending->fetch_sub(bytes.size());
}

void SerialWorker::onReadyRead()
{
    if (!m_port)
        return;
    const QByteArray bytes = m_port->readAll();
    if (bytes.isEmpty())
        return;
    m_watchdog->start(m_settings.noDataTimeoutMs);
    m_lastBytes.start();
    if (m_state == LinkState::NoData)
        setState(LinkState::Open,
                 QCoreApplication::translate("serial", "%1: data again").arg(m_settings.port));
    Q_EMIT bytesReceived(bytes, nowNs());
}

void SerialWorker::onSilence()
{
    if (!m_port || !portOpen(m_state))
        return;
    // Said again every second, counting up, until bytes come: a silence that goes on is seen
    // to go on.
    setState(
        LinkState::NoData,
        QCoreApplication::translate(
            "serial", "%1: no data for %2 s. Check that the device is sending, the cable "
                      "and the baud rate.")
            .arg(m_settings.port)
            .arg(m_lastBytes.elapsed() / 1000.0, 0, 'f', m_lastBytes.elapsed() < 10000 ? 1 : 0));
    m_watchdog->start(1000);
}

void SerialWorker::onError(int code)
{
    const auto e = static_cast<QSerialPort::SerialPortError>(code);
    if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError || !m_port)
        return;
    // Read what is still buffered first, so nothing received is lost.
    if (m_port->bytesAvailable() > 0)
        onReadyRead();
    // A pulled USB adapter reports a resource error; a vanished pty an ioctl error on a port
    // whose path is gone. Both are the same thing to the technician.
    const bool vanished = e == QSerialPort::ResourceError || !QFileInfo::exists(m_settings.port);
    const LinkFailure kind = vanished ? LinkFailure::Vanished : LinkFailure::Other;
    const QString why =
        vanished ? QCoreApplication::translate("serial",
                                               "%1 vanished: the cable was pulled or the device "
                                               "reset. Everything received so far is kept.")
                       .arg(m_settings.port)
                 : QStringLiteral("%1: %2").arg(m_settings.port, m_port->errorString());
    m_watchdog->stop();
    m_port->disconnect(this);
    m_port->close();
    m_port.reset();
    m_pending->store(0);
    setState(LinkState::Failed, why, kind);
}

} // namespace magbench
