#include "device/TextDecoder.h"

#include "io/AxisNames.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace magbench {

namespace {

constexpr qsizetype kMaxLine = 1024;

bool isBlank(char c)
{
    return c == ' ' || c == '\t';
}

bool isSeparator(char c)
{
    return c == ',' || c == ';' || c == ' ' || c == '\t';
}

} // namespace

TextDecoder::TextDecoder(const TextFormat& format) : m_format(format), m_lines(kMaxLine)
{
    m_fields.reserve(64);
}

void TextDecoder::feed(QByteArrayView bytes, std::vector<DecodedSample>& samples,
                       std::vector<DeviceEvent>& /*events*/)
{
    m_lines.forEachLine(bytes, m_rejects, [&](QByteArrayView line) { decodeLine(line, samples); });
}

TextDecoder::NumberStatus TextDecoder::parseNumber(QByteArrayView field, double& value)
{
    const char* b = field.data();
    const char* e = b + field.size();
    bool plus = false;
    if (b != e && *b == '+') {
        ++b; // from_chars refuses a plus sign, which printf("%+f") and some loggers write
        plus = true;
    }
    if (b == e || (plus && (*b == '+' || *b == '-')))
        return NumberStatus::NotANumber;
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec == std::errc::invalid_argument || ptr != e)
        return NumberStatus::NotANumber;
    if (ec == std::errc::result_out_of_range) {
        // Out of range with a negative exponent is an underflow: a zero for any sensor.
        const char* x = std::find_if(b, e, [](char c) { return c == 'e' || c == 'E'; });
        if (x + 1 < e && x[1] == '-') {
            value = *b == '-' ? -0.0 : 0.0;
            return NumberStatus::Ok;
        }
        return NumberStatus::OutOfRange;
    }
    if (!std::isfinite(v))
        return NumberStatus::NotFinite;
    value = v;
    return NumberStatus::Ok;
}

QString TextDecoder::reason(NumberStatus status)
{
    switch (status) {
    case NumberStatus::NotFinite:
        return QStringLiteral(QT_TRANSLATE_NOOP("rejects", "not finite"));
    case NumberStatus::OutOfRange:
        return QStringLiteral(QT_TRANSLATE_NOOP("rejects", "out of range"));
    default:
        return QStringLiteral(QT_TRANSLATE_NOOP("rejects", "not a number"));
    }
}

void TextDecoder::split(QByteArrayView line)
{
    m_fields.clear();
    m_labelled = false;
    const char* p = line.data();
    const char* e = p + line.size();
    bool waitingForValue = false; // "mx: 12.3": the label's value is the next field
    while (p != e) {
        const char* start = p;
        while (p != e && !isSeparator(*p))
            ++p;
        const QByteArrayView token(start, p - start);
        while (p != e && isBlank(*p))
            ++p;
        if (p != e && (*p == ',' || *p == ';')) {
            ++p; // one comma is one separator: "1,,3" has an empty second field
            while (p != e && isBlank(*p))
                ++p;
        }
        const qsizetype colon = token.indexOf(':');
        if (colon > 0) {
            m_fields.push_back({token.first(colon), token.sliced(colon + 1)});
            m_labelled = true;
            waitingForValue = colon + 1 == token.size();
            if (waitingForValue)
                m_fields.back().value = QByteArrayView(token.data() + token.size(), 0);
            continue;
        }
        if (waitingForValue && !m_fields.empty()) {
            m_fields.back().value = token;
            waitingForValue = false;
            continue;
        }
        m_fields.push_back({{}, token});
    }
}

bool TextDecoder::hasNumber() const
{
    double v = 0.0;
    for (const Field& f : m_fields) {
        if (parseNumber(f.value, v) != NumberStatus::NotANumber)
            return true;
    }
    return false;
}

void TextDecoder::takeHeader()
{
    m_names.clear();
    for (const Field& f : m_fields)
        m_names.push_back(f.value);
    // A line of words without axis names ("Calibrating…") keeps the columns chosen so far.
    if (const auto c = axisnames::columns(m_names)) {
        m_headerColumns = c;
        m_firstColumns.reset();
    }
}

TextDecoder::Pick TextDecoder::pick(const std::array<int, 3>& columns, DecodedSample& sample) const
{
    for (int a = 0; a < 3; ++a) {
        const int c = columns[a];
        if (c < 0 || c >= static_cast<int>(m_fields.size()))
            return Pick::TooFew;
        const NumberStatus s = parseNumber(m_fields[c].value, sample.raw[a]);
        if (s != NumberStatus::Ok)
            return static_cast<Pick>(s);
    }
    sample.nt = sample.raw * m_format.ntPerUnit;
    return sample.nt.allFinite() ? Pick::Ok : Pick::OutOfRange;
}

void TextDecoder::reject(Pick why, qsizetype lineBytes)
{
    m_rejects.add(why == Pick::TooFew
                      ? QStringLiteral(QT_TRANSLATE_NOOP("rejects", "wrong value count"))
                      : reason(static_cast<NumberStatus>(why)),
                  lineBytes);
}

void TextDecoder::decodeLine(QByteArrayView line, std::vector<DecodedSample>& samples)
{
    const qsizetype lineBytes = line.size();
    while (!line.isEmpty() && isBlank(line.front()))
        line = line.sliced(1);
    while (!line.isEmpty() && isBlank(line.back()))
        line.chop(1);
    if (line.isEmpty() || line.front() == '#')
        return;
    if (!LineSplitter::isPrintable(line)) {
        m_rejects.add(QStringLiteral(QT_TRANSLATE_NOOP("rejects", "not text")), lineBytes);
        return;
    }
    split(line);
    if (m_fields.empty())
        return;

    std::optional<std::array<int, 3>> columns = m_format.columns;
    if (!columns && m_labelled) {
        m_names.clear();
        for (const Field& f : m_fields)
            m_names.push_back(f.label);
        columns = axisnames::columns(m_names);
    }
    if (!columns && !m_labelled)
        columns = m_headerColumns ? m_headerColumns : m_firstColumns;

    DecodedSample sample;
    if (columns) {
        const Pick got = pick(*columns, sample);
        if (got == Pick::Ok) {
            samples.push_back(sample);
            return;
        }
        // A line without any number is a (new) header or a message, never a bad sample.
        if (got != Pick::NotFinite && got != Pick::OutOfRange && !hasNumber()) {
            if (!m_labelled)
                takeHeader();
            return;
        }
        reject(got, lineBytes);
        return;
    }

    std::array<int, 3> first{-1, -1, -1};
    int found = 0;
    double v = 0.0;
    for (int i = 0; i < static_cast<int>(m_fields.size()) && found < 3; ++i) {
        if (parseNumber(m_fields[i].value, v) != NumberStatus::NotANumber)
            first[found++] = i;
    }
    if (found == 0) {
        if (!m_labelled)
            takeHeader();
        return;
    }
    const Pick got = found < 3 ? Pick::TooFew : pick(first, sample);
    if (got != Pick::Ok) {
        reject(got, lineBytes);
        return;
    }
    samples.push_back(sample);
    if (!m_labelled)
        m_firstColumns = first;
}

} // namespace magbench
