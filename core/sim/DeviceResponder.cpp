#include "DeviceResponder.h"

#include "device/CalibrationPacket.h"
#include "device/Hmr2300Commands.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace magbench {
namespace {

/// A plain text streamer: no commands to answer.
class SilentResponder : public DeviceResponder
{
public:
    QByteArray onHostBytes(QByteArrayView, StreamControl&) override { return {}; }
};

/// NXPMotionSense / Adafruit imucal: takes the 68-byte calibration packet, stores it, and
/// echoes what it holds as Cal1:/Cal2: lines, at once (Immediate) or in its loop's cycle; with
/// a fault, echoes what it likes (FirmwareLoop::fault).
class CalibrationReceiver : public DeviceResponder
{
public:
    explicit CalibrationReceiver(const FirmwareLoop& loop)
        : m_loop(loop), m_count(std::clamp(loop.startPass, 0, 100))
    {
        if (loop.imuOffsets) {
            m_held.accelOffsets = {0.012f, -0.034f, 0.056f};
            m_held.gyroOffsets = {0.5f, -0.25f, 0.125f};
        }
        m_original = m_held;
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
            const CalibrationPacket before = m_held;
            if (!store(p, control))
                continue;
            switch (m_loop.fault) {
            case EchoFault::Reboot: // the new Cal1:, then what it holds after the reboot
                reply += p.cal1Line() + m_held.echoLines();
                break;
            case EchoFault::Stale:
                reply += p.cal1Line() + before.cal1Line() + m_held.cal2Line();
                break;
            case EchoFault::Late: // each packet's echo comes its delay after it
                m_lateAt.push_back(m_passes + delayPasses());
                break;
            case EchoFault::Partial:
                reply += m_held.cal1Line();
                break;
            case EchoFault::None:
            case EchoFault::Split:
                reply += m_held.echoLines();
                break;
            }
        }
        return reply;
    }

    int passMs() const override
    {
        if (m_loop.model == EchoModel::Immediate)
            return m_loop.fault == EchoFault::Late ? kLatePassMs : 0;
        return std::max(1, m_loop.passMs);
    }

    QByteArray onPass(StreamControl& control) override
    {
        ++m_passes;
        if (m_loop.model == EchoModel::Immediate) { // only a late echo comes in a pass
            QByteArray out;
            while (!m_lateAt.empty() && m_passes >= m_lateAt.front()) {
                m_lateAt.erase(m_lateAt.begin());
                out += m_held.echoLines();
            }
            return out;
        }
        // loop(): count the pass, read one byte; Cal1 at a count of 50 or past 100, Cal2 from
        // 100 on (NXP's 10000 after a write gives both at once).
        ++m_count;
        if (!m_input.isEmpty()) {
            std::vector<CalibrationPacket> packets;
            m_receiver.feed(QByteArrayView(m_input).first(1), packets);
            m_input.remove(0, 1);
            for (const auto& p : packets) {
                const CalibrationPacket before = m_held;
                if (!store(p, control))
                    continue;
                if (m_loop.fault == EchoFault::Reboot) { // echoed whole once, then lost
                    m_rebootTo = m_held;
                    m_held = p;
                }
                if (m_loop.fault == EchoFault::Stale) {
                    m_nextCal1 = p; // the next Cal1: says the new values, once, then the old
                    m_staleCal1 = before;
                }
                if (m_loop.fault == EchoFault::Late && m_passes >= m_quietUntil)
                    m_quietUntil = m_passes + delayPasses(); // from the first packet on
                if (m_loop.model == EchoModel::Nxp)
                    m_count = 10000; // NXPMotionSense: echo at once
            }
        }
        if (m_loop.model == EchoModel::Silent || m_passes < m_quietUntil)
            return {};
        QByteArray out;
        if (m_count == 50 || m_count > 100) {
            if (m_nextCal1) {
                out += m_nextCal1->cal1Line();
                m_nextCal1.reset();
                if (m_staleCal1) {
                    out += m_staleCal1->cal1Line();
                    m_staleCal1.reset();
                }
            } else {
                out += m_held.cal1Line();
            }
            ++m_count;
        }
        if (m_count >= 100) {
            if (!m_partial)
                out += m_held.cal2Line();
            if (m_rebootTo) { // the reboot: what it held before comes back
                m_held = *m_rebootTo;
                m_rebootTo.reset();
            }
            m_count = 0;
        }
        return out;
    }

    int calibrationsStored() const override { return m_stored; }
    CalibrationPacket held() const override { return m_held; }

private:
    static constexpr qsizetype kInputBuffer = 4096;
    static constexpr int kLatePassMs = 10;

    long long delayPasses() const
    {
        const int pass = m_loop.model == EchoModel::Immediate ? kLatePassMs : passMs();
        return std::max(1, m_loop.echoDelayMs / pass);
    }

    /// Takes a packet as the fault has it: what the device holds afterwards.
    bool store(const CalibrationPacket& p, StreamControl& control)
    {
        if (control.lostCalibrationPackets > 0) {
            --control.lostCalibrationPackets; // lost on the line: never stored, no echo
            return false;
        }
        ++m_stored;
        switch (m_loop.fault) {
        case EchoFault::Reboot: // taken, echoed in part, lost in the reboot
            break;
        case EchoFault::Stale: // the Cal2 half only
            m_held.invW = p.invW;
            break;
        case EchoFault::Split: {
            CalibrationPacket h = m_original;
            if (m_stored % 2 == 1) {
                h.accelOffsets = p.accelOffsets;
                h.gyroOffsets = p.gyroOffsets;
                h.hardIron = p.hardIron;
                h.field = p.field;
            } else {
                h.invW = p.invW;
            }
            m_held = h;
            break;
        }
        case EchoFault::Partial:
            m_partial = true;
            m_held = p;
            break;
        case EchoFault::None:
        case EchoFault::Late:
            m_held = p;
            break;
        }
        return true;
    }

    FirmwareLoop m_loop;
    CalibrationPacket::Receiver m_receiver;
    CalibrationPacket m_held, m_original;
    std::optional<CalibrationPacket> m_nextCal1, m_staleCal1, m_rebootTo;
    QByteArray m_input;
    int m_count = 0;
    int m_stored = 0;
    long long m_passes = 0, m_quietUntil = 0;
    std::vector<long long> m_lateAt; ///< when each late echo is due (in passes)
    bool m_partial = false;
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

QByteArray DeviceResponder::sampleBytes(const SimSample& sample, StreamControl& control)
{
    return encodeSample(control.protocol, rawFromNt(control.protocol, sample.outputNt));
}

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
    case Protocol::Mavlink: // a bare SCALED_IMU stream (the vehicle is MavlinkVehicle)
        break;
    }
    return std::make_unique<SilentResponder>();
}

} // namespace magbench
