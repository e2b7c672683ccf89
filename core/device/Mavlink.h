#pragma once

#include <QByteArray>
#include <QByteArrayView>

#include <array>
#include <cstdint>
#include <optional>
#include <type_traits>
#include <vector>

/// MAVLink v1/v2 framing and the messages a compass calibration needs, written from the message
/// definitions (mavlink/mavlink message_definitions/v1.0/common.xml). Pure: no I/O, no clock.
///
/// Wire layout: a message's fields are sent sorted by the size of their type, largest first
/// (stable for equal sizes; arrays by their element's size), then the extension fields in the
/// order the XML declares them. All numbers little-endian. A v2 payload's trailing zero bytes
/// are truncated on the wire (at least one byte kept) and zero-filled again on reading.
namespace magbench::mavlink {

/// Message ids (common.xml).
enum MessageId : std::uint32_t {
    kHeartbeat = 0,
    kParamRequestRead = 20,
    kParamRequestList = 21,
    kParamValue = 22,
    kParamSet = 23,
    kGpsRawInt = 24,
    kScaledImu = 26,
    kRawImu = 27,
    kAttitude = 30,
    kRequestDataStream = 66,
    kCommandLong = 76,
    kCommandAck = 77,
    kHighresImu = 105,
    kScaledImu2 = 116,
    kScaledImu3 = 129,
    kStatusText = 253,
};

// Enumerations used here (common.xml / minimal.xml).
constexpr std::uint8_t kAutopilotGeneric = 0;
constexpr std::uint8_t kAutopilotArdupilotmega = 3;
constexpr std::uint8_t kAutopilotInvalid = 8;
constexpr std::uint8_t kAutopilotPx4 = 12;
constexpr std::uint8_t kTypeFixedWing = 1;
constexpr std::uint8_t kTypeQuadrotor = 2;
constexpr std::uint8_t kTypeGroundRover = 10;
constexpr std::uint8_t kTypeGcs = 6;
constexpr std::uint8_t kParamTypeInt32 = 6;
constexpr std::uint8_t kParamTypeReal32 = 9;
constexpr std::uint16_t kCmdSetMessageInterval = 511;
constexpr std::uint16_t kCmdRequestMessage = 512;
constexpr std::uint8_t kResultAccepted = 0;
constexpr std::uint8_t kDataStreamRawSensors = 1;
constexpr std::uint8_t kMagicV1 = 0xFE;
constexpr std::uint8_t kMagicV2 = 0xFD;
constexpr std::uint8_t kIncompatSigned = 0x01;

/// What the codec knows of a message id: its CRC_EXTRA, its payload length with and without the
/// extension fields, and its name. The table covers every message of common.xml and
/// ardupilotmega.xml (so a real vehicle's other traffic is checked and passed over), not only
/// the ones with a struct below.
struct MessageInfo
{
    std::uint32_t id;
    std::uint8_t crcExtra;
    int length;     ///< with the extensions
    int baseLength; ///< without them (a v1 frame's length)
    const char* name;
};
/// nullptr for an id the table does not hold.
const MessageInfo* messageInfo(std::uint32_t id);

/// CRC-16/MCRF4XX as MAVLink uses it ("X.25": polynomial 0x1021 reflected, init 0xFFFF, no final
/// xor); crcX25("123456789") = 0x6F91.
std::uint16_t crcX25(QByteArrayView bytes, std::uint16_t crc = 0xffff);

/// One frame, v1 or v2.
struct Frame
{
    int version = 2; ///< 1 (0xFE) or 2 (0xFD)
    std::uint8_t sequence = 0;
    std::uint8_t systemId = 0;
    std::uint8_t componentId = 0;
    std::uint32_t messageId = 0; ///< v1: 0…255; v2: 24 bits
    /// The payload. Decoded: zero-filled to the message's full length when its id is known.
    QByteArray payload;
    std::uint8_t incompatFlags = 0; ///< v2 only; kIncompatSigned when a signature followed
    std::uint8_t compatFlags = 0;   ///< v2 only
    bool operator==(const Frame&) const = default;
};

/// The frame's bytes: magic, header, payload (v2: trailing zeros truncated), CRC over everything
/// after the magic plus the message's CRC_EXTRA. Never signed (incompatFlags are sent as 0).
/// Empty for a message id the table does not hold, or a v1 frame with an id above 255.
QByteArray encodeFrame(const Frame& frame);

/// Reads frames from a byte stream cut anywhere (state carries over between feed() calls).
/// Bytes before a magic byte are skipped; a frame whose CRC does not match is dropped and the
/// search goes on from the byte after its magic; a v2 frame with an unknown message id cannot
/// be checked and is dropped the same way; a v2 signature (13 bytes) is read and not checked.
/// Every frame it returns passed its CRC.
/// A v1 header whose length is not one its message can have (from the base length to the full
/// length: v1 payloads are not truncated) starts no frame: its magic is skipped as noise.
class Parser
{
public:
    void feed(QByteArrayView bytes, std::vector<Frame>& frames);

