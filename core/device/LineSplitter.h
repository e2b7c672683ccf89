#pragma once

#include "Protocol.h"

#include <QByteArrayView>

#include <string>

namespace magbench {

/// Cuts a byte stream into lines for the text protocols. A line ends at CR or at LF, and a CR LF
/// pair is one end, even when the two bytes arrive in different chunks. A line longer than the
/// maximum is reported once as too long and skipped up to its end; it is never held whole.
class LineSplitter
{
public:
    /// What next() found.
    enum class Result {
        Line,    ///< a complete line (without its end) is in `line`
        TooLong, ///< a line passed the maximum; it is skipped up to its end
        End,     ///< the chunk is used up; the unfinished line, if any, is kept for the next one
    };

    /// `maxLength` is the longest line accepted, line end not counted.
    explicit LineSplitter(qsizetype maxLength = 1024);

    /// Starts on a new chunk. The bytes must stay alive until next() has returned End.
    void setInput(QByteArrayView bytes);
    /// The next line of the chunk. `line` stays valid until the next call.
    Result next(QByteArrayView& line);
    /// Bytes of too-long lines skipped since the last call (the rejected bytes of those lines).
    qsizetype takeSkippedBytes();

    /// Splits a chunk and hands every complete line to `onLine`; too-long lines are counted in
    /// `rejects` as "line too long". The loop every line-based decoder runs.
    template <typename OnLine>
    void forEachLine(QByteArrayView bytes, RejectCounts& rejects, OnLine&& onLine)
    {
        setInput(bytes);
        QByteArrayView line;
        for (;;) {
            const Result r = next(line);
            if (r == Result::End)
                break;
            if (r == Result::TooLong)
                rejects.add(QStringLiteral(QT_TRANSLATE_NOOP("rejects", "line too long")),
                            takeSkippedBytes());
            else
                onLine(line);
        }
        rejects.bytes += takeSkippedBytes();
    }

    /// Bytes of an unfinished line held for the next chunk (never more than the maximum).
    qsizetype pendingBytes() const { return static_cast<qsizetype>(m_partial.size()); }
    /// The longest line accepted.
    qsizetype maxLength() const { return m_maxLength; }

    /// True if every byte is printable ASCII, a tab, or part of a well-formed UTF-8 sequence:
    /// the test for "a line of text" as opposed to line noise.
    static bool isPrintable(QByteArrayView text);

private:
    qsizetype m_maxLength;
    QByteArrayView m_input;
    qsizetype m_pos = 0;
    std::string m_partial;     // a line begun in an earlier chunk; std::string keeps its capacity
    bool m_partialOut = false; // m_partial was handed out as a line and is cleared on the next call
    bool m_skipping = false;   // inside a too-long line, looking for its end
    bool m_afterCr = false;    // the last byte was a CR: an LF right after it ends nothing
    qsizetype m_skipped = 0;
};

} // namespace magbench
