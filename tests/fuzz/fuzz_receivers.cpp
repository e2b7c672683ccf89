// libFuzzer target: the device-side receivers that the simulated magnetometer and the firmware
// models run, the HMR2300 command receiver (*ddWE, *ddA, *ddR=nnn, ESC …) and the MotionCal
// calibration-packet receiver (0x75 0x54, 16 floats, CRC-16). Fed whole, cut at three points the
// fuzzer chooses, and byte by byte, each gives the same commands (kind, id, rate, replies) and the
// same packets and CRC failures; every packet taken re-encodes to bytes whose CRC checks. The
// simulated firmware loops (NXP, Adafruit, silent; the phase the fuzzer picks), fed the same bytes
// and run pass by pass, store exactly those packets, the last one held, and echo only what they
// hold.
//
//   build-fuzz/bin/fuzz_receivers tests/fuzz/corpus/receivers -max_total_time=60

#include "FuzzSupport.h"

#include "device/CalibrationPacket.h"
#include "device/Hmr2300Commands.h"
#include "sim/DeviceResponder.h"

using namespace magbench;
using fuzzsupport::require;

namespace {

struct Output
{
    std::vector<Hmr2300Commands::Command> commands;
    bool writeEnabled = false;
    std::vector<QByteArray> packets;
    int crcFailures = 0;
    int pending = 0;
};

Output receive(int deviceId, const std::vector<QByteArrayView>& pieces)
{
    Output out;
    Hmr2300Commands commands(deviceId);
    CalibrationPacket::Receiver receiver;
    std::vector<CalibrationPacket> packets;
    for (const QByteArrayView piece : pieces) {
        commands.feed(piece, out.commands);
        receiver.feed(piece, packets);
    }
    out.writeEnabled = commands.writeEnabled();
    for (const auto& p : packets)
        out.packets.push_back(p.toBytes());
    out.crcFailures = receiver.crcFailures();
    out.pending = receiver.pending();
    return out;
}

void requireSame(const Output& a, const Output& b, const char* how)
{
    require(a.commands.size() == b.commands.size(), how);
    for (std::size_t i = 0; i < a.commands.size(); ++i) {
        const auto &x = a.commands[i], &y = b.commands[i];
        require(x.kind == y.kind && x.deviceId == y.deviceId && x.rate == y.rate &&
                    x.addressed == y.addressed && x.accepted == y.accepted && x.reply == y.reply,
                how);
    }
    require(a.writeEnabled == b.writeEnabled, how);
    require(a.packets == b.packets && a.crcFailures == b.crcFailures && a.pending == b.pending,
            how);
}

/// The firmware loop of `model` fed `bytes` (at most its buffer), run until it has read them.
void requireTheLoopStores(EchoModel model, int phase, QByteArrayView bytes,
                          const std::vector<QByteArray>& expected)
{
    auto fw = DeviceResponder::make(Protocol::MotionCal, {model, 10, phase});
    StreamControl control;
    const QByteArrayView fed = bytes.first(std::min<qsizetype>(bytes.size(), 4096));
    require(fw->onHostBytes(fed, control).isEmpty(), "a loop that answered outside its passes");
    std::vector<CalibrationPacket> taken;
    CalibrationPacket::Receiver receiver;
    receiver.feed(fed, taken);
    QByteArray printed;
    for (qsizetype pass = 0; pass < fed.size() + 101; ++pass)
        printed += fw->onPass(control);
    require(fw->calibrationsStored() == static_cast<int>(taken.size()),
            "a loop that stored other packets than the receiver takes");
    require(taken.empty() || fw->held().toBytes() == taken.back().toBytes(), // NaN != NaN
            "a loop holding another packet");
    require(taken.size() <= expected.size(), "a loop that took more than the whole input holds");
    if (model == EchoModel::Silent)
        require(printed.isEmpty(), "a silent firmware that printed");
    else
        require(printed.endsWith(fw->held().cal1Line()) || printed.endsWith(fw->held().cal2Line()),
                "a loop echoing what it does not hold");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    // Choices: [0] the device id, [1..6] three cut points.
    const fuzzsupport::Input in(data, size, 7);
    const int id = in.choice(0) % 100;
    const Output a = receive(id, {in.payload});
    requireSame(a, receive(id, in.pieces(in.cuts(1, 3))), "whole vs cut");
    requireSame(a, receive(id, in.bytes()), "whole vs byte by byte");
    for (const QByteArray& p : a.packets) {
        require(p.size() == CalibrationPacket::size, "a packet of the wrong size");
        require(CalibrationPacket::crc16(p) == 0, "a packet taken whose CRC does not check");
    }
    requireTheLoopStores(static_cast<EchoModel>(1 + in.choice(0) % 3), in.choice(1) % 101,
                         in.payload, a.packets);
    for (const auto& c : a.commands)
        require(c.deviceId >= -1 && c.deviceId <= 99, "a device id outside 0…99");
    return 0;
}
