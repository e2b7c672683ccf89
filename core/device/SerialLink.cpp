#include "SerialLink.h"

#include "SerialWorker.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QSerialPortInfo>

#if defined(Q_OS_UNIX)
#include <unistd.h>
#endif

namespace magbench {

SerialLink::SerialLink(QObject* parent) : QObject(parent), m_worker(new SerialWorker(&m_pending))
{
    qRegisterMetaType<magbench::LinkState>("magbench::LinkState");
    qRegisterMetaType<magbench::LinkFailure>("magbench::LinkFailure");
    m_worker->moveToThread(&m_thread);
    connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    connect(m_worker, &SerialWorker::stateChanged, this,
            [this](LinkState s, const QString& message, LinkFailure failure) {
                m_state = s;
                m_message = message;
                m_failure = failure;
                Q_EMIT stateChanged(s, message);
            });
    connect(m_worker, &SerialWorker::bytesReceived, this, &SerialLink::bytesReceived);
    m_thread.setObjectName(QStringLiteral("serial"));
    m_thread.start();
}

SerialLink::~SerialLink()
{
    // Close in the worker's thread, then let it finish and delete the worker there.
    QMetaObject::invokeMethod(
        m_worker, [w = m_worker] { w->close(); }, Qt::BlockingQueuedConnection);
    m_thread.quit();
    m_thread.wait();
}

QString SerialLink::permissionDenied(const QString& port)
{
#if defined(Q_OS_UNIX)
    if (::geteuid() == 0)
        return QCoreApplication::translate("serial", "%1: permission denied although MagBench "
                                                     "runs as root: another program holds the "
                                                     "port, or it is locked")
            .arg(port);
#endif
    return QCoreApplication::translate("serial",
                                       "%1: permission denied. Join the serial-port group and log "
                                       "in again: sudo usermod -aG dialout $USER (or the port is "
                                       "in use by another program)")
        .arg(port);
}

bool SerialLink::precheck(const QString& port, QString* error)
{
    if (port.trimmed().isEmpty()) {
        *error = QCoreApplication::translate("serial", "No port given: pick one from the list.");
        return false;
    }
#if defined(Q_OS_UNIX)
    // As QSerialPort names it: a bare name is under /dev.
    const QString path = port.startsWith(QLatin1Char('/')) ? port : QStringLiteral("/dev/") + port;
    const QFileInfo info(path);
    if (!info.exists()) {
        *error = QCoreApplication::translate("serial", "%1: no such port. Is the device plugged in?")
                     .arg(port);
        return false;
    }
    if (info.isDir()) {
        *error = QCoreApplication::translate("serial", "%1: a folder, not a port").arg(port);
        return false;
    }
    if (::access(QFile::encodeName(path).constData(), R_OK | W_OK) != 0) {
        *error = permissionDenied(port);
        return false;
    }
#endif
    return true;
}

void SerialLink::open(const SerialSettings& settings)
{
    m_settings = settings;
    QMetaObject::invokeMethod(m_worker, [w = m_worker, settings] { w->open(settings); });
}

void SerialLink::close()
{
    QMetaObject::invokeMethod(m_worker, [w = m_worker] { w->close(); });
}

bool SerialLink::write(const QByteArray& bytes)
{
    if (m_pending.load() + bytes.size() > kMaxPendingBytes)
        return false;
    m_pending.fetch_add(bytes.size());
    QMetaObject::invokeMethod(m_worker, [w = m_worker, bytes] { w->write(bytes); });
    return true;
}

QList<SerialLink::PortInfo> SerialLink::availablePorts()
{
    QList<PortInfo> ports;
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts())
        ports.append(
            {info.systemLocation(), info.description(), info.manufacturer(), info.serialNumber()});
    return ports;
}

} // namespace magbench
