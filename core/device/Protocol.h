#pragma once

#include <Eigen/Core>

#include <QByteArray>
#include <QByteArrayView>
#include <QString>
#include <QStringList>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace magbench {

/// The wire formats MagBench speaks (shared/docs/protocols.md).
enum class Protocol {
    Csv,           ///< generic text: CSV, space/tab separated, or Arduino-plotter label:value
    MotionCal,     ///< "Raw:" lines, 9 integers, magnetometer 0.1 µT per count, CR-committed
    Uni,           ///< Adafruit "Uni:" lines, floats, magnetometer in µT
    Hmr2300Ascii,  ///< Honeywell HMR2300 ASCII: 27 characters + CR, 150 counts per µT
    Hmr2300Binary, ///< Honeywell HMR2300 binary: 7-byte frames, big-endian int16 ×3, then 0x0D
    Mavlink,       ///< MAVLink v1/v2 (ArduPilot, PX4): SCALED_IMU/2/3, RAW_IMU or HIGHRES_IMU
};

namespace protocol {
/// "csv", "motioncal", "uni", "hmr2300-ascii", "hmr2300-binary", "mavlink".
QString name(Protocol p);
/// As a technician knows it: "MotionCal Raw: (Teensy, Adafruit)", "NXP Uni:", "HMR2300 ASCII",
/// "HMR2300 binary", "CSV / Arduino plotter" (name() is the key files and flags use).
QString displayName(Protocol p);
std::optional<Protocol> fromName(const QString& name);
std::vector<Protocol> all();
} // namespace protocol

/// One magnetometer reading as decoded: in the device's own numbers and in nT.
/// Time is not the decoder's business: whoever owns the clock stamps the sample.
struct DecodedSample
{
    Eigen::Vector3d raw = Eigen::Vector3d::Zero(); ///< as sent (counts, µT, …)
    Eigen::Vector3d nt = Eigen::Vector3d::Zero();  ///< the same in nT
};

/// Something a device said that is not a sample: a firmware's calibration echo or a reply.
struct DeviceEvent
{
    enum class Kind {
        Cal1,     ///< MotionCal/firmware "Cal1:" line: 10 values
        Cal2,     ///< "Cal2:" line: 9 values, the soft-iron matrix row-major
        Response, ///< a command reply, e.g. HMR2300 "OK", "ASCII_ON", "BINARY_ON", "Re-Enter"
        Mavlink,  ///< a MAVLink message that is not a sample (HEARTBEAT, PARAM_VALUE, …)
    };
    Kind kind = Kind::Response;
    std::vector<double> values;
    QString text; ///< the line as received, without its line ending (MAVLink: a summary)
    // Kind::Mavlink only: the frame's message id, sender and (zero-filled) payload.
    std::uint32_t messageId = 0;
    std::uint8_t systemId = 0, componentId = 0;
    QByteArray payload;
};

/// Why input was thrown away, and how often: "not a number", "line too long", "bad frame", …
struct RejectCounts
{
    std::map<QString, long long> byReason;
    long long bytes = 0; ///< bytes that went into rejected input

    void add(const QString& reason, long long rejectedBytes);
    long long total() const;
    QString summary() const; ///< "12 rejected: 10 not a number, 2 line too long"
};

/// Decoder settings for the generic text format.
struct TextFormat
{
    /// Columns holding x, y, z (0-based, after any "label:" is stripped); by default the first
    /// three numeric columns, or columns named x/y/z, mx/my/mz, bx/by/bz in a header line.
    std::optional<std::array<int, 3>> columns;
    double ntPerUnit = 1.0; ///< per-axis unit scale of the text values (same for all three)
};

/// Which of a MAVLink vehicle's magnetometer messages is the sample stream.
struct MavlinkSource
{
    /// 26 SCALED_IMU (compass 1), 116 SCALED_IMU2 (compass 2), 129 SCALED_IMU3 (compass 3),
    /// 27 RAW_IMU or 105 HIGHRES_IMU.
    std::uint32_t messageId = 26;
    /// Only this vehicle's frames (0: the first vehicle heard that sends the message).
    std::uint8_t systemId = 0;
    /// RAW_IMU only: nT per unit of its magnetometer numbers (the sensor's own units; ArduPilot
    /// sends mgauss, 100 nT).
    double rawImuNtPerUnit = 100.0;
    /// Hold samples back until the autopilot's own correction is known (MavlinkDecoder::
    /// setCorrection / release): a ground station that reads the vehicle's parameters first.
    bool holdUntilCorrected = false;
};

/// Turns bytes into samples. Pure: no I/O, no clock, no Qt event loop. It accepts the stream cut
/// at any byte (state carries over between feed() calls), survives anything (random bytes, huge
/// lines, NaN, overflow), counts what it rejects and why, and never stops decoding good data that
/// follows bad.
class Decoder
{
public:
    virtual ~Decoder() = default;
    virtual Protocol protocol() const = 0;
    /// Decodes what it can of `bytes`; appends to `samples` and `events`.
    virtual void feed(QByteArrayView bytes, std::vector<DecodedSample>& samples,
                      std::vector<DeviceEvent>& events) = 0;
    const RejectCounts& rejects() const { return m_rejects; }

protected:
    RejectCounts m_rejects;
};

/// A decoder for a protocol; the text options matter only for Protocol::Csv, the source only
/// for Protocol::Mavlink.
std::unique_ptr<Decoder> makeDecoder(Protocol protocol, const TextFormat& text = {},
                                     const MavlinkSource& mavlink = {});

/// What the first bytes of a stream look like.
struct Detection
{
    Protocol protocol = Protocol::Csv;
    double confidence = 0.0; ///< 0 … 1; below about 0.5 treat as unknown
    QString reason;          ///< e.g. "14 of 15 lines are Raw: lines"
};

/// Guesses the format from the first bytes received (a few hundred bytes suffice).
Detection detectProtocol(QByteArrayView firstBytes);

/// The device side: how a firmware of each protocol writes one sample. raw is in the protocol's
/// own numbers (counts for Raw: and HMR2300, µT for Uni:, the text's units for CSV), and is
/// rounded or truncated the way the real firmware does.
QByteArray encodeSample(Protocol protocol, const Eigen::Vector3d& raw);
/// The number of nT that one unit of a protocol's raw numbers stands for (Csv: 1).
double ntPerUnit(Protocol protocol);
/// The raw numbers a protocol would send for a field in nT (before the firmware's rounding).
Eigen::Vector3d rawFromNt(Protocol protocol, const Eigen::Vector3d& nt);

} // namespace magbench
