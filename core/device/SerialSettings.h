#pragma once

#include <QSerialPort>
#include <QString>

namespace magbench {

/// How to open a serial port: a path from the port list or typed by hand (a pty, /dev/ttyUSB0).
struct SerialSettings
{
    QString port;
    qint32 baud = 115200;
    QSerialPort::DataBits dataBits = QSerialPort::Data8;
    QSerialPort::Parity parity = QSerialPort::NoParity;
    QSerialPort::StopBits stopBits = QSerialPort::OneStop;
    QSerialPort::FlowControl flowControl = QSerialPort::NoFlowControl;
    /// Native-USB boards (Teensy, Adafruit) wait in while(!Serial) until the host asserts DTR.
    bool dtr = true;
    /// Silence longer than this is reported once, as "no data".
    int noDataTimeoutMs = 3000;
};

/// The state of a link, each change with a message a technician understands.
enum class LinkState {
    Closed, ///< not opened, or closed on request
    Open,   ///< open and receiving
    NoData, ///< open, but nothing came for noDataTimeoutMs
    Failed, ///< could not open, or lost: the message says why
};

/// The port is open, whether data comes or not (NoData is a quiet device, not a closed port).
inline bool portOpen(LinkState state)
{
    return state == LinkState::Open || state == LinkState::NoData;
}

/// Why a link failed, for callers that act on it: a port that never existed is not waited for,
/// a vanished one is.
enum class LinkFailure {
    None,
    NoSuchPort, ///< nothing at that path
    Permission, ///< it exists, but this user may not open it
    Busy,       ///< another program has it open
    Settings,   ///< it refuses the baud rate or the framing
    Vanished,   ///< it was open and went away (cable pulled, device reset)
    Other,
};

} // namespace magbench
