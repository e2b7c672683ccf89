#include "ConnectionPanel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace magbench {

ConnectionPanel::ConnectionPanel(QWidget* parent)
    : QWidget(parent), m_port(new QComboBox), m_baud(new QComboBox), m_format(new QComboBox),
      m_status(new QLabel)
{
    m_port->setEditable(true); // a pty or any path can be typed
    m_port->setMinimumContentsLength(16);
    for (int b : {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600})
        m_baud->addItem(QString::number(b), b);
    m_baud->setCurrentText(QStringLiteral("115200"));
    m_format->addItem(tr("auto (detect)"));
    for (Protocol p : protocol::all())
        m_format->addItem(protocol::name(p), static_cast<int>(p));
    auto* refresh = new QPushButton(tr("Refresh"));
    auto* connectButton = new QPushButton(tr("&Connect"));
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
        Q_EMIT connectRequested(o);
    });
    refreshPorts();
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
