#include "ConnectionPanel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>

#include <algorithm>

namespace magbench {

ConnectionPanel::ConnectionPanel(QWidget* parent)
    : QWidget(parent), m_port(new QComboBox), m_baud(new QComboBox), m_format(new QComboBox),
      m_status(new QLabel), m_sensor(new QLineEdit), m_operator(new QLineEdit)
{
    m_sensor->setPlaceholderText(tr("serial number on the sensor"));
    m_operator->setPlaceholderText(tr("your name"));
    m_port->setEditable(true); // a pty or any path can be typed
    m_port->setMinimumContentsLength(16);
    for (int b : {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600})
        m_baud->addItem(QString::number(b), b);
    m_baud->setCurrentText(QStringLiteral("115200"));
    m_format->addItem(tr("auto (detect)"));
    for (Protocol p : protocol::all())
        m_format->addItem(protocol::name(p), static_cast<int>(p));
    auto* refresh = new QPushButton(tr("Refresh"));
    auto* connectButton = m_connect = new QPushButton(tr("&Connect"));
    auto* simulate = new QPushButton(tr("&Simulated magnetometer"));
    auto* disconnectButton = new QPushButton(tr("&Disconnect"));
    m_status->setWordWrap(true);
    m_status->setText(tr("Not connected."));

    auto* form = new QFormLayout;
    auto* portRow = new QHBoxLayout;
    portRow->addWidget(m_port, 1);
    portRow->addWidget(refresh);
    form->addRow(tr("Port"), portRow);
    form->addRow(tr("Baud"), m_baud);
    form->addRow(tr("Format"), m_format);
    form->addRow(tr("Sensor id"), m_sensor);
    form->addRow(tr("Operator"), m_operator);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(connectButton);
    buttons->addWidget(simulate);
    buttons->addWidget(disconnectButton);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(m_status);

    connect(refresh, &QPushButton::clicked, this, &ConnectionPanel::refreshPorts);
    connect(simulate, &QPushButton::clicked, this, &ConnectionPanel::simulateRequested);
    connect(disconnectButton, &QPushButton::clicked, this, &ConnectionPanel::disconnectRequested);
    connect(connectButton, &QPushButton::clicked, this, [this] {
        SessionOptions o;
        o.serial.port = m_port->currentText().trimmed();
        o.serial.baud = m_baud->currentData().toInt();
        if (m_format->currentIndex() > 0)
            o.protocol = static_cast<Protocol>(m_format->currentData().toInt());
        if (o.serial.port.isEmpty()) {
            setStatus(LinkState::Failed,
                      tr("Choose a port, or type its path (e.g. /dev/ttyUSB0)."));
            return;
        }
        // Remembered for the next run: a bench usually has the same sensor on the same port.
        QSettings settings;
        settings.setValue("connection/port", o.serial.port);
        settings.setValue("connection/baud", o.serial.baud);
        settings.setValue("connection/format", m_format->currentIndex());
        Q_EMIT connectRequested(o);
    });
    refreshPorts();
    QSettings settings;
    if (settings.contains("connection/port"))
        m_port->setCurrentText(settings.value("connection/port").toString());
    if (settings.contains("connection/baud"))
        m_baud->setCurrentText(settings.value("connection/baud").toString());
    m_format->setCurrentIndex(
        std::clamp(settings.value("connection/format", 0).toInt(), 0, m_format->count() - 1));
    m_operator->setText(settings.value("bench/operator").toString());
    connect(m_operator, &QLineEdit::editingFinished, this,
            [this] { QSettings().setValue("bench/operator", m_operator->text().trimmed()); });
}

QString ConnectionPanel::sensorId() const
{
    const QString id = m_sensor->text().trimmed();
    return id.isEmpty() ? QStringLiteral("unnamed") : id;
}
QString ConnectionPanel::operatorName() const
{
    return m_operator->text().trimmed();
}
void ConnectionPanel::setSensorId(const QString& id)
{
    m_sensor->setText(id);
}

QString ConnectionPanel::port() const
{
    return m_port->currentText();
}
int ConnectionPanel::baud() const
{
    return m_baud->currentData().toInt();
}

void ConnectionPanel::requestConnect(const QString& port, int baud)
{
    m_port->setCurrentText(port);
    m_baud->setCurrentText(QString::number(baud));
    m_connect->click();
}

void ConnectionPanel::refreshPorts()
{
    const QString current = m_port->currentText();
    m_port->clear();
    for (const auto& p : SerialLink::availablePorts())
        m_port->addItem(p.path);
    if (!current.isEmpty())
        m_port->setCurrentText(current);
}

void ConnectionPanel::setStatus(LinkState state, const QString& message)
{
    const QString colour = state == LinkState::Failed   ? QStringLiteral("#c62828")
                           : state == LinkState::NoData ? QStringLiteral("#e69500")
                                                        : QString();
    m_status->setStyleSheet(colour.isEmpty() ? QString() : QStringLiteral("color: %1").arg(colour));
    m_status->setText(message);
}

QString ConnectionPanel::status() const
{
    return m_status->text();
}

} // namespace magbench
