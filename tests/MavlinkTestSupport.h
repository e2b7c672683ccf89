#pragma once

// What the MAVLink suites share: frames of the message structs, decoding a stream, signing.

#include "DecoderTestSupport.h"

#include "device/Mavlink.h"
#include "device/MavlinkDecoder.h"

namespace mavlinktest {

using namespace magbench;
using namespace magbench::mavlink;
using decodertest::Decoded;
using decodertest::feedInPieces;

inline QByteArray bytesOf(const Frame& f)
{
    return encodeFrame(f);
}

template <class M>
QByteArray wire(const M& m, std::uint8_t sys = 1, std::uint8_t comp = 1, int version = 2)
{
    return encodeFrame(frameOf(m, sys, comp, 0, version));
}

inline ScaledImu imu(std::int16_t x, std::int16_t y, std::int16_t z, std::uint32_t id = kScaledImu)
{
    ScaledImu m;
    m.messageId = id;
    m.timeBootMs = 1000;
    m.acc = {10, 20, 980};
    m.mag = {x, y, z};
    return m;
}

inline Heartbeat heartbeat(std::uint8_t type, std::uint8_t autopilot)
{
    Heartbeat h;
    h.type = type;
    h.autopilot = autopilot;
    h.baseMode = 0x51;
    h.systemStatus = 4;
    return h;
}

inline std::vector<Frame> parseAll(const QByteArray& bytes, Parser* out = nullptr)
{
    Parser p;
    std::vector<Frame> frames;
    p.feed(bytes, frames);
    if (out)
        *out = p;
    return frames;
}

inline Decoded decode(const QByteArray& bytes, const MavlinkSource& source = {},
                      const std::vector<qsizetype>& cuts = {})
{
    MavlinkDecoder d(source);
    return feedInPieces(d, bytes, cuts);
}

/// A frame whose payload, CRC and signature are written here, byte by byte.
inline QByteArray signedFrame(const QByteArray& unsignedFrame)
{
    QByteArray f = unsignedFrame.chopped(2); // without its CRC
    f[2] = char(kIncompatSigned);
    const MessageInfo* info =
        messageInfo(std::uint8_t(f[7]) | std::uint8_t(f[8]) << 8 | std::uint8_t(f[9]) << 16);
    std::uint16_t crc = crcX25(QByteArrayView(f).sliced(1));
    const char extra = char(info->crcExtra);
    crc = crcX25(QByteArrayView(&extra, 1), crc);
    f.append(char(crc & 0xff)).append(char(crc >> 8));
    return f + QByteArray::fromHex("01"
                                   "a1b2c3d4e5f6"
                                   "0102030405fe"); // link, time, signature
}

} // namespace mavlinktest
