#pragma once

#include "device/DeviceSession.h"
#include "device/VehicleLink.h"

#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace magbench {

/// Where the magnetometer is: a listed port or a typed path, baud (or auto), wire format, or the
/// built-in simulated magnetometer; and what the link says, in a technician's words. Once
/// connected the form folds to one line (what is connected, found at which rate); the sensor id
/// and the operator stay in view.
class ConnectionPanel : public QWidget
{
    Q_OBJECT

public:
    explicit ConnectionPanel(QWidget* parent = nullptr);

    void setStatus(LinkState state, const QString& message);
    QString status() const;
    /// A warning that stays until cleared, whatever the link says meanwhile (a recording that
    /// cannot be written while the samples go on); empty clears it.
    void setWarning(const QString& message);
    QString warning() const;
    /// Folds the form to one line saying `summary` while connected (or waiting for a lost port);
    /// unfolds it otherwise.
    void setConnected(bool connected, const QString& summary = {}, const QString& port = {});
    bool folded() const;
    QString summary() const;
    /// Refills the port list from the system.
    void refreshPorts();
    /// The port chosen: the path of a listed port (its item's data), or the path typed.
    QString port() const;
    /// The port the live link is on (empty when none): what the folded line names.
    QString connectedPort() const { return m_connectedPort; }
    /// A listed port as the combo shows it: "/dev/ttyUSB0 — FT232R USB UART · FTDI · SN A5028"
    /// (the parts the system does not know are left out).
    static QString portLabel(const QString& path, const QString& description,
                             const QString& manufacturer, const QString& serialNumber);
    /// The same, one fact a line, for the item's tooltip.
    static QString portToolTip(const QString& path, const QString& description,
                               const QString& manufacturer, const QString& serialNumber);
    /// Connects with the values in the form, as the Connect button does.
    void connectNow();
    /// The baud rate chosen; 0 for auto.
    int baud() const;
    /// What the Connect button does, with these values in the fields (baud 0: auto).
    void requestConnect(const QString& port, int baud);
    /// Who and what is calibrated, for the profile, the history and the certificate; empty
    /// when not given.
    QString sensorId() const;
    QString operatorName() const;
    void setSensorId(const QString& id);

    /// The flight controller's compass chosen (1…3): what a MAVLink connection streams, and
    /// what a calibration of it is written into.
    int compass() const;
    void setCompass(int compass);
    /// What the vehicle on the link has (`active`: the link is MAVLink): the compass row stays
    /// in view while connected, its items naming each compass with its device id.
    void setVehicle(bool active, const std::vector<VehicleLink::Compass>& compasses);
    /// "Compass 1 — device id 97539".
    static QString compassLabel(const VehicleLink::Compass& compass);

Q_SIGNALS:
    void connectRequested(const magbench::SessionOptions& options);
    void simulateRequested();
    void disconnectRequested();
    /// The operator chose another compass while connected: a reconnection on it.
    void compassChosen(int compass);

private:
    /// The compass row in view where it applies (see setVehicle).
    void updateCompassRow();

    QWidget* m_form;
    QWidget* m_line;
    QLabel* m_summary;
    QComboBox* m_port;
    QComboBox* m_baud;
    QComboBox* m_format;
    QLabel* m_status;
    QLabel* m_warning;
    QLineEdit* m_sensor;
    QLineEdit* m_operator;
    QPushButton* m_connect;
    QWidget* m_compassRow;
    QComboBox* m_compass;
    bool m_vehicleActive = false;
    bool m_connected = false;
    QString m_connectedPort;
};

} // namespace magbench
