#include "device/Hmr2300Commands.h"

#include <algorithm>

namespace magbench {

namespace {

constexpr char kEscape = 0x1b;
// The longest command is "*ddR=nnn" or "*99!BR=F" (8 characters); the device answers
// "Re-Enter" to input that runs on well past that.
constexpr std::size_t kMaxCommand = 15;

bool validId(int id)
{
    return id >= 0 && id <= Hmr2300Commands::globalId;
}

QByteArray command(int deviceId, const char* body)
{
    if (!validId(deviceId))
        return {};
    return QByteArray("*") + QByteArray::number(deviceId).rightJustified(2, '0') + body + '\r';
}

Hmr2300Commands::Command invalid(int deviceId = -1)
{
    Hmr2300Commands::Command c;
    c.deviceId = deviceId;
    c.reply = QByteArrayLiteral("Re-Enter\r");
    return c;
}

} // namespace

QByteArray Hmr2300Commands::writeEnable(int deviceId)
{
    return command(deviceId, "WE");
}

QByteArray Hmr2300Commands::ascii(int deviceId)
{
    return command(deviceId, "A");
}

QByteArray Hmr2300Commands::binary(int deviceId)
{
    return command(deviceId, "B");
}

QByteArray Hmr2300Commands::continuous(int deviceId)
{
    return command(deviceId, "C");
}

QByteArray Hmr2300Commands::stop()
{
    return QByteArray(1, kEscape);
}

QByteArray Hmr2300Commands::rate(int deviceId, int samplesPerSecond)
{
    if (std::find(allowedRates.begin(), allowedRates.end(), samplesPerSecond) == allowedRates.end())
        return {};
    return command(deviceId, ("R=" + QByteArray::number(samplesPerSecond)).constData());
}

QByteArray Hmr2300Commands::poll(int deviceId)
{
    return command(deviceId, "P");
}

QByteArray Hmr2300Commands::query(int deviceId)
{
    return command(deviceId, "Q");
}

QByteArray Hmr2300Commands::setupLine(bool binaryMode, bool continuousMode, int deviceId, int rate)
{
    return QByteArray(binaryMode ? "BINARY" : "ASCII") + (continuousMode ? ", CONT" : ", POLLED") +
           ", S/R ON, ZERO OFF, AVG OFF, R ON, ID=" + // notr
           QByteArray::number(deviceId).rightJustified(2, '0') + ", " + QByteArray::number(rate) +
           " sps\r";
}

Hmr2300Commands::Hmr2300Commands(int deviceId) : m_deviceId(deviceId)
{
    m_line.reserve(kMaxCommand + 1);
}

void Hmr2300Commands::feed(QByteArrayView hostBytes, std::vector<Command>& commands)
{
    for (const char c : hostBytes) {
        if (c == kEscape) {
            // ESC acts at once, whatever was being typed.
            m_line.clear();
            m_overflow = false;
            Command stop;
            stop.kind = Kind::Stop;
            stop.accepted = true;
            commands.push_back(stop);
            continue;
        }
        if (c == '\n')
            continue; // hosts may append LF; the device goes by CR
        if (c == '\r') {
            if (!m_overflow && !m_line.empty())
                commands.push_back(
                    parse(QByteArrayView(m_line.data(), static_cast<qsizetype>(m_line.size()))));
            m_line.clear();
            m_overflow = false;
            continue;
        }
        if (m_overflow)
            continue;
        m_line.push_back(c);
        if (m_line.size() > kMaxCommand) {
            m_overflow = true;
            m_line.clear();
            m_writeEnabled = false;
            commands.push_back(invalid());
        }
    }
}

Hmr2300Commands::Command Hmr2300Commands::parse(QByteArrayView line)
{
    while (!line.isEmpty() && line.front() == ' ')
        line = line.sliced(1);
    const bool digits =
        line.size() >= 3 && line[1] >= '0' && line[1] <= '9' && line[2] >= '0' && line[2] <= '9';
    if (line.isEmpty() || line[0] != '*' || !digits) {
        m_writeEnabled = false;
        return invalid();
    }
    const int id = (line[1] - '0') * 10 + (line[2] - '0');
    const bool addressed = id == m_deviceId || id == globalId;
    QByteArray body = line.sliced(3).toByteArray().toUpper();

    Command c = invalid(id);
    if (body == "WE") {
        c.kind = Kind::WriteEnable;
    } else if (body == "A") {
        c.kind = Kind::Ascii;
    } else if (body == "B") {
        c.kind = Kind::Binary;
    } else if (body == "C") {
        c.kind = Kind::Continuous;
    } else if (body == "P") {
        c.kind = Kind::Poll;
    } else if (body == "Q") {
        c.kind = Kind::Query;
    } else if (body.startsWith("R=")) {
        bool ok = false;
        const int r = body.mid(2).toInt(&ok);
        if (ok && std::find(allowedRates.begin(), allowedRates.end(), r) != allowedRates.end()) {
            c.kind = Kind::Rate;
            c.rate = r;
        }
    }
    c.addressed = addressed;
    if (!addressed) {
        // Another unit's command: this one stays silent and keeps its own write enable.
        c.accepted = false;
        c.reply.clear();
        return c;
    }
    if (c.kind == Kind::Invalid) {
        m_writeEnabled = false;
        return c;
    }
    const bool setting = c.kind == Kind::Ascii || c.kind == Kind::Binary || c.kind == Kind::Rate;
    const bool enabled = m_writeEnabled;
    m_writeEnabled = c.kind == Kind::WriteEnable; // WE enables the one command that follows
    c.accepted = !setting || enabled;
    switch (c.kind) {
    case Kind::WriteEnable:
        c.reply = QByteArrayLiteral("OK\r");
        break;
    case Kind::Ascii:
        c.reply = enabled ? QByteArrayLiteral("ASCII_ON\r") : QByteArrayLiteral("WE_OFF\r");
        break;
    case Kind::Binary:
        c.reply = enabled ? QByteArrayLiteral("BINARY_ON\r") : QByteArrayLiteral("WE_OFF\r");
        break;
    case Kind::Rate:
        c.reply = enabled ? QByteArrayLiteral("OK\r") : QByteArrayLiteral("WE_OFF\r");
        break;
    default:
        c.reply.clear(); // P, C and Q answer with data
        break;
    }
    return c;
}

} // namespace magbench
