#include "CsvTable.h"

#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <future>

namespace magbench {

int CsvTable::column(const QString& name) const
{
    return static_cast<int>(header.indexOf(name.toLower()));
}

namespace csv {
namespace {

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

/// A field as it may be shown in a message: at most 40 characters, control bytes as \xNN, so
/// that nothing a file holds can move a terminal's cursor.
QString excerpt(QByteArrayView field)
{
    QString out;
    for (const char c : field.first(std::min<qsizetype>(field.size(), 40))) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f)
            out += QStringLiteral("\\x%1").arg(u, 2, 16, QLatin1Char('0'));
        else
            out += QChar::fromLatin1(c);
    }
    return out;
}

enum class Number { Ok, NotANumber, NotFinite };

/// The whole field as one number, as strtod would read it (a leading '+' allowed).
Number toNumber(QByteArrayView field, double* v)
{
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

} // namespace

std::optional<CsvTable> read(const QString& path, QString* error)
{
    QFile file(path);
    if (!QFileInfo(path).isFile()) {
        setError(error, QStringLiteral("%1: no such file").arg(path));
        return std::nullopt;
    }
    if (!file.open(QIODevice::ReadOnly)) {
        setError(error, QStringLiteral("%1: cannot be read (%2)").arg(path, file.errorString()));
        return std::nullopt;
    }
    const QByteArray bytes = file.readAll();
    return parse(QByteArrayView(bytes), path, error);
}

std::optional<CsvTable> parse(const QString& text, const QString& source, QString* error)
{
    const QByteArray bytes = text.toUtf8();
    return parse(QByteArrayView(bytes), source, error);
}

namespace {

/// The lines of text[from, to), the first of them line `firstLine` of the file, appended to
/// `table`; a header is taken from the first line only when `headerAllowed`. Empty on success,
/// else the message.
QString parseLines(QByteArrayView text, qsizetype from, qsizetype to, int firstLine,
                   bool headerAllowed, const QString& source, CsvTable& table)
{
    std::vector<QByteArrayView> fields;
    bool first = headerAllowed;
    int ln = firstLine - 1;
    for (qsizetype pos = from; pos < to;) {
        const void* nl = std::memchr(text.data() + pos, '\n', static_cast<std::size_t>(to - pos));
        const qsizetype end = nl ? static_cast<const char*>(nl) - text.data() : to;
        const QByteArrayView line = trimmed(text.sliced(pos, end - pos));
        pos = end + 1;
        ++ln;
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
        if (bad >= 0 && first && why == Number::NotANumber) {
            // A first line that is not numbers is the header.
            table.values.resize(rowStart);
            for (const auto f : fields)
                table.header << QString::fromUtf8(f).toLower();
            table.width = static_cast<int>(fields.size());
            first = false;
            continue;
        }
        first = false;
        const QString where = QStringLiteral("%1, line %2").arg(source).arg(ln);
        if (bad >= 0) {
            const QString field = excerpt(fields[static_cast<std::size_t>(bad)]);
            return why == Number::NotFinite
                       ? QStringLiteral("%1, column %2: %3 is not a usable value")
                             .arg(where)
                             .arg(bad + 1)
                             .arg(field)
                       : QStringLiteral("%1, column %2: \"%3\" is not a number")
                             .arg(where)
                             .arg(bad + 1)
                             .arg(field);
        }
        const int count = static_cast<int>(fields.size());
        if (table.width == 0)
            table.width = count;
        if (count != table.width)
            return QStringLiteral("%1: %2 values where %3 columns are expected")
                .arg(where)
                .arg(count)
                .arg(table.width);
        table.lineOfRow.push_back(ln);
    }
    return {};
}

} // namespace

std::optional<CsvTable> parse(QByteArrayView text, const QString& source, QString* error,
                              qsizetype splitAbove)
{
    CsvTable table;
    QString problem;
    // A long file in two halves, split at a line end: the second knows its first line's number
    // and checks its rows against the first half's width when both are done.
    const void* cut = text.size() > splitAbove
                          ? std::memchr(text.data() + text.size() / 2, '\n',
                                        static_cast<std::size_t>(text.size() - text.size() / 2))
                          : nullptr;
    // The width every row must have is the first content line's (header or row), known before
    // either half starts, so that the second half judges its rows as one pass would.
    int width = 0;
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
    const qsizetype mid = cut ? static_cast<const char*>(cut) - text.data() + 1 : 0;
    if (cut && width > 0 && firstContent < mid) {
        const int secondLine =
            1 + static_cast<int>(std::count(text.data(), text.data() + mid, '\n'));
        CsvTable second;
        second.width = width;
        second.values.reserve(static_cast<std::size_t>((text.size() - mid) / 8));
        auto later = std::async(std::launch::async, [&] {
            return parseLines(text, mid, text.size(), secondLine, false, source, second);
        });
        table.values.reserve(static_cast<std::size_t>(mid / 8));
        problem = parseLines(text, 0, mid, 1, true, source, table);
        const QString secondProblem = later.get();
        if (problem.isEmpty() && !secondProblem.isEmpty()) {
            problem = secondProblem;
        } else if (problem.isEmpty()) {
            table.values.insert(table.values.end(), second.values.begin(), second.values.end());
            table.lineOfRow.insert(table.lineOfRow.end(), second.lineOfRow.begin(),
                                   second.lineOfRow.end());
        }
    } else {
        table.values.reserve(static_cast<std::size_t>(text.size() / 8)); // ~8 bytes a number
        problem = parseLines(text, 0, text.size(), 1, true, source, table);
    }
    if (!problem.isEmpty()) {
        setError(error, problem);
        return std::nullopt;
    }
    if (table.rowCount() == 0) {
        setError(error, QStringLiteral("%1: no data rows").arg(source));
        return std::nullopt;
    }
    return table;
}

void appendNumber(QByteArray& out, double value)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, r.ptr - buf);
}

} // namespace csv
} // namespace magbench
