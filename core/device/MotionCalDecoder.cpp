#include "device/MotionCalDecoder.h"

#include "device/TextDecoder.h"

#include <cstring>

namespace magbench {

namespace {

constexpr qsizetype kMaxLine = 1024;
constexpr double kNtPerRawCount = 100.0; // 0.1 µT per count (FXOS8700, MotionCal's UT_PER_COUNT)
constexpr double kNtPerMicrotesla = 1000.0;

/// Which keyword, if any, ends with the colon at `colon`; and where it starts.
bool keywordBefore(QByteArrayView line, qsizetype colon, qsizetype& start, int& kind)
{
    auto is = [&](const char* word) {
        const auto n = static_cast<qsizetype>(std::strlen(word));
        if (colon < n || std::memcmp(line.data() + colon - n, word, n) != 0)
            return false;
        start = colon - n;
        return true;
    };
    if (is("Raw"))
        kind = 1;
    else if (is("Uni"))
        kind = 2;
    else if (is("Cal1"))
        kind = 3;
    else if (is("Cal2"))
        kind = 4;
    else
        return false;
    return true;
}

} // namespace

MotionCalDecoder::MotionCalDecoder(Protocol protocol)
    : m_protocol(protocol == Protocol::Uni ? Protocol::Uni : Protocol::MotionCal), m_lines(kMaxLine)
{
    m_values.reserve(16);
}

void MotionCalDecoder::feed(QByteArrayView bytes, std::vector<DecodedSample>& samples,
                            std::vector<DeviceEvent>& events)
{
    m_lines.forEachLine(bytes, m_rejects,
                        [&](QByteArrayView line) { decodeLine(line, samples, events); });
}

void MotionCalDecoder::decodeLine(QByteArrayView line, std::vector<DecodedSample>& samples,
                                  std::vector<DeviceEvent>& events)
{
    if (line.isEmpty())
        return;
    // The keyword normally opens the line; line noise without a line end can sit in front of
    // it, and MotionCal, which skips any byte until it sees a keyword, still reads the line.
    qsizetype start = -1;
    int kind = 0;
    for (qsizetype colon = line.indexOf(':'); colon >= 0; colon = line.indexOf(':', colon + 1)) {
        if (keywordBefore(line, colon, start, kind))
            break;
    }
    if (start < 0) {
        // Messages such as "Wrote calibration" are harmless; noise is not.
        if (!LineSplitter::isPrintable(line))
            m_rejects.add(QStringLiteral(QT_TRANSLATE_NOOP("rejects", "not text")), line.size());
        return;
    }
    if (start > 0 && !LineSplitter::isPrintable(line.first(start)))
        m_rejects.add(QStringLiteral(QT_TRANSLATE_NOOP("rejects", "not text")), start);
    const QByteArrayView word = line.sliced(start);
    const QByteArrayView payload = word.sliced(word.indexOf(':') + 1);

    if (kind == 1 || kind == 2) {
        const bool mine = (kind == 1) == (m_protocol == Protocol::MotionCal);
        if (!mine)
            return;
        DecodedSample s;
        if (kind == 1) {
            int v[9];
            if (const char* why = parseRaw(payload, v)) {
                m_rejects.add(QString::fromLatin1(why), word.size());
                return;
            }
            s.raw = Eigen::Vector3d(v[6], v[7], v[8]);
            s.nt = s.raw * kNtPerRawCount;
        } else {
            const QString why = parseFloats(payload, 9, m_values);
            if (!why.isEmpty()) {
                m_rejects.add(why, word.size());
                return;
            }
            s.raw = Eigen::Vector3d(m_values[6], m_values[7], m_values[8]);
            s.nt = s.raw * kNtPerMicrotesla;
        }
        samples.push_back(s);
        return;
    }

    const int count = kind == 3 ? 10 : 9;
    const QString why = parseFloats(payload, count, m_values);
    if (!why.isEmpty()) {
        m_rejects.add(why, word.size());
        return;
    }
    DeviceEvent e;
    e.kind = kind == 3 ? DeviceEvent::Kind::Cal1 : DeviceEvent::Kind::Cal2;
    e.values = m_values;
    e.text = QString::fromLatin1(word);
    events.push_back(std::move(e));
}

const char* MotionCalDecoder::parseRaw(QByteArrayView payload, int (&values)[9]) const
{
    // MotionCal allows only '-', digits and ',' between "Raw:" and the line end, and exactly
    // eight commas. It would truncate a value beyond int16; that is a corrupted line, so it is
    // refused. The first problem from the left names the reason.
    const char* p = payload.data();
    const char* e = p + payload.size();
    int n = 0;
    for (;;) {
        const bool negative = p != e && *p == '-';
        if (negative)
            ++p;
        const char* digits = p;
        long v = 0;
        while (p != e && *p >= '0' && *p <= '9') {
            if (v <= 1'000'000)
                v = v * 10 + (*p - '0');
            ++p;
        }
        if (p == digits)
            return (p == e || *p == ',' || *p == '-')
                       ? QT_TRANSLATE_NOOP("rejects", "not a number")
                       : QT_TRANSLATE_NOOP("rejects", "bad character");
        if (negative)
            v = -v;
        if (v < -32768 || v > 32767)
            return QT_TRANSLATE_NOOP("rejects", "out of range");
        values[n++] = static_cast<int>(v);
        if (p == e)
            break;
        if (*p != ',')
            return *p == '-' ? QT_TRANSLATE_NOOP("rejects", "not a number")
                             : QT_TRANSLATE_NOOP("rejects", "bad character");
        ++p;
        if (n == 9)
            return QT_TRANSLATE_NOOP("rejects", "wrong value count");
    }
    return n == 9 ? nullptr : QT_TRANSLATE_NOOP("rejects", "wrong value count");
}

QString MotionCalDecoder::parseFloats(QByteArrayView payload, int count,
                                      std::vector<double>& values) const
{
    values.clear();
    qsizetype from = 0;
    for (;;) {
        qsizetype comma = payload.indexOf(',', from);
        QByteArrayView field = payload.sliced(from, (comma < 0 ? payload.size() : comma) - from);
        while (!field.isEmpty() && (field.front() == ' ' || field.front() == '\t'))
            field = field.sliced(1);
        while (!field.isEmpty() && (field.back() == ' ' || field.back() == '\t'))
            field.chop(1);
        if (static_cast<int>(values.size()) == count)
            return QStringLiteral(QT_TRANSLATE_NOOP("rejects", "wrong value count"));
        double v = 0.0;
        const auto status = TextDecoder::parseNumber(field, v);
        if (status != TextDecoder::NumberStatus::Ok)
            return TextDecoder::reason(status);
        values.push_back(v);
        if (comma < 0)
            break;
        from = comma + 1;
    }
    return static_cast<int>(values.size()) == count
               ? QString()
               : QStringLiteral(QT_TRANSLATE_NOOP("rejects", "wrong value count"));
}

} // namespace magbench
