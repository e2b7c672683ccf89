#pragma once

#include <Eigen/Core>

#include <QByteArray>
#include <QByteArrayView>
#include <QString>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace magbench {

/// The 68-byte calibration packet MotionCal sends and NXPMotionSense / Adafruit firmware store:
/// 0x75 0x54, sixteen little-endian IEEE floats, CRC-16/MODBUS appended low byte first.
class CalibrationPacket
{
public:
    static constexpr int size = 68;

    // MotionCal always sends zero accel and gyro offsets, and the firmwares disagree on their
    // units, so a non-zero value must match the firmware on the other end.
    std::array<float, 3> accelOffsets{}; ///< float 0–2 (NXP: g; Adafruit: m/s²)
    std::array<float, 3> gyroOffsets{};  ///< float 3–5 (NXP: °/s; Adafruit: rad/s)
    std::array<float, 3> hardIron{};     ///< float 6–8: V in µT, subtracted from the raw field
    float field = 50.0f;                 ///< float 9: the field strength B in µT
    /// float 10–15: invW[0][0], [1][1], [2][2], [0][1], [0][2], [1][2] of the symmetric matrix.
    std::array<float, 6> invW{1.0f, 1.0f, 1.0f, 0.0f, 0.0f, 0.0f};

    /// A packet as MotionCal builds it: accel and gyro offsets zero, invW made symmetric.
    static CalibrationPacket fromCalibration(const Eigen::Vector3d& hardIronUt,
                                             const Eigen::Matrix3d& invW, double fieldUt);
    /// invW as the full symmetric 3×3 matrix.
    Eigen::Matrix3d softIron() const;

    /// The 68 bytes on the wire.
    QByteArray toBytes() const;
    /// Reads 68 bytes back; checks the signature and that the CRC over all 68 bytes is 0.
    static std::optional<CalibrationPacket> fromBytes(QByteArrayView bytes,
                                                      QString* error = nullptr);

    /// The firmware's echo after storing: "Cal1:" with 3 decimals, "Cal2:" (invW row-major)
    /// with 4, each ending CR LF, as Arduino's Serial.print(x, digits) writes them.
    QByteArray echoLines() const;
    /// The two lines of echoLines() one at a time (a firmware may print them passes apart).
    QByteArray cal1Line() const;
    QByteArray cal2Line() const;

    /// CRC-16/MODBUS (reflected polynomial 0xA001, init 0xFFFF); check("123456789") = 0x4B37.
    static std::uint16_t crc16(QByteArrayView bytes, std::uint16_t crc = 0xffff);
    /// A number as Arduino's Print::print(double, digits) writes it: "-" if negative, then
    /// rounded half up at the last digit; "nan", "inf", "ovf" beyond its range.
    static QByteArray arduinoFloat(double value, int digits);

    bool operator==(const CalibrationPacket&) const = default;

    /// The firmware's receiving side: bytes arrive one at a time or in any chunks; a packet
    /// starts with 0x75 0x54 and is taken when all 68 bytes give CRC 0. After a 0x75 any byte
    /// but 0x54 starts it over, and is dropped (a second 0x75 too: "0x75, then a whole packet"
    /// loses the packet). After a bad CRC it looks for 0x75 0x54 inside the bytes it holds (or a
    /// 0x75 as the last byte) and goes on from there. All as NXPMotionSense and the Adafruit
    /// sketches do.
    class Receiver
    {
    public:
        /// Appends every packet completed by `bytes`.
        void feed(QByteArrayView bytes, std::vector<CalibrationPacket>& packets);
        /// 68-byte candidates thrown away for a bad CRC.
        int crcFailures() const { return m_crcFailures; }
        /// Bytes of a packet begun but not finished.
        int pending() const { return m_count; }

    private:
        std::array<unsigned char, size> m_buf{};
        int m_count = 0;
        int m_crcFailures = 0;
    };
};

} // namespace magbench
