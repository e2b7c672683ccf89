#pragma once

#include "device/LineSplitter.h"
#include "device/Protocol.h"

#include <vector>

namespace magbench {

/// Decodes the MotionCal family of text lines: "Raw:" (Protocol::MotionCal, nine int16, the
/// magnetometer in 0.1 µT) or "Uni:" (Protocol::Uni, nine floats, the magnetometer in µT), plus
/// the firmware's "Cal1:"/"Cal2:" echo lines as events in both. Adafruit sketches print a Raw:
/// and a Uni: line per reading, so each decoder takes its own kind and passes over the other.
///
/// Line ends: MotionCal commits on CR and ignores LF, which would drop every line of a sketch
/// that ends with LF alone. Here CR, LF and CR LF each end a line, and an LF-only stream decodes
/// exactly like a CR LF one, with nothing counted as rejected.
class MotionCalDecoder : public Decoder
{
public:
    /// `protocol` is Protocol::MotionCal or Protocol::Uni.
    explicit MotionCalDecoder(Protocol protocol = Protocol::MotionCal);

    Protocol protocol() const override { return m_protocol; }
    void feed(QByteArrayView bytes, std::vector<DecodedSample>& samples,
              std::vector<DeviceEvent>& events) override;

private:
    enum class Keyword { None, Raw, Uni, Cal1, Cal2 };

    void decodeLine(QByteArrayView line, std::vector<DecodedSample>& samples,
                    std::vector<DeviceEvent>& events);
    /// The nine Raw: integers exactly as MotionCal's parser wants them; a reason if not.
    const char* parseRaw(QByteArrayView payload, int (&values)[9]) const;
    /// `count` comma-separated decimal numbers; a reason if not.
    QString parseFloats(QByteArrayView payload, int count, std::vector<double>& values) const;

    Protocol m_protocol;
    LineSplitter m_lines;
    std::vector<double> m_values; // reused for every line
};

} // namespace magbench
