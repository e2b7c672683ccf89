#pragma once

#include <QByteArrayView>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace magbench {

/// A numeric table read from a text file: an optional header and rows of finite numbers, stored
/// row after row in one array.
struct CsvTable
{
    QStringList header;         ///< column names, lower-cased; empty when the file has none
    int width = 0;              ///< values per row
    std::vector<double> values; ///< row-major, width per row
    std::vector<int> lineOfRow; ///< the file line each row came from, for messages

    int columns() const { return width; }
    std::size_t rowCount() const { return width > 0 ? values.size() / width : 0; }
    double at(std::size_t row, int column) const { return values[row * width + column]; }
    /// Index of a named column, or -1.
    int column(const QString& name) const;
};

/// Reading of delimited numeric text (comma, semicolon, tab or spaces), the format of recordings.
/// Bytes are parsed where they lie, each number with std::from_chars: no string per field.
namespace csv {

/// Reads the whole file. Any line that is not numbers, a NaN or infinity, or a ragged row is an
/// error naming the line, never a silent skip. Blank lines and lines starting with '#' are ignored.
std::optional<CsvTable> read(const QString& path, QString* error);
/// Text longer than this is parsed in two halves side by side.
constexpr qsizetype kParallelBytes = 1 << 20;
/// The same from text already in memory (UTF-8 bytes); `source` names it in messages. Text
/// longer than `splitAbove` is parsed in two halves at once, with the same result.
std::optional<CsvTable> parse(QByteArrayView text, const QString& source, QString* error,
                              qsizetype splitAbove = kParallelBytes);
std::optional<CsvTable> parse(const QString& text, const QString& source, QString* error);

/// Appends a number as the shortest text that reads back to the same double.
void appendNumber(QByteArray& out, double value);

} // namespace csv
} // namespace magbench
