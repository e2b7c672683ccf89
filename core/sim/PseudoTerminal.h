#pragma once

#include <QByteArray>
#include <QString>

namespace magbench {

/// A POSIX pseudo-terminal: the simulated device holds the master, clients open slavePath() as
/// they would /dev/ttyUSB0. The slave is set raw (no echo, no CR/LF translation), so bytes cross
/// unchanged, and kept open here so that a client closing it does not end the device.
class PseudoTerminal
{
public:
    PseudoTerminal();
    ~PseudoTerminal();
    PseudoTerminal(const PseudoTerminal&) = delete;
    PseudoTerminal& operator=(const PseudoTerminal&) = delete;

    bool isOpen() const { return m_master >= 0; }
    QString errorString() const { return m_error; }
    /// The path a client opens, e.g. /dev/pts/7.
    QString slavePath() const { return m_slavePath; }
    int masterFd() const { return m_master; }

    /// Writes all of `bytes` (waiting while the terminal buffer is full, up to timeoutMs).
    /// False when the terminal is gone or stays full.
    bool writeAll(const QByteArray& bytes, int timeoutMs = 1000);
    /// Throws away what was written and not read (nobody has the port open): a reader that
    /// opens it later gets the stream from then, not a full buffer of old bytes.
    void discardUnread();
    /// Reads what is there, waiting up to timeoutUs microseconds for the first byte; empty when
    /// nothing came.
    QByteArray read(long long timeoutUs);
    /// The baud rate the client set on its end (what a real UART would be clocked at).
    int clientBaud() const;
    /// Closes the device end: a client sees the port vanish, as when a cable is pulled.
    void close();

private:
    int m_master = -1;
    int m_slave = -1;
    QString m_slavePath;
    QString m_error;
};

} // namespace magbench
