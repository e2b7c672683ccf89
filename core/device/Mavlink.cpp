#include "device/Mavlink.h"

#include <algorithm>
#include <cstring>
#include <iterator>

// Written from the MAVLink message definitions and the published serialization rules
// (mavlink.io "Packet Serialization"); no MAVLink library code is used. The message table is
// generated data: tools/mavlink_table.py.

namespace magbench::mavlink {

namespace {

constexpr MessageInfo kTable[] = {
#include "device/MavlinkTable.inc"
};

constexpr int kHeaderV1 = 6;  // magic, len, seq, sys, comp, msgid
constexpr int kHeaderV2 = 10; // magic, len, incompat, compat, seq, sys, comp, msgid ×3
constexpr int kChecksum = 2;
constexpr int kSignature = 13;

/// A payload being written: little-endian numbers at their wire offsets.
class Writer
{
public:
    explicit Writer(int length) : m_bytes(length, '\0') {}

    template <class T> Writer& put(T value)
    {
        static_assert(std::is_arithmetic_v<T>);
        unsigned char raw[sizeof(T)];
        std::memcpy(raw, &value, sizeof(T));
        // The host's byte order to little-endian.
        for (std::size_t i = 0; i < sizeof(T); ++i) {
            const std::size_t k = isLittle() ? i : sizeof(T) - 1 - i;
            m_bytes[m_pos++] = static_cast<char>(raw[k]);
        }
        return *this;
    }
    template <class T, std::size_t N> Writer& put(const std::array<T, N>& values)
    {
        for (const T v : values)
            put(v);
        return *this;
    }
    /// A char[size]: the text cut to size, NUL-padded (no NUL when it fills the field).
    Writer& text(const QByteArray& s, int size)
    {
        const int n = std::min<int>(size, static_cast<int>(s.size()));
        std::memcpy(m_bytes.data() + m_pos, s.constData(), static_cast<std::size_t>(n));
        m_pos += size;
        return *this;
    }
    QByteArray bytes() const { return m_bytes; }

    static bool isLittle()
    {
        const std::uint16_t one = 1;
        unsigned char b;
        std::memcpy(&b, &one, 1);
        return b == 1;
    }

private:
    QByteArray m_bytes;
    int m_pos = 0;
};

/// A payload being read: what lies beyond its end reads as zero (v2 truncation).
class Reader
{
public:
    explicit Reader(QByteArrayView payload) : m_bytes(payload) {}

