#include "device/LineSplitter.h"

#include <algorithm>
#include <utility>

namespace magbench {

namespace {

const char* findLineEnd(const char* p, const char* end)
{
    for (; p != end; ++p) {
        if (*p == '\r' || *p == '\n')
            return p;
    }
    return nullptr;
}

} // namespace

LineSplitter::LineSplitter(qsizetype maxLength) : m_maxLength(std::max<qsizetype>(1, maxLength))
{
    m_partial.reserve(static_cast<std::size_t>(m_maxLength));
}

void LineSplitter::setInput(QByteArrayView bytes)
{
    m_input = bytes;
    m_pos = 0;
}

LineSplitter::Result LineSplitter::next(QByteArrayView& line)
{
    if (m_partialOut) {
        m_partial.clear();
        m_partialOut = false;
    }
    const char* data = m_input.data();
    const char* end = data + m_input.size();
    while (m_pos < m_input.size()) {
        const char* start = data + m_pos;
        if (m_afterCr) {
            m_afterCr = false;
            if (*start == '\n') {
                ++m_pos;
                continue;
            }
        }
        const char* eol = findLineEnd(start, end);
        if (m_skipping) {
            if (!eol) {
                m_skipped += end - start;
                m_pos = m_input.size();
                return Result::End;
            }
            m_skipped += eol - start;
            m_skipping = false;
            m_afterCr = *eol == '\r';
            m_pos = eol - data + 1;
            continue;
        }
        const qsizetype have = static_cast<qsizetype>(m_partial.size());
        if (!eol) {
            const qsizetype n = end - start;
            m_pos = m_input.size();
            if (have + n > m_maxLength) {
                // The line's end is not even in sight: drop what is held and skip the rest.
                m_skipped += have + n;
                m_partial.clear();
                m_skipping = true;
                return Result::TooLong;
            }
            m_partial.append(start, static_cast<std::size_t>(n));
            return Result::End;
        }
        const qsizetype n = eol - start;
        m_afterCr = *eol == '\r';
        m_pos = eol - data + 1;
        if (have + n > m_maxLength) {
            m_skipped += have + n;
            m_partial.clear();
            return Result::TooLong;
        }
        if (have == 0) {
            line = QByteArrayView(start, n); // the common case: no copy
            return Result::Line;
        }
        m_partial.append(start, static_cast<std::size_t>(n));
        m_partialOut = true;
        line = QByteArrayView(m_partial.data(), static_cast<qsizetype>(m_partial.size()));
        return Result::Line;
    }
    return Result::End;
}

qsizetype LineSplitter::takeSkippedBytes()
{
    return std::exchange(m_skipped, 0);
}

bool LineSplitter::isPrintable(QByteArrayView text)
{
    const auto* p = reinterpret_cast<const unsigned char*>(text.data());
    const auto* end = p + text.size();
    while (p != end) {
        const unsigned char c = *p;
        if (c < 0x80) {
            if ((c < 0x20 && c != '\t') || c == 0x7f)
                return false;
            ++p;
            continue;
        }
        // Firmware may print a "°" or "µ": accept well-formed UTF-8, which line noise rarely is.
        int follow = 0;
        if (c >= 0xc2 && c <= 0xdf)
            follow = 1;
        else if (c >= 0xe0 && c <= 0xef)
            follow = 2;
        else if (c >= 0xf0 && c <= 0xf4)
            follow = 3;
        else
            return false;
        if (end - p <= follow)
            return false;
        for (int i = 1; i <= follow; ++i) {
            if ((p[i] & 0xc0) != 0x80)
                return false;
        }
        p += follow + 1;
    }
    return true;
}

} // namespace magbench
