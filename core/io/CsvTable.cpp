#include "CsvTable.h"

#include "AxisNames.h"
#include "OutputGuard.h"
#include "SafeText.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QStringDecoder>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <future>
#include <new>
#include <utility>

namespace magbench {

int CsvTable::column(const QString& name) const
{
    return static_cast<int>(header.indexOf(name.toLower()));
}

namespace csv {
namespace {

using axisnames::unquoted;

bool setError(QString* error, const QString& message)
{
    if (error)
        *error = message;
    return false;
}

bool isBlank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

bool isSeparator(char c)
{
    return c == ',' || c == ';' || c == '\t';
}

QByteArrayView trimmed(QByteArrayView s)
{
    qsizetype b = 0, e = s.size();
    while (b < e && isBlank(s[b]))
        ++b;
    while (e > b && isBlank(s[e - 1]))
        --e;
    return s.sliced(b, e - b);
}

/// A field as it may be shown in a message: at most 40 bytes, read as UTF-8, control characters
/// as \xNN, so that nothing a file holds can move a terminal's cursor.
QString excerpt(QByteArrayView field)
{
    QString out;
    for (const QChar c : QString::fromUtf8(field.first(std::min<qsizetype>(field.size(), 40)))) {
        if (safetext::isControl(c))
            out += QStringLiteral("\\x%1").arg(c.unicode(), 2, 16, QLatin1Char('0'));
        else
            out += c;
    }
    return out;
}

/// The first control byte of a line (a tab is none), or -1.
qsizetype firstControl(QByteArrayView line)
{
    for (qsizetype i = 0; i < line.size(); ++i) {
        if (line[i] != '\t' && safetext::isControlByte(static_cast<unsigned char>(line[i])))
            return i;
    }
    return -1;
}

enum class Number { Ok, NotANumber, NotFinite };

/// The whole field as one number, as strtod would read it (a leading '+' allowed).
Number toNumber(QByteArrayView field, double* v)
{
    if (!field.isEmpty() && field.front() == '"')
        field = axisnames::unquoted(field); // "1.5", as spreadsheets may write it
    const char* first = field.data();
    const char* last = first + field.size();
    if (first != last && *first == '+' && last - first > 1 && first[1] != '-')
        ++first;
    if (first == last)
        return Number::NotANumber;
    const auto r = std::from_chars(first, last, *v);
    if (r.ptr != last)
        return Number::NotANumber;
    if (r.ec == std::errc::result_out_of_range || !std::isfinite(*v))
        return Number::NotFinite;
    return r.ec == std::errc() ? Number::Ok : Number::NotANumber;
}

/// The fields of one trimmed line: split at each comma, semicolon or tab when it has any, else
/// at runs of spaces; each field trimmed.
void splitFields(QByteArrayView line, std::vector<QByteArrayView>& fields)
{
    fields.clear();
    bool delimited = false;
    for (const char c : line) {
        if (isSeparator(c)) {
            delimited = true;
            break;
        }
    }
    qsizetype start = 0;
    if (delimited) {
        for (qsizetype i = 0; i <= line.size(); ++i) {
            if (i == line.size() || isSeparator(line[i])) {
                fields.push_back(trimmed(line.sliced(start, i - start)));
                start = i + 1;
            }
        }
        return;
    }
    for (qsizetype i = 0; i < line.size();) {
        while (i < line.size() && isBlank(line[i]))
            ++i;
        const qsizetype b = i;
        while (i < line.size() && !isBlank(line[i]))
            ++i;
        if (i > b)
            fields.push_back(line.sliced(b, i - b));
    }
}

/// The message for a line without an end in sight.
QString tooLong(const QString& source, int line)
{
    return QCoreApplication::translate(
               "csv", "%1, line %2: longer than %3 MiB without a line end: this is not a "
                      "recording")
        .arg(source)
        .arg(line)
        .arg(kMaxLineBytes >> 20);
}

/// The lines of text[from, to) (ending with '\n'), the first of them line `firstLine` of the
/// file, appended to `table`; a header is taken from the first content line only when
/// `headerAllowed`. Empty on success, else the message; *lastLine is the number of the last line.
QString parseLines(QByteArrayView text, qsizetype from, qsizetype to, int firstLine,
                   bool headerAllowed, const QString& source, CsvTable& table, int* lastLine)
{
    std::vector<QByteArrayView> fields;
    bool first = headerAllowed;
    int ln = firstLine - 1;
    for (qsizetype pos = from; pos < to;) {
        const void* nl = std::memchr(text.data() + pos, '\n', static_cast<std::size_t>(to - pos));
        const qsizetype end = nl ? static_cast<const char*>(nl) - text.data() : to;
        const QByteArrayView line = trimmed(text.sliced(pos, end - pos));
        ++ln;
        if (end - pos > kMaxLineBytes) {
            *lastLine = ln;
            return tooLong(source, ln);
        }
        pos = end + 1;
        if (line.isEmpty() || line[0] == '#')
            continue;
        splitFields(line, fields);
        const std::size_t rowStart = table.values.size();
        int bad = -1;
        Number why = Number::Ok;
        for (int c = 0; c < static_cast<int>(fields.size()); ++c) {
            double v = 0.0;
            why = toNumber(fields[static_cast<std::size_t>(c)], &v);
            if (why != Number::Ok) {
                bad = c;
                break;
            }
            table.values.push_back(v);
        }
        // Composed only for a message: a translation per line would cost more than the parse.
        auto where = [&] {
            return QCoreApplication::translate("csv", "%1, line %2").arg(source).arg(ln);
        };
        if (bad >= 0 && first && why == Number::NotANumber) {
            // A first line that is not numbers is the header, when it is text.
            table.values.resize(rowStart);
            if (const qsizetype c = firstControl(line); c >= 0) {
                *lastLine = ln;
                return QCoreApplication::translate(
                           "csv", "%1: not text (the byte \\x%2 at column %3): this is not a "
                                  "recording")
                    .arg(where())
                    .arg(static_cast<unsigned char>(line[c]), 2, 16, QLatin1Char('0'))
                    .arg(c + 1);
            }
            for (const auto f : fields)
                table.header << QString::fromUtf8(unquoted(f)).toLower();
            table.width = static_cast<int>(fields.size());
            first = false;
            continue;
        }
        first = false;
        if (bad >= 0) {
            *lastLine = ln;
            const QString field = excerpt(fields[static_cast<std::size_t>(bad)]);
            return why == Number::NotFinite
                       ? QCoreApplication::translate("csv",
                                                     "%1, column %2: %3 is not a usable value")
                             .arg(where())
                             .arg(bad + 1)
                             .arg(field)
                       : QCoreApplication::translate("csv", "%1, column %2: \"%3\" is not a number")
                             .arg(where())
                             .arg(bad + 1)
                             .arg(field);
        }
        const int count = static_cast<int>(fields.size());
        if (table.width == 0)
            table.width = count;
        if (count != table.width) {
            *lastLine = ln;
            return QCoreApplication::translate("csv", "%1: %2 values where %3 columns are expected")
                .arg(where())
                .arg(count)
                .arg(table.width);
        }
        table.lineOfRow.push_back(ln);
    }
    *lastLine = ln;
    return {};
}

/// Room for `more` values beyond those held, growing geometrically (never by exact steps, which
/// would copy the table at every block).
void makeRoom(std::vector<double>& v, std::size_t more)
{
    if (v.capacity() - v.size() < more)
        v.reserve(std::max(v.size() + more, 2 * v.capacity()));
}

/// Line ends in text: '\n', and a '\r' that no '\n' follows.
int countLineEnds(QByteArrayView text)
{
    int n = 0;
    for (qsizetype i = 0; i < text.size(); ++i)
        n += text[i] == '\n' || (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'));
    return n;
}

} // namespace

Reader::Reader(QString source, qsizetype splitAbove)
    : m_source(std::move(source)), m_splitAbove(splitAbove)
{
}

Reader::~Reader() = default;

void Reader::outOfMemory()
{
    m_table = CsvTable{};
    m_buf = QByteArray();
    m_problem =
        QCoreApplication::translate("csv", "%1: too large to hold in memory (after line %2)")
            .arg(m_source)
            .arg(m_line);
}

bool Reader::feed(QByteArrayView bytes)
{
    if (!m_problem.isEmpty())
        return false;
    try {
        if (!m_decided) {
            m_head.append(bytes);
            const qsizetype mark = decideEncoding(m_head, false);
            if (mark < 0)
                return true;
            const QByteArray head = std::exchange(m_head, QByteArray());
            take(QByteArrayView(head).sliced(mark), false);
        } else {
            take(bytes, false);
        }
    } catch (const std::bad_alloc&) {
        outOfMemory();
    }
    return m_problem.isEmpty();
}

bool Reader::feedInPlace(char* data, qsizetype size)
{
    if (!m_decided && m_head.isEmpty() && size >= 4 && m_problem.isEmpty()) {
        // The encoding from the first bytes where they lie; its mark is skipped.
        const qsizetype mark = decideEncoding(QByteArrayView(data, size), false);
        data += mark;
        size -= mark;
    }
    if (!m_decided || m_utf16 || !m_problem.isEmpty())
        return feed(QByteArrayView(data, size));
    try {
        take(QByteArrayView(data, size), false, data);
    } catch (const std::bad_alloc&) {
        outOfMemory();
    }
    return m_problem.isEmpty();
}

std::optional<CsvTable> Reader::finish(QString* error)
{
    try {
        if (m_problem.isEmpty() && !m_decided) {
            const qsizetype mark = decideEncoding(m_head, true);
            const QByteArray head = std::exchange(m_head, QByteArray());
            take(QByteArrayView(head).sliced(mark), true);
        } else if (m_problem.isEmpty()) {
            take({}, true);
        }
    } catch (const std::bad_alloc&) {
        outOfMemory();
    }
    if (m_problem.isEmpty() && m_table.rowCount() == 0)
        m_problem =
            m_table.header.isEmpty()
                ? QCoreApplication::translate("csv", "%1: no data rows").arg(m_source)
                : QCoreApplication::translate("csv", "%1: no data rows (only the header %2)")
                      .arg(m_source, m_table.header.join(','));
    if (!m_problem.isEmpty()) {
        setError(error, m_problem);
        return std::nullopt;
    }
    return std::move(m_table);
}

qsizetype Reader::decideEncoding(QByteArrayView h, bool final)
{
    if (h.size() < 4 && !final)
        return -1;
    m_decided = true;
    auto at = [&](qsizetype i) { return i < h.size() ? static_cast<unsigned char>(h[i]) : 1; };
    std::optional<QStringConverter::Encoding> utf16;
    qsizetype mark = 0;
    if (h.startsWith("\xef\xbb\xbf")) {
        mark = 3;
    } else if (h.startsWith("\xff\xfe")) {
        utf16 = QStringConverter::Utf16LE;
        mark = 2;
    } else if (h.startsWith("\xfe\xff")) {
        utf16 = QStringConverter::Utf16BE;
        mark = 2;
    } else if (h.size() >= 4 && at(0) != 0 && at(1) == 0 && at(2) != 0 && at(3) == 0) {
        utf16 = QStringConverter::Utf16LE; // "1\0,\0": UTF-16 without its mark
    } else if (h.size() >= 4 && at(0) == 0 && at(1) != 0 && at(2) == 0 && at(3) != 0) {
        utf16 = QStringConverter::Utf16BE;
    }
    if (utf16)
        m_utf16 = std::make_unique<QStringDecoder>(*utf16);
    return mark;
}

void Reader::take(QByteArrayView input, bool final, char* mutableText)
{
    if (mutableText && m_buf.isEmpty() && !input.isEmpty() &&
        !std::memchr(input.data(), 0, static_cast<std::size_t>(input.size()))) {
        // The complete lines are parsed in the caller's buffer; only the unfinished last one is
        // kept for the next piece (a '\r' last of all may be half a CR LF, so it waits too).
        qsizetype cut = 0;
        for (qsizetype i = input.size() - 1; i >= 0; --i) {
            const char c = input[i];
            if (c == '\n' || (c == '\r' && i + 1 < input.size())) {
                cut = i + 1;
                break;
            }
        }
        if (cut > 0) {
            parseBlock(mutableText, cut);
            if (!m_problem.isEmpty())
                return;
        }
        m_buf.append(input.sliced(cut));
        m_scanned = m_buf.size() - (m_buf.endsWith('\r') ? 1 : 0);
        if (m_buf.size() > kMaxLineBytes)
            m_problem = tooLong(m_source, m_line + 1);
        return;
    }
    QByteArray converted;
    QByteArrayView text = input;
    if (m_utf16) {
        // A surrogate pair cut between two pieces is converted whole, as in one pass.
        QString decoded = QString(m_utf16->decode(input));
        if (!m_highSurrogate.isNull())
            decoded.prepend(std::exchange(m_highSurrogate, QChar()));
        if (!final && !decoded.isEmpty() && decoded.back().isHighSurrogate()) {
            m_highSurrogate = decoded.back();
            decoded.chop(1);
        }
        converted = decoded.toUtf8();
        text = converted;
    }
    // A NUL is not text: the lines before it are read (their errors come first, as in one pass),
    // then reading stops at it.
    const void* nul = text.isEmpty()
                          ? nullptr
                          : std::memchr(text.data(), 0, static_cast<std::size_t>(text.size()));
    const qsizetype usable = nul ? static_cast<const char*>(nul) - text.data() : text.size();
    const qsizetype old = m_buf.size();
    m_buf.append(text.first(usable));
    final = final && !nul;
    // The last line end: a '\n', or a '\r' with something after it that is not a '\n' (a '\r'
    // last of all may be the first half of a CR LF).
    qsizetype cut = final ? m_buf.size() : 0;
    for (qsizetype i = m_buf.size() - 1; !final && i >= std::min(m_scanned, old); --i) {
        const char c = m_buf[i];
        if (c == '\n' || (c == '\r' && i + 1 < m_buf.size())) {
            cut = i + 1;
            break;
        }
    }
    if (cut > 0) {
        parseBlock(m_buf.data(), cut);
        if (!m_problem.isEmpty())
            return;
        m_buf.remove(0, cut);
    }
    m_scanned = m_buf.size() - (m_buf.endsWith('\r') ? 1 : 0);
    if (m_buf.size() > kMaxLineBytes) {
        m_problem = tooLong(m_source, m_line + 1);
    } else if (nul) {
        m_problem = QCoreApplication::translate(
                        "csv", "%1, line %2: a NUL byte: this is not a text file (binary "
                               "data, a disk image?)")
                        .arg(m_source)
                        .arg(m_line + 1 + countLineEnds(m_buf));
    }
}

void Reader::parseBlock(char* data, qsizetype size)
{
    // A lone CR ends a line as LF does (old Mac files, some loggers); CR LF stays as it is and
    // the CR is trimmed with the line's blanks.
    for (char* cr = static_cast<char*>(std::memchr(data, '\r', static_cast<std::size_t>(size)));
         cr;) {
        const qsizetype i = cr - data;
        if (i + 1 >= size || data[i + 1] != '\n')
            *cr = '\n';
        cr = i + 1 < size ? static_cast<char*>(
                                std::memchr(cr + 1, '\r', static_cast<std::size_t>(size - i - 1)))
                          : nullptr;
    }
    const QByteArrayView text(data, size);
    // A long block in two halves, split at a line end: the second knows its first line's number
    // and checks its rows against the width, known before either half starts (the first content
    // line's, header or row, when the block holds it), so that both judge rows as one pass would.
    const void* cut = text.size() > m_splitAbove
                          ? std::memchr(text.data() + text.size() / 2, '\n',
                                        static_cast<std::size_t>(text.size() - text.size() / 2))
                          : nullptr;
    int width = m_table.width;
    qsizetype firstContent = 0;
    std::vector<QByteArrayView> firstFields;
    for (qsizetype pos = 0; cut && pos < text.size() && width == 0;) {
        firstContent = pos;
        const void* nl =
            std::memchr(text.data() + pos, '\n', static_cast<std::size_t>(text.size() - pos));
        const qsizetype end = nl ? static_cast<const char*>(nl) - text.data() : text.size();
        const QByteArrayView line = trimmed(text.sliced(pos, end - pos));
        pos = end + 1;
        if (!line.isEmpty() && line[0] != '#') {
            splitFields(line, firstFields);
            width = static_cast<int>(firstFields.size());
        }
    }
    const bool headerAllowed = m_table.width == 0;
    const qsizetype mid = cut ? static_cast<const char*>(cut) - text.data() + 1 : 0;
    int last = m_line;
    if (cut && width > 0 && firstContent < mid) {
        const int secondLine =
            m_line + 1 + static_cast<int>(std::count(text.data(), text.data() + mid, '\n'));
        CsvTable second;
        second.width = width;
        second.values.reserve(static_cast<std::size_t>((text.size() - mid) / 8));
        int secondLast = 0;
        auto later = std::async(std::launch::async, [&] {
            return parseLines(text, mid, text.size(), secondLine, false, m_source, second,
                              &secondLast);
        });
        makeRoom(m_table.values, static_cast<std::size_t>(mid / 8));
        m_problem = parseLines(text, 0, mid, m_line + 1, headerAllowed, m_source, m_table, &last);
        const QString secondProblem = later.get();
        if (m_problem.isEmpty() && !secondProblem.isEmpty()) {
            m_problem = secondProblem;
        } else if (m_problem.isEmpty()) {
            m_table.values.insert(m_table.values.end(), second.values.begin(), second.values.end());
            m_table.lineOfRow.insert(m_table.lineOfRow.end(), second.lineOfRow.begin(),
                                     second.lineOfRow.end());
            last = secondLast;
        }
    } else {
        makeRoom(m_table.values, static_cast<std::size_t>(text.size() / 8)); // ~8 bytes a number
        m_problem =
            parseLines(text, 0, text.size(), m_line + 1, headerAllowed, m_source, m_table, &last);
    }
    m_line = last;
}

std::optional<CsvTable> read(const QString& path, QString* error)
{
    const QFileInfo info(path);
    if (info.isDir()) {
        setError(error,
                 QCoreApplication::translate("csv", "%1 is a folder, not a recording").arg(path));
        return std::nullopt;
    }
    if (!info.exists()) {
        setError(error, QCoreApplication::translate("csv", "%1: no such file").arg(path));
        return std::nullopt;
    }
    if (const QString why = inputRefusal(path); !why.isEmpty()) {
        setError(error, why);
        return std::nullopt;
    }
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        setError(error, QCoreApplication::translate("csv", "%1: cannot be read (%2)")
                            .arg(path, file.errorString()));
        return std::nullopt;
    }
    Reader reader(path);
    // A file that fits a chunk is mapped, privately, and parsed where the system holds it: no
    // copy, no fresh pages but the few a line-end fix writes to.
    if (const qint64 size = file.size(); size > 0 && size <= kChunkBytes) {
        if (uchar* mapped = file.map(0, size, QFileDevice::MapPrivateOption)) {
            reader.feedInPlace(reinterpret_cast<char*>(mapped), static_cast<qsizetype>(size));
            auto table = reader.finish(error);
            file.unmap(mapped);
            return table;
        }
    }
    QByteArray chunk(std::clamp<qsizetype>(file.size() + 1, 4096, kChunkBytes), Qt::Uninitialized);
    for (;;) {
        const qint64 n = file.read(chunk.data(), chunk.size());
        if (n < 0) {
            setError(error,
                     QCoreApplication::translate("csv", "%1: reading failed after line %2 (%3)")
                         .arg(path)
                         .arg(reader.rows())
                         .arg(file.errorString()));
            return std::nullopt;
        }
        if (n == 0 || !reader.feedInPlace(chunk.data(), n))
            break;
    }
    return reader.finish(error);
}

std::optional<CsvTable> parse(const QString& text, const QString& source, QString* error)
{
    const QByteArray bytes = text.toUtf8();
    return parse(QByteArrayView(bytes), source, error);
}

std::optional<CsvTable> parse(QByteArrayView text, const QString& source, QString* error,
                              qsizetype splitAbove)
{
    Reader reader(source, splitAbove);
    QByteArray copy(text.data(), text.size()); // parsed in place: line ends are made alike
    reader.feedInPlace(copy.data(), copy.size());
    return reader.finish(error);
}

void appendNumber(QByteArray& out, double value)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, r.ptr - buf);
}

} // namespace csv
} // namespace magbench
