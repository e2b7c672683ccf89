#include "DeviceResponder.h"

#include "device/CalibrationPacket.h"
#include "device/Hmr2300Commands.h"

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
/// echoes it back as Cal1:/Cal2: lines.
class CalibrationReceiver : public DeviceResponder
{
public:
    QByteArray onHostBytes(QByteArrayView bytes, StreamControl& control) override
    {
        std::vector<CalibrationPacket> packets;
        m_receiver.feed(bytes, packets);
        QByteArray reply;
        for (const auto& p : packets) {
            if (control.lostCalibrationPackets > 0) {
                --control.lostCalibrationPackets; // lost on the line: never stored, no echo
                continue;
            }
            reply += p.echoLines();
        }
        return reply;
    }

private:
    CalibrationPacket::Receiver m_receiver;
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

std::unique_ptr<DeviceResponder> DeviceResponder::make(Protocol protocol)
{
    switch (protocol) {
    case Protocol::MotionCal:
    case Protocol::Uni:
        return std::make_unique<CalibrationReceiver>();
    case Protocol::Hmr2300Ascii:
    case Protocol::Hmr2300Binary:
        return std::make_unique<Hmr2300Responder>();
    case Protocol::Csv:
        break;
    }
    return std::make_unique<SilentResponder>();
}

} // namespace magbench
