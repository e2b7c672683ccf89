#include "CsvTable.h"

#include <QFile>
#include <QFileInfo>

#include <charconv>
#include <cmath>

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

std::optional<CsvTable> parse(QByteArrayView text, const QString& source, QString* error)
{
    CsvTable table;
    std::vector<QByteArrayView> fields;
    bool first = true;
    int ln = 0;
    for (qsizetype pos = 0; pos < text.size();) {
        qsizetype end = pos;
        while (end < text.size() && text[end] != '\n')
            ++end;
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
            setError(error, why == Number::NotFinite
                                ? QStringLiteral("%1, column %2: %3 is not a usable value")
                                      .arg(where)
                                      .arg(bad + 1)
                                      .arg(field)
                                : QStringLiteral("%1, column %2: \"%3\" is not a number")
                                      .arg(where)
                                      .arg(bad + 1)
                                      .arg(field));
            return std::nullopt;
        }
        const int count = static_cast<int>(fields.size());
        if (table.width == 0)
            table.width = count;
        if (count != table.width) {
            setError(error, QStringLiteral("%1: %2 values where %3 columns are expected")
                                .arg(where)
                                .arg(count)
                                .arg(table.width));
            return std::nullopt;
        }
        table.lineOfRow.push_back(ln);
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
