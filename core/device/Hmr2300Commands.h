#pragma once

#include <QByteArray>
#include <QByteArrayView>

#include <array>
#include <string>
#include <vector>

namespace magbench {

/// Both sides of the HMR2300 command set (datasheet p.7): the host builds commands, and a
/// simulated device parses the host's bytes into commands and knows what to answer.
class Hmr2300Commands
{
public:
    enum class Kind {
        WriteEnable, ///< *ddWE: the next setting command may change a setting
        Ascii,       ///< *ddA (setting)
        Binary,      ///< *ddB (setting)
        Continuous,  ///< *ddC: stream at the sample rate
        Stop,        ///< ESC: stop streaming
        Rate,        ///< *ddR=nnn (setting)
        Poll,        ///< *ddP: one reading
        Query,       ///< *ddQ: the setup line
        Invalid,     ///< anything else, or a line too long
    };

    /// One command as the device understood it.
    struct Command
    {
        Kind kind = Kind::Invalid;
        int deviceId = -1;     ///< 0…99 as sent; -1 when the input held none (ESC, garbage)
        int rate = 0;          ///< samples per second, for Kind::Rate
        bool addressed = true; ///< for this device: its own id or the global 99
        bool accepted = false; ///< takes effect: addressed, well formed, write-enabled if needed
        /// What the device answers, CR included ("OK\r", "ASCII_ON\r", "WE_OFF\r",
        /// "Re-Enter\r"); empty when it answers with data (P, C, Q) or stays silent.
        QByteArray reply;
    };

    /// The sample rates *ddR= accepts.
    static constexpr std::array<int, 10> allowedRates = {10, 20, 25, 30, 40, 50, 60, 100, 123, 154};
    /// The address every unit on the line answers to.
    static constexpr int globalId = 99;

    // Host side. Each returns the exact bytes to send, or an empty array for an id outside
    // 0…99 or a rate the device does not have.
    /// "*ddWE\r"
    static QByteArray writeEnable(int deviceId);
    /// "*ddA\r"
    static QByteArray ascii(int deviceId);
    /// "*ddB\r"
    static QByteArray binary(int deviceId);
    /// "*ddC\r"
    static QByteArray continuous(int deviceId);
    /// ESC (0x1B), which needs no id and no CR.
    static QByteArray stop();
    /// "*ddR=nnn\r"
    static QByteArray rate(int deviceId, int samplesPerSecond);
    /// "*ddP\r"
    static QByteArray poll(int deviceId);
    /// "*ddQ\r"
    static QByteArray query(int deviceId);
    /// The device's answer to *ddQ, e.g. "ASCII, POLLED, S/R ON, ZERO OFF, AVG OFF, R ON,
    /// ID=00, 20 sps\r".
    static QByteArray setupLine(bool binaryMode, bool continuousMode, int deviceId, int rate);

    // Device side.
    /// A parser for a device that answers to `deviceId` (and to 99).
    explicit Hmr2300Commands(int deviceId = 0);
    /// Parses host bytes, cut anywhere, into commands; state carries over between calls.
    void feed(QByteArrayView hostBytes, std::vector<Command>& commands);
    /// True while a *ddWE waits for the setting command it enables.
    bool writeEnabled() const { return m_writeEnabled; }

private:
    Command parse(QByteArrayView line);

    int m_deviceId;
    std::string m_line;
    bool m_overflow = false; // the line passed the length limit; ignored up to its CR
    bool m_writeEnabled = false;
};

} // namespace magbench
