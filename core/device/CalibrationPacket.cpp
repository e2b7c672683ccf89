#include "device/CalibrationPacket.h"

#include <bit>
#include <cmath>
#include <cstring>

#include <QCoreApplication>

namespace magbench {

namespace {

constexpr unsigned char kMagic0 = 0x75; // 117
constexpr unsigned char kMagic1 = 0x54; // 84
constexpr int kFloats = 16;

void putFloat(QByteArray& out, float v)
{
    const auto bits = std::bit_cast<std::uint32_t>(v);
    for (int i = 0; i < 4; ++i)
        out.append(static_cast<char>((bits >> (8 * i)) & 0xff));
}

float getFloat(const unsigned char* p)
{
    const std::uint32_t bits = std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 |
                               std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
    return std::bit_cast<float>(bits);
}

std::uint16_t crcOf(const unsigned char* p, int n, std::uint16_t crc = 0xffff)
{
    for (int i = 0; i < n; ++i) {
        crc ^= p[i];
        for (int bit = 0; bit < 8; ++bit)
            crc = (crc & 1) ? static_cast<std::uint16_t>((crc >> 1) ^ 0xa001) : crc >> 1;
    }
    return crc;
}

void appendList(QByteArray& out, const float* v, int n, int digits)
{
    for (int i = 0; i < n; ++i) {
        if (i > 0)
            out.append(',');
        out.append(CalibrationPacket::arduinoFloat(v[i], digits));
    }
}

} // namespace

CalibrationPacket CalibrationPacket::fromCalibration(const Eigen::Vector3d& hardIronUt,
                                                     const Eigen::Matrix3d& invW, double fieldUt)
{
    CalibrationPacket p;
    for (int i = 0; i < 3; ++i)
        p.hardIron[i] = static_cast<float>(hardIronUt[i]);
    p.field = static_cast<float>(fieldUt);
    // Six numbers hold a symmetric matrix; average the pairs rather than trust one triangle.
    p.invW = {static_cast<float>(invW(0, 0)),
              static_cast<float>(invW(1, 1)),
              static_cast<float>(invW(2, 2)),
              static_cast<float>((invW(0, 1) + invW(1, 0)) / 2),
              static_cast<float>((invW(0, 2) + invW(2, 0)) / 2),
              static_cast<float>((invW(1, 2) + invW(2, 1)) / 2)};
    return p;
}

Eigen::Matrix3d CalibrationPacket::softIron() const
{
    Eigen::Matrix3d m;
    m << invW[0], invW[3], invW[4], //
        invW[3], invW[1], invW[5],  //
        invW[4], invW[5], invW[2];
    return m;
}

QByteArray CalibrationPacket::toBytes() const
{
    QByteArray out;
    out.reserve(size);
    out.append(static_cast<char>(kMagic0));
    out.append(static_cast<char>(kMagic1));
    for (const float v : accelOffsets)
        putFloat(out, v);
    for (const float v : gyroOffsets)
        putFloat(out, v);
    for (const float v : hardIron)
        putFloat(out, v);
    putFloat(out, field);
    for (const float v : invW)
        putFloat(out, v);
    const std::uint16_t crc = crc16(out);
    out.append(static_cast<char>(crc & 0xff));
    out.append(static_cast<char>(crc >> 8));
    return out;
}

std::optional<CalibrationPacket> CalibrationPacket::fromBytes(QByteArrayView bytes, QString* error)
{
    auto fail = [&](const QString& why) -> std::optional<CalibrationPacket> {
        if (error)
            *error = why;
        return std::nullopt;
    };
    if (bytes.size() != size)
        return fail(
            QCoreApplication::translate("device", "a calibration packet has 68 bytes, not %1")
                .arg(bytes.size()));
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
    if (p[0] != kMagic0 || p[1] != kMagic1)
        return fail(
            QCoreApplication::translate("device", "no calibration packet signature (0x75 0x54)"));
    if (crcOf(p, size) != 0)
        return fail(QCoreApplication::translate("device", "calibration packet CRC mismatch"));
    float f[kFloats];
    for (int i = 0; i < kFloats; ++i)
        f[i] = getFloat(p + 2 + 4 * i);
    CalibrationPacket c;
    std::memcpy(c.accelOffsets.data(), f, sizeof(float) * 3);
    std::memcpy(c.gyroOffsets.data(), f + 3, sizeof(float) * 3);
    std::memcpy(c.hardIron.data(), f + 6, sizeof(float) * 3);
    c.field = f[9];
    std::memcpy(c.invW.data(), f + 10, sizeof(float) * 6);
    return c;
}

QByteArray CalibrationPacket::cal1Line() const
{
    float cal1[10];
    std::memcpy(cal1, accelOffsets.data(), sizeof(float) * 3);
    std::memcpy(cal1 + 3, gyroOffsets.data(), sizeof(float) * 3);
    std::memcpy(cal1 + 6, hardIron.data(), sizeof(float) * 3);
    cal1[9] = field;
    QByteArray out("Cal1:");
    appendList(out, cal1, 10, 3);
    out.append("\r\n");
    return out;
}

QByteArray CalibrationPacket::cal2Line() const
{
    // The firmware prints its soft-iron matrix row-major: f10 f13 f14 / f13 f11 f15 / f14 f15 f12.
    const float cal2[9] = {invW[0], invW[3], invW[4], invW[3], invW[1],
                           invW[5], invW[4], invW[5], invW[2]};
    QByteArray out("Cal2:");
    appendList(out, cal2, 9, 4);
    out.append("\r\n");
    return out;
}

QByteArray CalibrationPacket::echoLines() const
{
    return cal1Line() + cal2Line();
}

std::uint16_t CalibrationPacket::crc16(QByteArrayView bytes, std::uint16_t crc)
{
    return crcOf(reinterpret_cast<const unsigned char*>(bytes.data()),
                 static_cast<int>(bytes.size()), crc);
}

QByteArray CalibrationPacket::arduinoFloat(double value, int digits)
{
    if (std::isnan(value))
        return QByteArrayLiteral("nan");
    if (std::isinf(value))
        return QByteArrayLiteral("inf");
    if (value > 4294967040.0 || value < -4294967040.0)
        return QByteArrayLiteral("ovf");
    QByteArray out;
    if (value < 0.0) {
        out.append('-'); // so -0.0001 at 3 digits prints "-0.000", as on the device
        value = -value;
    }
    double rounding = 0.5;
    for (int i = 0; i < digits; ++i)
        rounding /= 10.0;
    value += rounding;
    const auto whole = static_cast<unsigned long>(value);
    double rest = value - static_cast<double>(whole);
    out.append(QByteArray::number(static_cast<qulonglong>(whole)));
    if (digits > 0)
        out.append('.');
    for (int i = 0; i < digits; ++i) {
        rest *= 10.0;
        const int d = static_cast<int>(rest);
        out.append(static_cast<char>('0' + d));
        rest -= d;
    }
    return out;
}

void CalibrationPacket::Receiver::feed(QByteArrayView bytes,
                                       std::vector<CalibrationPacket>& packets)
{
    for (const char ch : bytes) {
        const auto b = static_cast<unsigned char>(ch);
        if (m_count == 0) {
            if (b == kMagic0)
                m_buf[m_count++] = b;
            continue;
        }
        if (m_count == 1) {
            // The firmwares' rule: 84 after 117, or start over without this byte.
            if (b == kMagic1)
                m_buf[m_count++] = b;
            else
                m_count = 0;
            continue;
        }
        m_buf[m_count++] = b;
        if (m_count < size)
            continue;
        if (crcOf(m_buf.data(), size) == 0) {
            if (auto p =
                    fromBytes(QByteArrayView(reinterpret_cast<const char*>(m_buf.data()), size)))
                packets.push_back(*p);
            m_count = 0;
            continue;
        }
        ++m_crcFailures;
        // Resynchronise inside what is held: a signature pair, else a 0x75 as the last byte.
        m_count = 0;
        for (int i = 2; i < size - 1; ++i) {
            if (m_buf[i] == kMagic0 && m_buf[i + 1] == kMagic1) {
                m_count = size - i;
                std::memmove(m_buf.data(), m_buf.data() + i, static_cast<std::size_t>(m_count));
                break;
            }
        }
        if (m_count == 0 && m_buf[size - 1] == kMagic0) {
            m_buf[0] = kMagic0;
            m_count = 1;
        }
    }
}

} // namespace magbench