    long long badCrc() const { return m_badCrc; }
    long long unknownIds() const { return m_unknown; }
    /// Bytes that were not part of a frame returned (skipped noise, dropped frames).
    long long skippedBytes() const { return m_skipped; }
    /// Bytes of a frame begun and not yet complete.
    int pending() const { return static_cast<int>(m_buffer.size()); }
    /// Runs of skipped bytes that began after a frame returned (or at the start of the stream),
    /// not at the magic of a dropped frame: noise between frames, each run counted once, when it
    /// begins, however the stream was cut. (Bytes skipped after a dropped frame's magic belong
    /// to that drop, counted in badCrc() or unknownIds().)
    long long noiseRuns() const { return m_noiseRuns; }
    /// The size on the wire (magic, header, payload, CRC, signature) of each frame the last
    /// feed() call returned, in order.
    const std::vector<int>& lastFrameSizes() const { return m_sizes; }

private:
    enum class After { Frame, Noise, Drop };
    void skip(After why);

    QByteArray m_buffer;
    long long m_badCrc = 0, m_unknown = 0, m_skipped = 0;
    long long m_noiseRuns = 0;
    After m_after = After::Frame;
    std::vector<int> m_sizes;
};

/// A fixed-size char[16] (param_id) or char[50] (STATUSTEXT text) as text: up to the first NUL.
QByteArray fixedText(const char* bytes, int size);

// The messages. payload() writes the full (untruncated) payload; parse() reads a payload of any
// length (zero-filling what is missing, ignoring what is beyond the full length).

struct Heartbeat
{
    static constexpr std::uint32_t id = kHeartbeat;
    std::uint8_t type = kTypeGcs;
    std::uint8_t autopilot = kAutopilotInvalid;
    std::uint8_t baseMode = 0;
    std::uint32_t customMode = 0;
    std::uint8_t systemStatus = 0;
    std::uint8_t mavlinkVersion = 3;
    QByteArray payload() const;
    static Heartbeat parse(QByteArrayView payload);
    bool operator==(const Heartbeat&) const = default;
};

struct ParamRequestRead
{
    static constexpr std::uint32_t id = kParamRequestRead;
    std::uint8_t targetSystem = 0, targetComponent = 0;
    QByteArray paramId; ///< up to 16 characters (no NUL sent when 16)
    std::int16_t paramIndex = -1;
    QByteArray payload() const;
    static ParamRequestRead parse(QByteArrayView payload);
    bool operator==(const ParamRequestRead&) const = default;
};

struct ParamRequestList
{
    static constexpr std::uint32_t id = kParamRequestList;
    std::uint8_t targetSystem = 0, targetComponent = 0;
    QByteArray payload() const;
    static ParamRequestList parse(QByteArrayView payload);
    bool operator==(const ParamRequestList&) const = default;
};

struct ParamValue
{
    static constexpr std::uint32_t id = kParamValue;
    QByteArray paramId;
    float paramValue = 0.0f;
    std::uint8_t paramType = kParamTypeReal32;
    std::uint16_t paramCount = 0, paramIndex = 0;
    QByteArray payload() const;
    static ParamValue parse(QByteArrayView payload);
    bool operator==(const ParamValue& o) const; ///< the value compared to its bits
};

struct ParamSet
{
    static constexpr std::uint32_t id = kParamSet;
    std::uint8_t targetSystem = 0, targetComponent = 0;
    QByteArray paramId;
    float paramValue = 0.0f;
    std::uint8_t paramType = kParamTypeReal32;
    QByteArray payload() const;
    static ParamSet parse(QByteArrayView payload);
    bool operator==(const ParamSet& o) const; ///< the value compared to its bits
};

/// SCALED_IMU, SCALED_IMU2 and SCALED_IMU3 share this layout (messageId says which).
/// Accelerometer mG, gyro mrad/s, magnetometer mgauss (= 100 nT), temperature cdegC.
struct ScaledImu
{
    std::uint32_t messageId = kScaledImu; ///< kScaledImu, kScaledImu2 or kScaledImu3
    std::uint32_t timeBootMs = 0;
    std::array<std::int16_t, 3> acc{}, gyro{}, mag{};
    std::int16_t temperature = 0; ///< extension
    QByteArray payload() const;
    static ScaledImu parse(std::uint32_t messageId, QByteArrayView payload);
    bool operator==(const ScaledImu&) const = default;
};

/// RAW_IMU: the sensors' raw values (the magnetometer in its own units).
struct RawImu
{
    static constexpr std::uint32_t id = kRawImu;
    std::uint64_t timeUsec = 0;
    std::array<std::int16_t, 3> acc{}, gyro{}, mag{};
    std::uint8_t imuId = 0;       ///< extension "id"
    std::int16_t temperature = 0; ///< extension
    QByteArray payload() const;
    static RawImu parse(QByteArrayView payload);
    bool operator==(const RawImu&) const = default;
};

/// HIGHRES_IMU: floats; the magnetometer in gauss (= 100 000 nT).
struct HighresImu
{
    static constexpr std::uint32_t id = kHighresImu;
    std::uint64_t timeUsec = 0;
    std::array<float, 3> acc{}, gyro{}, mag{};
    float absPressure = 0, diffPressure = 0, pressureAlt = 0, temperature = 0;
    std::uint16_t fieldsUpdated = 0;
    std::uint8_t imuId = 0; ///< extension "id"
    QByteArray payload() const;
    static HighresImu parse(QByteArrayView payload);
    bool operator==(const HighresImu& o) const; ///< floats compared to their bits
};

struct RequestDataStream
{
    static constexpr std::uint32_t id = kRequestDataStream;
    std::uint8_t targetSystem = 0, targetComponent = 0;
    std::uint8_t streamId = kDataStreamRawSensors;
    std::uint16_t rateHz = 0;
    std::uint8_t startStop = 1;
    QByteArray payload() const;
    static RequestDataStream parse(QByteArrayView payload);
    bool operator==(const RequestDataStream&) const = default;
};

struct CommandLong
{
    static constexpr std::uint32_t id = kCommandLong;
    std::uint8_t targetSystem = 0, targetComponent = 0;
    std::uint16_t command = 0;
    std::uint8_t confirmation = 0;
    std::array<float, 7> params{};
    QByteArray payload() const;
    static CommandLong parse(QByteArrayView payload);
    bool operator==(const CommandLong& o) const; ///< floats compared to their bits
};

struct CommandAck
{
    static constexpr std::uint32_t id = kCommandAck;
    std::uint16_t command = 0;
    std::uint8_t result = 0;
    std::uint8_t progress = 0;        ///< extension
    std::int32_t resultParam2 = 0;    ///< extension
    std::uint8_t targetSystem = 0;    ///< extension
    std::uint8_t targetComponent = 0; ///< extension
    QByteArray payload() const;
    static CommandAck parse(QByteArrayView payload);
    bool operator==(const CommandAck&) const = default;
};

struct StatusText
{
    static constexpr std::uint32_t id = kStatusText;
    std::uint8_t severity = 6;
    QByteArray text;           ///< up to 50 characters (no NUL sent when 50)
    std::uint16_t textId = 0;  ///< extension "id"
    std::uint8_t chunkSeq = 0; ///< extension
    QByteArray payload() const;
    static StatusText parse(QByteArrayView payload);
    bool operator==(const StatusText&) const = default;
};

/// A frame for a message struct.
template <class M>
Frame frameOf(const M& message, std::uint8_t systemId, std::uint8_t componentId,
              std::uint8_t sequence = 0, int version = 2)
{
    Frame f;
    f.version = version;
    f.sequence = sequence;
    f.systemId = systemId;
    f.componentId = componentId;
    if constexpr (std::is_same_v<M, ScaledImu>)
        f.messageId = message.messageId;
    else
        f.messageId = M::id;
    f.payload = message.payload();
    return f;
}

/// A float's bits, and the float of some bits (PX4 sends INT32 parameters bytewise in the float).
std::uint32_t floatBits(float value);
float floatOfBits(std::uint32_t bits);

} // namespace magbench::mavlink
