#include "ConnectionPanel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QSettings>

#include <algorithm>

namespace magbench {

ConnectionPanel::ConnectionPanel(QWidget* parent)
    : QWidget(parent), m_form(new QWidget), m_line(new QWidget), m_summary(new QLabel),
      m_port(new QComboBox), m_baud(new QComboBox), m_format(new QComboBox), m_status(new QLabel),
      m_warning(new QLabel), m_sensor(new QLineEdit), m_operator(new QLineEdit)
{
    m_sensor->setPlaceholderText(tr("serial number on the sensor"));
    // Plain text only: it goes into firmware files and certificates.
    const QRegularExpression plain(
        QStringLiteral("[^\\x{0}-\\x{1f}\\x{7f}-\\x{9f}\\x{2028}\\x{2029}]*"));
    m_sensor->setValidator(new QRegularExpressionValidator(plain, m_sensor));
    m_sensor->setObjectName("sensorId");
    m_operator->setPlaceholderText(tr("your name"));
    m_operator->setValidator(new QRegularExpressionValidator(plain, m_operator));
    m_port->setEditable(true); // a pty or any path can be typed
    m_port->setMinimumContentsLength(16);
    m_baud->addItem(tr("auto"), 0);
    std::vector<int> sorted(std::begin(DeviceSession::kAutoBaudRates),
                            std::end(DeviceSession::kAutoBaudRates));
    std::sort(sorted.begin(), sorted.end());
    for (int b : sorted)
        m_baud->addItem(QString::number(b), b);
    m_baud->setToolTip(tr("auto tries the usual rates until the format is recognised"));
    m_format->setObjectName("format");
    m_baud->setObjectName("baud");
    m_format->addItem(tr("auto (detect)"));
    for (Protocol p : protocol::all())
        m_format->addItem(protocol::displayName(p), static_cast<int>(p));
    auto* refresh = new QPushButton(tr("Refresh"));
    auto* connectButton = m_connect = new QPushButton(tr("&Connect"));
    auto* simulate = new QPushButton(tr("&Simulated magnetometer"));
    auto* disconnectButton = new QPushButton(tr("&Disconnect"));
    disconnectButton->setObjectName("disconnect");
    disconnectButton->setToolTip(tr("Close the port (or stop waiting for it); the form comes back "
                                    "to connect elsewhere"));
    m_status->setWordWrap(true);
    m_status->setText(tr("Not connected."));
    m_warning->setWordWrap(true);
    m_warning->setObjectName("connectionWarning");
    m_warning->setStyleSheet(QStringLiteral("color: #c62828; font-weight: bold"));
    m_warning->hide();
    m_summary->setWordWrap(true);
    m_summary->setObjectName("connectionSummary");

    auto* form = new QFormLayout;
    form->setContentsMargins(0, 0, 0, 0);
    auto* portRow = new QHBoxLayout;
    portRow->addWidget(m_port, 1);
    portRow->addWidget(refresh);
    form->addRow(tr("Port"), portRow);
    form->addRow(tr("Baud"), m_baud);
    form->addRow(tr("Format"), m_format);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(connectButton);
    buttons->addWidget(simulate);
    auto* formBox = new QVBoxLayout(m_form);
    formBox->setContentsMargins(0, 0, 0, 0);
    formBox->addLayout(form);
    formBox->addLayout(buttons);

    // Connected: one line, what it is, and the ways out.
    auto* line = new QHBoxLayout(m_line);
    line->setContentsMargins(0, 0, 0, 0);
    line->addWidget(m_summary, 1);
    line->addWidget(disconnectButton);
    m_line->hide();

    auto* who = new QHBoxLayout; // the calibration's, not the connection's: always in view
    who->addWidget(new QLabel(tr("Sensor id")));
    who->addWidget(m_sensor, 3);
    who->addWidget(new QLabel(tr("Operator")));
    who->addWidget(m_operator, 2);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_form);
    layout->addWidget(m_line);
    layout->addWidget(m_status);
    layout->addWidget(m_warning);
    layout->addLayout(who);

    connect(refresh, &QPushButton::clicked, this, &ConnectionPanel::refreshPorts);
    connect(simulate, &QPushButton::clicked, this, &ConnectionPanel::simulateRequested);
    connect(disconnectButton, &QPushButton::clicked, this, &ConnectionPanel::disconnectRequested);
    connect(connectButton, &QPushButton::clicked, this, [this] {
        SessionOptions o;
        o.serial.port = m_port->currentText().trimmed();
        o.serial.baud = m_baud->currentData().toInt();
        o.autoBaud = o.serial.baud == 0;
        if (o.autoBaud)
            o.serial.baud = DeviceSession::kAutoBaudRates[0];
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
        settings.setValue("connection/baud", m_baud->currentData().toInt());
        settings.setValue("connection/format", m_format->currentIndex());
        Q_EMIT connectRequested(o);
    });
    refreshPorts();
    QSettings settings;
    if (settings.contains("connection/port"))
        m_port->setCurrentText(settings.value("connection/port").toString());
    const int baud = m_baud->findData(settings.value("connection/baud", 0).toInt());
    m_baud->setCurrentIndex(std::max(0, baud));
    m_format->setCurrentIndex(
        std::clamp(settings.value("connection/format", 0).toInt(), 0, m_format->count() - 1));
    m_operator->setText(settings.value("bench/operator").toString());
    connect(m_operator, &QLineEdit::editingFinished, this,
            [this] { QSettings().setValue("bench/operator", m_operator->text().trimmed()); });
}

QString ConnectionPanel::sensorId() const
{
    return m_sensor->text().trimmed();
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
    m_baud->setCurrentIndex(std::max(0, m_baud->findData(baud)));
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

void ConnectionPanel::setConnected(bool connected, const QString& summary)
{
    if (connected != m_connected) {
        m_connected = connected;
        m_form->setVisible(!connected);
        m_line->setVisible(connected);
    }
    if (!summary.isEmpty())
        m_summary->setText(summary);
}

bool ConnectionPanel::folded() const
{
    return m_line->isVisibleTo(this) && !m_form->isVisibleTo(this);
}

QString ConnectionPanel::summary() const
{
    return m_summary->text();
}

void ConnectionPanel::setStatus(LinkState state, const QString& message)
{
    const QString colour = state == LinkState::Failed   ? QStringLiteral("#c62828")
                           : state == LinkState::NoData ? QStringLiteral("#b36b00")
                                                        : QString();
    m_status->setStyleSheet(colour.isEmpty() ? QString() : QStringLiteral("color: %1").arg(colour));
    m_status->setText(message);
    // Connected and well, the one line says it all.
    m_status->setVisible(!message.isEmpty());
}

QString ConnectionPanel::status() const
{
    return m_status->text();
}

void ConnectionPanel::setWarning(const QString& message)
{
    m_warning->setText(message);
    m_warning->setVisible(!message.isEmpty());
}

QString ConnectionPanel::warning() const
{
    return m_warning->text();
}

} // namespace magbench
