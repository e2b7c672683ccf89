#include "RecordingCsv.h"

#include "AtomicFile.h"
#include "CsvTable.h"

namespace magbench::recordingcsv {
namespace {

std::optional<std::array<int, 3>> columnsNamed(const CsvTable& t, const QStringList& names)
{
    std::array<int, 3> c{};
    for (int i = 0; i < 3; ++i) {
        c[i] = t.column(names[i]);
        if (c[i] < 0)
            return std::nullopt;
    }
    return c;
}

} // namespace

std::optional<Recording> read(const QString& path, Reference reference, QString* error)
{
    const auto table = csv::read(path, error);
    if (!table)
        return std::nullopt;
    std::array<int, 3> xyz{0, 1, 2};
    std::optional<std::array<int, 3>> ref;
    int tcol = -1;
    if (!table->header.isEmpty()) {
        const auto named = columnsNamed(*table, {"x", "y", "z"});
        if (!named) {
            if (error)
                *error = QStringLiteral("%1: the header (%2) has no x, y, z columns")
                             .arg(path, table->header.join(','));
            return std::nullopt;
        }
        xyz = *named;
        ref = columnsNamed(*table, {"ref_x", "ref_y", "ref_z"});
        tcol = table->column("t");
    } else if (table->columns() < 3) {
        if (error)
            *error = QStringLiteral("%1: %2 columns; x, y, z need three")
                         .arg(path)
                         .arg(table->columns());
        return std::nullopt;
    }
    if (reference == Reference::Required && !ref) {
        if (error)
            *error = QStringLiteral("%1: no reference columns ref_x, ref_y, ref_z (the true field "
                                    "is needed for a reference-vector fit)")
                         .arg(path);
        return std::nullopt;
    }

    Recording rec;
    const std::size_t n = table->rowCount();
    rec.time.reserve(n);
    rec.output.reserve(n);
    if (ref)
        rec.reference.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double* row = table->values.data() + i * static_cast<std::size_t>(table->width);
        rec.time.push_back(tcol >= 0 ? row[tcol] : static_cast<double>(i));
        rec.output.emplace_back(row[xyz[0]], row[xyz[1]], row[xyz[2]]);
        if (ref)
            rec.reference.emplace_back(row[(*ref)[0]], row[(*ref)[1]], row[(*ref)[2]]);
    }
    return rec;
}

bool write(const QString& path, const Recording& rec, QString* error)
{
    // Each number as the shortest text that reads back to the same double.
    const bool withRef = rec.hasReference();
    QByteArray bytes;
    bytes.reserve(static_cast<qsizetype>(rec.output.size()) * (withRef ? 140 : 72) + 32);
    bytes += withRef ? "t,x,y,z,ref_x,ref_y,ref_z\n" : "t,x,y,z\n";
    for (int i = 0; i < rec.size(); ++i) {
        csv::appendNumber(bytes, i < static_cast<int>(rec.time.size()) ? rec.time[i] : i);
        for (int a = 0; a < 3; ++a) {
            bytes += ',';
            csv::appendNumber(bytes, rec.output[i][a]);
        }
        if (withRef) {
            for (int a = 0; a < 3; ++a) {
                bytes += ',';
                csv::appendNumber(bytes, rec.reference[i][a]);
            }
        }
        bytes += '\n';
    }
    return writeFileAtomically(path, bytes, error);
}

} // namespace magbench::recordingcsv
