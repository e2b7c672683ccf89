#include "ConnectionPanel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QSettings>
#include <QSignalBlocker>

#include <algorithm>

namespace magbench {
namespace {

/// Selects the listed port with this path, or types the path when it is not listed.
void choosePort(QComboBox* combo, const QString& path)
{
    const int i = combo->findData(path);
    if (i >= 0)
        combo->setCurrentIndex(i);
    else
        combo->setCurrentText(path);
}

} // namespace

QString ConnectionPanel::portLabel(const QString& path, const QString& description,
                                   const QString& manufacturer, const QString& serialNumber)
{
    QStringList about;
    if (!description.trimmed().isEmpty())
        about << description.trimmed();
    // A manufacturer the description already names says nothing new.
    if (!manufacturer.trimmed().isEmpty() &&
        !description.contains(manufacturer.trimmed(), Qt::CaseInsensitive))
        about << manufacturer.trimmed();
    if (!serialNumber.trimmed().isEmpty())
        about << tr("SN %1").arg(serialNumber.trimmed());
    return about.isEmpty() ? path : tr("%1 — %2").arg(path, about.join(QStringLiteral(" · ")));
}

QString ConnectionPanel::portToolTip(const QString& path, const QString& description,
                                     const QString& manufacturer, const QString& serialNumber)
{
    const QString unknown = tr("not given");
    auto said = [&](const QString& v) { return v.trimmed().isEmpty() ? unknown : v.trimmed(); };
    return tr("Port: %1\nDescription: %2\nManufacturer: %3\nSerial number: %4")
        .arg(path, said(description), said(manufacturer), said(serialNumber));
}

ConnectionPanel::ConnectionPanel(QWidget* parent)
    : QWidget(parent), m_form(new QWidget), m_line(new QWidget), m_summary(new QLabel),
      m_port(new QComboBox), m_baud(new QComboBox), m_format(new QComboBox), m_status(new QLabel),
      m_warning(new QLabel), m_sensor(new QLineEdit), m_operator(new QLineEdit)
{
    m_sensor->setPlaceholderText(tr("serial number on the sensor"));
    m_sensor->setToolTip(tr("The sensor's serial number: the profile, the history and the "
                            "certificate keep the calibration under it"));
    m_operator->setToolTip(tr("Who calibrates: written on the profile and the certificate"));
    m_port->setToolTip(tr("The serial port of the magnetometer, with what the system says of it "
                          "(description, manufacturer, serial number); any path (a pty, a "
                          "symlink) can be typed"));
    m_format->setToolTip(tr("The wire format the device speaks; auto recognises it from the "
                            "first lines"));
    // Plain text only: it goes into firmware files and certificates (safetext::isControl's set:
    // no line end, no escape, no turn of the writing direction).
    const QRegularExpression plain(QStringLiteral("[^\\x{0}-\\x{1f}\\x{7f}-\\x{9f}\\x{2028}\\x{"
                                                  "2029}\\x{202a}-\\x{202e}\\x{2066}-\\x{2069}]*"));
    m_sensor->setValidator(new QRegularExpressionValidator(plain, m_sensor));
    m_sensor->setObjectName("sensorId");
    m_operator->setPlaceholderText(tr("your name"));
    m_operator->setValidator(new QRegularExpressionValidator(plain, m_operator));
    m_port->setEditable(true); // a pty or any path can be typed
    m_port->lineEdit()->setToolTip(m_port->toolTip());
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
    refresh->setObjectName("refreshPorts");
    refresh->setToolTip(tr("List the serial ports again (after plugging in an adapter)"));
    connectButton->setObjectName("connect");
    connectButton->setToolTip(tr("Open the port with this baud rate and format, and start "
                                 "collecting"));
    simulate->setObjectName("simulate");
    simulate->setToolTip(tr("Start the built-in simulated magnetometer, to try the bench "
                            "without a sensor (Ctrl+M)"));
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
    // A flight controller's compass: chosen before connecting, and offered again (with the
    // vehicle's device ids) while connected, where choosing another reconnects on it.
    m_compassRow = new QWidget;
    m_compass = new QComboBox;
    m_compass->setObjectName("compass");
    m_compass->setToolTip(tr("MAVLink: which of the flight controller's compasses to calibrate "
                             "(1 streams as SCALED_IMU, 2 as SCALED_IMU2, 3 as SCALED_IMU3); "
                             "once the vehicle is identified each is named with its device id, "
                             "and choosing another reconnects on it"));
    for (int n = 1; n <= 3; ++n)
        m_compass->addItem(tr("Compass %1").arg(n), n);
    auto* compassLine = new QHBoxLayout(m_compassRow);
    compassLine->setContentsMargins(0, 0, 0, 0);
    auto* compassLabel = new QLabel(tr("Compass"));
    compassLabel->setToolTip(m_compass->toolTip());
    compassLine->addWidget(compassLabel);
    compassLine->addWidget(m_compass, 1);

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
    layout->addWidget(m_compassRow);
    layout->addWidget(m_status);
    layout->addWidget(m_warning);
    layout->addLayout(who);

    connect(refresh, &QPushButton::clicked, this, &ConnectionPanel::refreshPorts);
    connect(simulate, &QPushButton::clicked, this, &ConnectionPanel::simulateRequested);
    connect(disconnectButton, &QPushButton::clicked, this, &ConnectionPanel::disconnectRequested);
    connect(connectButton, &QPushButton::clicked, this, [this] {
        SessionOptions o;
        o.serial.port = port();
        o.serial.baud = m_baud->currentData().toInt();
        o.autoBaud = o.serial.baud == 0;
        if (o.autoBaud)
            o.serial.baud = DeviceSession::kAutoBaudRates[0];
        if (m_format->currentIndex() > 0)
            o.protocol = static_cast<Protocol>(m_format->currentData().toInt());
        VehicleLink::prepare(o, compass()); // inert unless the link turns out to be MAVLink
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
        settings.setValue("connection/compass", compass());
        Q_EMIT connectRequested(o);
    });
    refreshPorts();
    QSettings settings;
    if (settings.contains("connection/port"))
        choosePort(m_port, settings.value("connection/port").toString());
    const int baud = m_baud->findData(settings.value("connection/baud", 0).toInt());
    m_baud->setCurrentIndex(std::max(0, baud));
    m_format->setCurrentIndex(
        std::clamp(settings.value("connection/format", 0).toInt(), 0, m_format->count() - 1));
    setCompass(settings.value("connection/compass", 1).toInt());
    connect(m_format, &QComboBox::currentIndexChanged, this, &ConnectionPanel::updateCompassRow);
    connect(m_compass, &QComboBox::activated, this, [this] {
        QSettings().setValue("connection/compass", compass());
        if (m_connected)
            Q_EMIT compassChosen(compass());
    });
    updateCompassRow();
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
    // A listed port shows its description too: its item's data is the path.
    const QString text = m_port->currentText().trimmed();
    const int i = m_port->findText(text);
    return i >= 0 && !m_port->itemData(i).toString().isEmpty() ? m_port->itemData(i).toString()
                                                               : text;
}
int ConnectionPanel::baud() const
{
    return m_baud->currentData().toInt();
}

void ConnectionPanel::requestConnect(const QString& port, int baud)
{
    choosePort(m_port, port);
    m_baud->setCurrentIndex(std::max(0, m_baud->findData(baud)));
    connectNow();
}

void ConnectionPanel::connectNow()
{
    m_connect->click();
}

void ConnectionPanel::refreshPorts()
{
    const QString current = port();
    m_port->clear();
    for (const auto& p : SerialLink::availablePorts()) {
        m_port->addItem(portLabel(p.path, p.description, p.manufacturer, p.serialNumber), p.path);
        m_port->setItemData(m_port->count() - 1,
                            portToolTip(p.path, p.description, p.manufacturer, p.serialNumber),
                            Qt::ToolTipRole);
    }
    if (!current.isEmpty())
        choosePort(m_port, current);
}

void ConnectionPanel::setConnected(bool connected, const QString& summary, const QString& port)
{
    m_connectedPort = connected ? port : QString();
    m_summary->setToolTip(m_connectedPort.isEmpty()
                              ? QString()
                              : tr("Connected to %1; Disconnect (Ctrl+D) to choose another port")
                                    .arg(m_connectedPort));
    if (connected != m_connected) {
        m_connected = connected;
        m_form->setVisible(!connected);
        m_line->setVisible(connected);
    }
    if (!summary.isEmpty())
        m_summary->setText(summary);
    updateCompassRow();
}

int ConnectionPanel::compass() const
{
    return std::clamp(m_compass->currentData().toInt(), 1, 3);
}

void ConnectionPanel::setCompass(int compass)
{
    const int i = m_compass->findData(std::clamp(compass, 1, 3));
    if (i >= 0)
        m_compass->setCurrentIndex(i);
}

QString ConnectionPanel::compassLabel(const VehicleLink::Compass& c)
{
    if (c.deviceIdKnown && c.deviceId != 0)
        return tr("Compass %1 — device id %2").arg(c.number).arg(c.deviceId);
    return c.deviceIdKnown ? tr("Compass %1 — no device id").arg(c.number)
                           : tr("Compass %1").arg(c.number);
}

void ConnectionPanel::setVehicle(bool active, const std::vector<VehicleLink::Compass>& compasses)
{
    m_vehicleActive = active;
    // The vehicle's compasses, the chosen one always among them; before it is known, 1…3.
    std::vector<VehicleLink::Compass> items = compasses;
    const int chosen = compass();
    if (items.empty())
        for (int n = 1; n <= 3; ++n)
            items.push_back(VehicleLink::Compass{n, 0, 0, false});
    if (std::none_of(items.begin(), items.end(),
                     [&](const VehicleLink::Compass& c) { return c.number == chosen; }))
        items.push_back(VehicleLink::Compass{chosen, 0, 0, false});
    std::sort(items.begin(), items.end(),
              [](const auto& a, const auto& b) { return a.number < b.number; });
    bool same = m_compass->count() == int(items.size());
    for (int i = 0; same && i < m_compass->count(); ++i)
        same = m_compass->itemData(i).toInt() == items[i].number &&
               m_compass->itemText(i) == compassLabel(items[i]);
    if (!same) {
        const QSignalBlocker quiet(m_compass);
        m_compass->clear();
        for (const auto& c : items)
            m_compass->addItem(compassLabel(c), c.number);
        setCompass(chosen);
    }
    updateCompassRow();
}

void ConnectionPanel::updateCompassRow()
{
    // Before connecting: for a format that may be MAVLink; connected: while the link is.
    const bool mayBeMavlink =
        m_format->currentIndex() == 0 ||
        m_format->currentData().toInt() == static_cast<int>(Protocol::Mavlink);
    m_compassRow->setVisible(m_connected ? m_vehicleActive : mayBeMavlink);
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
