#include "CsvTable.h"

#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

#include <cmath>

namespace magbench {

int CsvTable::columns() const
{
    if (!header.isEmpty())
        return static_cast<int>(header.size());
    return rows.empty() ? 0 : static_cast<int>(rows.front().size());
}

int CsvTable::column(const QString& name) const
{
    return static_cast<int>(header.indexOf(name.toLower()));
}

namespace csv {
namespace {

QStringList splitFields(const QString& line)
{
    static const QRegularExpression separators(QStringLiteral("[,;\\t]"));
    static const QRegularExpression spaces(QStringLiteral("\\s+"));
    QStringList fields =
        line.contains(separators) ? line.split(separators) : line.trimmed().split(spaces);
    for (auto& f : fields)
        f = f.trimmed();
    return fields;
}

bool setError(QString* error, const QString& message)
{
    if (error)
        *error = message;
    return false;
}

} // namespace

std::optional<CsvTable> read(const QString& path, QString* error)
{
    QFile file(path);
    if (!QFileInfo(path).isFile()) {
        setError(error, QStringLiteral("%1: no such file").arg(path));
        return std::nullopt;
    }
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        setError(error, QStringLiteral("%1: cannot be read (%2)").arg(path, file.errorString()));
        return std::nullopt;
    }
    return parse(QString::fromUtf8(file.readAll()), path, error);
}

std::optional<CsvTable> parse(const QString& text, const QString& source, QString* error)
{
    CsvTable table;
    const QStringList lines = text.split(QLatin1Char('\n'));
    bool first = true;
    for (int ln = 0; ln < lines.size(); ++ln) {
        const QString line = lines[ln].trimmed();
        if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
            continue;
        const QStringList fields = splitFields(line);
        std::vector<double> row;
        row.reserve(fields.size());
        int bad = -1;
        for (int c = 0; c < fields.size(); ++c) {
            bool ok = false;
            const double v = fields[c].toDouble(&ok);
            if (!ok) {
                bad = c;
                break;
            }
            row.push_back(v);
        }
        if (bad >= 0 && first) {
            // A first line that is not numbers is the header.
            for (const auto& f : fields)
                table.header << f.toLower();
            first = false;
            continue;
        }
        first = false;
        const QString where = QStringLiteral("%1, line %2").arg(source).arg(ln + 1);
        if (bad >= 0) {
            setError(error, QStringLiteral("%1, column %2: \"%3\" is not a number")
                                .arg(where)
                                .arg(bad + 1)
                                .arg(fields[bad].left(40)));
            return std::nullopt;
        }
        for (int c = 0; c < static_cast<int>(row.size()); ++c) {
            if (!std::isfinite(row[c])) {
                setError(error, QStringLiteral("%1, column %2: %3 is not a usable value")
                                    .arg(where)
                                    .arg(c + 1)
                                    .arg(fields[c]));
                return std::nullopt;
            }
        }
        const int expected = table.columns();
        if (expected > 0 && static_cast<int>(row.size()) != expected) {
            setError(error, QStringLiteral("%1: %2 values where %3 columns are expected")
                                .arg(where)
                                .arg(row.size())
                                .arg(expected));
            return std::nullopt;
        }
        table.rows.push_back(std::move(row));
        table.lineOfRow.push_back(ln + 1);
    }
    if (table.rows.empty()) {
        setError(error, QStringLiteral("%1: no data rows").arg(source));
        return std::nullopt;
    }
    return table;
}

} // namespace csv
} // namespace magbench
