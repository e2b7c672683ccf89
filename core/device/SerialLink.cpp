#include "SerialLink.h"

#include "SerialWorker.h"

#include <QSerialPortInfo>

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
