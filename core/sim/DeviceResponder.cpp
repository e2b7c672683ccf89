#include "DeviceResponder.h"

#include "device/CalibrationPacket.h"
#include "device/Hmr2300Commands.h"

#include <algorithm>
#include <cmath>

namespace magbench {
namespace {

/// A plain text streamer: no commands to answer.
class SilentResponder : public DeviceResponder
{
public:
    QByteArray onHostBytes(QByteArrayView, StreamControl&) override { return {}; }
};

/// NXPMotionSense / Adafruit imucal: takes the 68-byte calibration packet, stores it, and
/// echoes what it holds as Cal1:/Cal2: lines, at once (Immediate) or in its loop's cycle.
class CalibrationReceiver : public DeviceResponder
{
public:
    explicit CalibrationReceiver(const FirmwareLoop& loop)
        : m_loop(loop), m_count(std::clamp(loop.startPass, 0, 100))
    {
    }

    QByteArray onHostBytes(QByteArrayView bytes, StreamControl& control) override
    {
        if (m_loop.model != EchoModel::Immediate) {
            // The USB/UART buffer the loop reads from (bounded as a real one is: what does not
            // fit is lost).
            m_input.append(bytes.first(std::min(bytes.size(), kInputBuffer - m_input.size())));
            return {};
        }
        std::vector<CalibrationPacket> packets;
        m_receiver.feed(bytes, packets);
        QByteArray reply;
        for (const auto& p : packets) {
            if (store(p, control))
                reply += p.echoLines();
        }
        return reply;
    }

    int passMs() const override
    {
        return m_loop.model == EchoModel::Immediate ? 0 : std::max(1, m_loop.passMs);
    }

    QByteArray onPass(StreamControl& control) override
    {
        // loop(): count the pass, read one byte; Cal1 at a count of 50 or past 100, Cal2 from
        // 100 on (NXP's 10000 after a write gives both at once).
        ++m_count;
        if (!m_input.isEmpty()) {
            std::vector<CalibrationPacket> packets;
            m_receiver.feed(QByteArrayView(m_input).first(1), packets);
            m_input.remove(0, 1);
            for (const auto& p : packets) {
                if (store(p, control) && m_loop.model == EchoModel::Nxp)
                    m_count = 10000; // NXPMotionSense: echo at once
            }
        }
        if (m_loop.model == EchoModel::Silent)
            return {};
        QByteArray out;
        if (m_count == 50 || m_count > 100) {
            out += m_held.cal1Line();
            ++m_count;
        }
        if (m_count >= 100) {
            out += m_held.cal2Line();
            m_count = 0;
        }
        return out;
    }

    int calibrationsStored() const override { return m_stored; }
    CalibrationPacket held() const override { return m_held; }

private:
    static constexpr qsizetype kInputBuffer = 4096;

    bool store(const CalibrationPacket& p, StreamControl& control)
    {
        if (control.lostCalibrationPackets > 0) {
            --control.lostCalibrationPackets; // lost on the line: never stored, no echo
            return false;
        }
        m_held = p;
        ++m_stored;
        return true;
    }

    FirmwareLoop m_loop;
    CalibrationPacket::Receiver m_receiver;
    CalibrationPacket m_held;
    QByteArray m_input;
    int m_count = 0;
    int m_stored = 0;
};

/// The HMR2300's command interpreter: mode, rate, continuous and polled output, ESC.
class Hmr2300Responder : public DeviceResponder
{
public:
    QByteArray onHostBytes(QByteArrayView bytes, StreamControl& control) override
    {
        std::vector<Hmr2300Commands::Command> commands;
        m_parser.feed(bytes, commands);
        QByteArray reply;
        for (const auto& c : commands) {
            reply += c.reply;
            if (!c.accepted)
                continue;
            using K = Hmr2300Commands::Kind;
            switch (c.kind) {
            case K::Ascii:
                control.protocol = Protocol::Hmr2300Ascii;
                break;
            case K::Binary:
                control.protocol = Protocol::Hmr2300Binary;
                break;
            case K::Continuous:
                control.streaming = true;
                break;
            case K::Stop:
                control.streaming = false;
                break;
            case K::Rate:
                control.rateHz = c.rate;
                break;
            case K::Poll:
                ++control.polls;
                break;
            case K::Query:
                reply += Hmr2300Commands::setupLine(control.protocol == Protocol::Hmr2300Binary,
                                                    control.streaming, 0,
                                                    static_cast<int>(std::lround(control.rateHz)));
                break;
            case K::WriteEnable:
            case K::Invalid:
                break;
            }
        }
        return reply;
    }

private:
    Hmr2300Commands m_parser{0};
};

} // namespace

std::unique_ptr<DeviceResponder> DeviceResponder::make(Protocol protocol, const FirmwareLoop& loop)
{
    switch (protocol) {
    case Protocol::MotionCal:
    case Protocol::Uni:
        return std::make_unique<CalibrationReceiver>(loop);
    case Protocol::Hmr2300Ascii:
    case Protocol::Hmr2300Binary:
        return std::make_unique<Hmr2300Responder>();
    case Protocol::Csv:
        break;
    }
    return std::make_unique<SilentResponder>();
}

} // namespace magbench
