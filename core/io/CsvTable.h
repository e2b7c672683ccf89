#pragma once

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace magbench {

/// A numeric table read from a text file: an optional header and rows of finite numbers.
struct CsvTable
{
    QStringList header; ///< column names, lower-cased; empty when the file has none
    std::vector<std::vector<double>> rows;
    std::vector<int> lineOfRow; ///< the file line each row came from, for messages

    int columns() const;
    /// Index of a named column, or -1.
    int column(const QString& name) const;
};

/// Reading of delimited numeric text (comma, semicolon, tab or spaces), the format of recordings.
namespace csv {

/// Reads the whole file. Any line that is not numbers, a NaN or infinity, or a ragged row is an
/// error naming the line, never a silent skip. Blank lines and lines starting with '#' are ignored.
std::optional<CsvTable> read(const QString& path, QString* error);
/// The same from text already in memory; `source` names it in messages.
std::optional<CsvTable> parse(const QString& text, const QString& source, QString* error);

} // namespace csv
} // namespace magbench