    template <class T> T get()
    {
        static_assert(std::is_arithmetic_v<T>);
        unsigned char raw[sizeof(T)] = {};
        for (std::size_t i = 0; i < sizeof(T); ++i) {
            const std::size_t k = Writer::isLittle() ? i : sizeof(T) - 1 - i;
            raw[k] = byte(m_pos++);
        }
        T value;
        std::memcpy(&value, raw, sizeof(T));
        return value;
    }
    template <class T, std::size_t N> void get(std::array<T, N>& values)
    {
        for (T& v : values)
            v = get<T>();
    }
    QByteArray text(int size)
    {
        char buf[256] = {};
        for (int i = 0; i < size; ++i)
            buf[i] = static_cast<char>(byte(m_pos++));
        return fixedText(buf, size);
    }

private:
    unsigned char byte(qsizetype at) const
    {
        return at < m_bytes.size() ? static_cast<unsigned char>(m_bytes[at]) : 0;
    }
    QByteArrayView m_bytes;
    qsizetype m_pos = 0;
};

int lengthOf(std::uint32_t id)
{
    const MessageInfo* info = messageInfo(id);
    return info ? info->length : 0;
}

} // namespace

const MessageInfo* messageInfo(std::uint32_t id)
{
    const auto* end = std::end(kTable);
    const auto* it =
        std::lower_bound(std::begin(kTable), end, id,
                         [](const MessageInfo& m, std::uint32_t v) { return m.id < v; });
    return it != end && it->id == id ? it : nullptr;
}

std::uint16_t crcX25(QByteArrayView bytes, std::uint16_t crc)
{
    for (const char c : bytes) {
        auto tmp = static_cast<std::uint8_t>(static_cast<std::uint8_t>(c) ^ (crc & 0xff));
        tmp = static_cast<std::uint8_t>(tmp ^ (tmp << 4));
        crc = static_cast<std::uint16_t>((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4));
    }
    return crc;
}

QByteArray encodeFrame(const Frame& frame)
{
    const MessageInfo* info = messageInfo(frame.messageId);
    if (!info || (frame.version == 1 && frame.messageId > 255))
        return {};
    const bool v1 = frame.version == 1;
    // v1 carries no extension fields; v2 drops the trailing zeros, keeping one byte.
    QByteArray payload = frame.payload.left(v1 ? info->baseLength : info->length);
    if (v1)
        payload.append(QByteArray(info->baseLength - payload.size(), '\0'));
    else {
        while (payload.size() > 1 && payload.back() == '\0')
            payload.chop(1);
        if (payload.isEmpty())
            payload.append('\0');
    }
    QByteArray out;
    out.reserve(kHeaderV2 + payload.size() + kChecksum);
    out.append(static_cast<char>(v1 ? kMagicV1 : kMagicV2));
    out.append(static_cast<char>(payload.size()));
    if (!v1) {
        out.append('\0'); // incompat flags: never signed
        out.append(static_cast<char>(frame.compatFlags));
    }
    out.append(static_cast<char>(frame.sequence));
    out.append(static_cast<char>(frame.systemId));
    out.append(static_cast<char>(frame.componentId));
    out.append(static_cast<char>(frame.messageId & 0xff));
    if (!v1) {
        out.append(static_cast<char>(frame.messageId >> 8 & 0xff));
        out.append(static_cast<char>(frame.messageId >> 16 & 0xff));
    }
    out.append(payload);
    std::uint16_t crc = crcX25(QByteArrayView(out).sliced(1));
    const char extra = static_cast<char>(info->crcExtra);
    crc = crcX25(QByteArrayView(&extra, 1), crc);
    out.append(static_cast<char>(crc & 0xff));
    out.append(static_cast<char>(crc >> 8));
    return out;
}

void Parser::skip(After why)
{
    ++m_skipped;
    if (why == After::Drop)
        m_after = After::Drop;
    else if (m_after == After::Frame) {
        ++m_noiseRuns;
        m_after = After::Noise;
    }
}

void Parser::feed(QByteArrayView bytes, std::vector<Frame>& frames)
{
    m_sizes.clear();
    const bool buffered = !m_buffer.isEmpty();
    if (buffered)
        m_buffer.append(bytes);
    const QByteArrayView data = buffered ? QByteArrayView(m_buffer) : bytes;
    const auto* d = reinterpret_cast<const unsigned char*>(data.data());
    const qsizetype n = data.size();
    qsizetype i = 0;
    while (i < n) {
        const unsigned char magic = d[i];
        if (magic != kMagicV1 && magic != kMagicV2) {
            skip(After::Noise);
            ++i;
            continue;
        }
        const bool v1 = magic == kMagicV1;
        const int header = v1 ? kHeaderV1 : kHeaderV2;
        if (n - i < header)
            break; // wait for the rest of the header
        const unsigned char* h = d + i;
        const int length = h[1];
        const std::uint8_t incompat = v1 ? 0 : h[2];
        if (incompat & ~kIncompatSigned) {
            skip(After::Noise); // a flag we cannot know the meaning of: not a frame for us
            ++i;
            continue;
        }
        const std::uint32_t id =
            v1 ? h[5]
               : (std::uint32_t(h[7]) | std::uint32_t(h[8]) << 8 | std::uint32_t(h[9]) << 16);
        const MessageInfo* info = messageInfo(id);
        if (!info) {
            ++m_unknown; // its CRC cannot be checked without the CRC_EXTRA
            skip(After::Drop);
            ++i;
            continue;
        }
        if (v1 && (length < info->baseLength || length > info->length)) {
            // v1 payloads are never truncated: a length no sender writes is a byte of noise
            // that looks like a magic, not a frame to wait for.
            skip(After::Noise);
            ++i;
            continue;
        }
        const int total =
            header + length + kChecksum + ((incompat & kIncompatSigned) ? kSignature : 0);
        if (n - i < total)
            break; // wait for the rest of the frame
        std::uint16_t crc = crcX25(data.sliced(i + 1, header - 1 + length));
        const char extra = static_cast<char>(info->crcExtra);
        crc = crcX25(QByteArrayView(&extra, 1), crc);
        const int at = header + length;
        if (crc != (std::uint16_t(h[at]) | std::uint16_t(h[at + 1]) << 8)) {
            ++m_badCrc; // resynchronise from the byte after this magic
            skip(After::Drop);
            ++i;
            continue;
        }
        Frame f;
        f.version = v1 ? 1 : 2;
        f.incompatFlags = incompat;
        f.compatFlags = v1 ? 0 : h[3];
        f.sequence = h[v1 ? 2 : 4];
        f.systemId = h[v1 ? 3 : 5];
        f.componentId = h[v1 ? 4 : 6];
        f.messageId = id;
        f.payload = data.sliced(i + header, length).toByteArray();
        if (f.payload.size() < info->length)
            f.payload.append(QByteArray(info->length - f.payload.size(), '\0'));
        frames.push_back(std::move(f));
        m_sizes.push_back(total);
        m_after = After::Frame;
        i += total;
    }
    if (buffered)
        m_buffer.remove(0, i);
    else
        m_buffer = bytes.sliced(i).toByteArray();
}

QByteArray fixedText(const char* bytes, int size)
{
    const void* nul = std::memchr(bytes, 0, static_cast<std::size_t>(std::max(0, size)));
    return QByteArray(bytes, nul ? static_cast<int>(static_cast<const char*>(nul) - bytes) : size);
}

std::uint32_t floatBits(float value)
{
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}

float floatOfBits(std::uint32_t bits)
{
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

// The messages, each field at its wire offset (tools/mavlink_table.py prints the order).

QByteArray Heartbeat::payload() const
{
    Writer w(lengthOf(id));
    w.put(customMode).put(type).put(autopilot).put(baseMode).put(systemStatus).put(mavlinkVersion);
    return w.bytes();
}

Heartbeat Heartbeat::parse(QByteArrayView payload)
{
    Reader r(payload);
    Heartbeat m;
    m.customMode = r.get<std::uint32_t>();
    m.type = r.get<std::uint8_t>();
    m.autopilot = r.get<std::uint8_t>();
    m.baseMode = r.get<std::uint8_t>();
    m.systemStatus = r.get<std::uint8_t>();
    m.mavlinkVersion = r.get<std::uint8_t>();
    return m;
}

QByteArray ParamRequestRead::payload() const
{
    Writer w(lengthOf(id));
    w.put(paramIndex).put(targetSystem).put(targetComponent).text(paramId, 16);
    return w.bytes();
}

ParamRequestRead ParamRequestRead::parse(QByteArrayView payload)
{
    Reader r(payload);
    ParamRequestRead m;
    m.paramIndex = r.get<std::int16_t>();
    m.targetSystem = r.get<std::uint8_t>();
    m.targetComponent = r.get<std::uint8_t>();
    m.paramId = r.text(16);
    return m;
}

QByteArray ParamRequestList::payload() const
{
    Writer w(lengthOf(id));
    w.put(targetSystem).put(targetComponent);
    return w.bytes();
}

ParamRequestList ParamRequestList::parse(QByteArrayView payload)
{
    Reader r(payload);
    ParamRequestList m;
    m.targetSystem = r.get<std::uint8_t>();
    m.targetComponent = r.get<std::uint8_t>();
    return m;
}

QByteArray ParamValue::payload() const
{
    Writer w(lengthOf(id));
    w.put(paramValue).put(paramCount).put(paramIndex).text(paramId, 16).put(paramType);
    return w.bytes();
}

ParamValue ParamValue::parse(QByteArrayView payload)
{
    Reader r(payload);
    ParamValue m;
    m.paramValue = r.get<float>();
    m.paramCount = r.get<std::uint16_t>();
    m.paramIndex = r.get<std::uint16_t>();
    m.paramId = r.text(16);
    m.paramType = r.get<std::uint8_t>();
    return m;
}

bool ParamValue::operator==(const ParamValue& o) const
{
    return paramId == o.paramId && floatBits(paramValue) == floatBits(o.paramValue) &&
           paramType == o.paramType && paramCount == o.paramCount && paramIndex == o.paramIndex;
}

QByteArray ParamSet::payload() const
{
    Writer w(lengthOf(id));
    w.put(paramValue).put(targetSystem).put(targetComponent).text(paramId, 16).put(paramType);
    return w.bytes();
}

ParamSet ParamSet::parse(QByteArrayView payload)
{
    Reader r(payload);
    ParamSet m;
    m.paramValue = r.get<float>();
    m.targetSystem = r.get<std::uint8_t>();
    m.targetComponent = r.get<std::uint8_t>();
    m.paramId = r.text(16);
    m.paramType = r.get<std::uint8_t>();
    return m;
}

bool ParamSet::operator==(const ParamSet& o) const
{
    return targetSystem == o.targetSystem && targetComponent == o.targetComponent &&
           paramId == o.paramId && floatBits(paramValue) == floatBits(o.paramValue) &&
           paramType == o.paramType;
}

QByteArray ScaledImu::payload() const
{
    Writer w(lengthOf(kScaledImu)); // the three share one layout
    w.put(timeBootMs).put(acc).put(gyro).put(mag).put(temperature);
    return w.bytes();
}

ScaledImu ScaledImu::parse(std::uint32_t messageId, QByteArrayView payload)
{
    Reader r(payload);
    ScaledImu m;
    m.messageId = messageId;
    m.timeBootMs = r.get<std::uint32_t>();
    r.get(m.acc);
    r.get(m.gyro);
    r.get(m.mag);
    m.temperature = r.get<std::int16_t>();
    return m;
}

QByteArray RawImu::payload() const
{
    Writer w(lengthOf(id));
    w.put(timeUsec).put(acc).put(gyro).put(mag).put(imuId).put(temperature);
    return w.bytes();
}

RawImu RawImu::parse(QByteArrayView payload)
{
    Reader r(payload);
    RawImu m;
    m.timeUsec = r.get<std::uint64_t>();
    r.get(m.acc);
    r.get(m.gyro);
    r.get(m.mag);
    m.imuId = r.get<std::uint8_t>();
    m.temperature = r.get<std::int16_t>();
    return m;
}

QByteArray HighresImu::payload() const
{
    Writer w(lengthOf(id));
    w.put(timeUsec).put(acc).put(gyro).put(mag);
    w.put(absPressure).put(diffPressure).put(pressureAlt).put(temperature);
    w.put(fieldsUpdated).put(imuId);
    return w.bytes();
}

HighresImu HighresImu::parse(QByteArrayView payload)
{
    Reader r(payload);
    HighresImu m;
    m.timeUsec = r.get<std::uint64_t>();
    r.get(m.acc);
    r.get(m.gyro);
    r.get(m.mag);
    m.absPressure = r.get<float>();
    m.diffPressure = r.get<float>();
    m.pressureAlt = r.get<float>();
    m.temperature = r.get<float>();
    m.fieldsUpdated = r.get<std::uint16_t>();
    m.imuId = r.get<std::uint8_t>();
    return m;
}

namespace {
template <std::size_t N> bool sameBits(const std::array<float, N>& a, const std::array<float, N>& b)
{
    for (std::size_t i = 0; i < N; ++i) {
        if (floatBits(a[i]) != floatBits(b[i]))
            return false;
    }
    return true;
}
} // namespace

bool HighresImu::operator==(const HighresImu& o) const
{
    return timeUsec == o.timeUsec && sameBits(acc, o.acc) && sameBits(gyro, o.gyro) &&
           sameBits(mag, o.mag) &&
           sameBits(std::array{absPressure, diffPressure, pressureAlt, temperature},
                    std::array{o.absPressure, o.diffPressure, o.pressureAlt, o.temperature}) &&
           fieldsUpdated == o.fieldsUpdated && imuId == o.imuId;
}

QByteArray RequestDataStream::payload() const
{
    Writer w(lengthOf(id));
    w.put(rateHz).put(targetSystem).put(targetComponent).put(streamId).put(startStop);
    return w.bytes();
}

RequestDataStream RequestDataStream::parse(QByteArrayView payload)
{
    Reader r(payload);
    RequestDataStream m;
    m.rateHz = r.get<std::uint16_t>();
    m.targetSystem = r.get<std::uint8_t>();
    m.targetComponent = r.get<std::uint8_t>();
    m.streamId = r.get<std::uint8_t>();
    m.startStop = r.get<std::uint8_t>();
    return m;
}

QByteArray CommandLong::payload() const
{
    Writer w(lengthOf(id));
    w.put(params).put(command).put(targetSystem).put(targetComponent).put(confirmation);
    return w.bytes();
}

CommandLong CommandLong::parse(QByteArrayView payload)
{
    Reader r(payload);
    CommandLong m;
    r.get(m.params);
    m.command = r.get<std::uint16_t>();
    m.targetSystem = r.get<std::uint8_t>();
    m.targetComponent = r.get<std::uint8_t>();
    m.confirmation = r.get<std::uint8_t>();
    return m;
}

bool CommandLong::operator==(const CommandLong& o) const
{
    return targetSystem == o.targetSystem && targetComponent == o.targetComponent &&
           command == o.command && confirmation == o.confirmation && sameBits(params, o.params);
}

QByteArray CommandAck::payload() const
{
    Writer w(lengthOf(id));
    w.put(command)
        .put(result)
        .put(progress)
        .put(resultParam2)
        .put(targetSystem)
        .put(targetComponent);
    return w.bytes();
}

CommandAck CommandAck::parse(QByteArrayView payload)
{
    Reader r(payload);
    CommandAck m;
    m.command = r.get<std::uint16_t>();
    m.result = r.get<std::uint8_t>();
    m.progress = r.get<std::uint8_t>();
    m.resultParam2 = r.get<std::int32_t>();
    m.targetSystem = r.get<std::uint8_t>();
    m.targetComponent = r.get<std::uint8_t>();
    return m;
}

QByteArray StatusText::payload() const
{
    Writer w(lengthOf(id));
    w.put(severity).text(text, 50).put(textId).put(chunkSeq);
    return w.bytes();
}

StatusText StatusText::parse(QByteArrayView payload)
{
    Reader r(payload);
    StatusText m;
    m.severity = r.get<std::uint8_t>();
    m.text = r.text(50);
    m.textId = r.get<std::uint16_t>();
    m.chunkSeq = r.get<std::uint8_t>();
    return m;
}

} // namespace magbench::mavlink
