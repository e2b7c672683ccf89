#pragma once

#include "device/LineSplitter.h"
#include "device/Protocol.h"

#include <array>
#include <optional>
#include <vector>

namespace magbench {

/// Decodes generic text (Protocol::Csv): comma, semicolon, space or tab separated numbers, and
/// Arduino-plotter "label:value" pairs. x, y, z come from, in this order: TextFormat::columns;
/// the labels of the line (mx:, my:, mz: or x/y/z, bx/by/bz, magx/…); the names of the last
/// header line that named all three; else the first three numeric fields of the first data line,
/// which then hold for the lines after it.
class TextDecoder : public Decoder
{
public:
    /// How a text field failed to be a usable number.
    enum class NumberStatus { Ok, NotANumber, NotFinite, OutOfRange };

    explicit TextDecoder(const TextFormat& format = {});

    Protocol protocol() const override { return Protocol::Csv; }
    void feed(QByteArrayView bytes, std::vector<DecodedSample>& samples,
              std::vector<DeviceEvent>& events) override;

    /// Parses a whole field as a decimal number, locale-independently ("+", exponents allowed;
    /// NaN, infinities and overflow are refused; an underflow is a zero).
    static NumberStatus parseNumber(QByteArrayView field, double& value);
    /// The reject reason for a failed number: "not a number", "not finite" or "out of range".
    static QString reason(NumberStatus status);

private:
    struct Field
    {
        QByteArrayView label; // empty when the field has none
        QByteArrayView value;
    };

    void decodeLine(QByteArrayView line, std::vector<DecodedSample>& samples);
    void split(QByteArrayView line);
    bool hasNumber() const;
    void takeHeader();
    // NumberStatus, plus "the line has too few fields".
    enum class Pick { Ok, NotANumber, NotFinite, OutOfRange, TooFew };
    Pick pick(const std::array<int, 3>& columns, DecodedSample& sample) const;
    void reject(Pick why, qsizetype lineBytes);

    TextFormat m_format;
    LineSplitter m_lines;
    std::vector<Field> m_fields; // reused for every line: no allocation per line
    std::vector<QByteArrayView> m_names;
    bool m_labelled = false;
    std::optional<std::array<int, 3>> m_headerColumns;
    std::optional<std::array<int, 3>> m_firstColumns;
};

} // namespace magbench
