#pragma once

#include "device/DeviceSession.h"

#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace magbench {

/// Where the magnetometer is: a listed port or a typed path, baud, wire format, or the built-in
/// simulated magnetometer; and what the link says, in a technician's words.
class ConnectionPanel : public QWidget
{
    Q_OBJECT

public:
    explicit ConnectionPanel(QWidget* parent = nullptr);

    void setStatus(LinkState state, const QString& message);
    QString status() const;
    /// Refills the port list from the system.
    void refreshPorts();
    QString port() const;
    int baud() const;
    /// What the Connect button does, with these values in the fields.
    void requestConnect(const QString& port, int baud);
    /// Who and what is calibrated, for the profile, the history and the certificate.
    QString sensorId() const;
    QString operatorName() const;
    void setSensorId(const QString& id);

Q_SIGNALS:
    void connectRequested(const magbench::SessionOptions& options);
    void simulateRequested();
    void disconnectRequested();

private:
    QComboBox* m_port;
    QComboBox* m_baud;
    QComboBox* m_format;
    QLabel* m_status;
    QLineEdit* m_sensor;
    QLineEdit* m_operator;
    QPushButton* m_connect;
};

} // namespace magbench
