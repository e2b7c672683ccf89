#include "RecordingCsv.h"

#include "AtomicFile.h"
#include "CsvTable.h"

#include <QTextStream>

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
    for (std::size_t i = 0; i < table->rows.size(); ++i) {
        const auto& row = table->rows[i];
        rec.time.push_back(tcol >= 0 ? row[tcol] : static_cast<double>(i));
        rec.output.emplace_back(row[xyz[0]], row[xyz[1]], row[xyz[2]]);
        if (ref)
            rec.reference.emplace_back(row[(*ref)[0]], row[(*ref)[1]], row[(*ref)[2]]);
    }
    return rec;
}

bool write(const QString& path, const Recording& rec, QString* error)
{
    QByteArray bytes;
    QTextStream out(&bytes);
    out.setRealNumberNotation(QTextStream::SmartNotation);
    out.setRealNumberPrecision(15);
    const bool withRef = rec.hasReference();
    out << (withRef ? "t,x,y,z,ref_x,ref_y,ref_z\n" : "t,x,y,z\n");
    for (int i = 0; i < rec.size(); ++i) {
        const double t = i < static_cast<int>(rec.time.size()) ? rec.time[i] : i;
        const auto& y = rec.output[i];
        out << t << ',' << y.x() << ',' << y.y() << ',' << y.z();
        if (withRef) {
            const auto& r = rec.reference[i];
            out << ',' << r.x() << ',' << r.y() << ',' << r.z();
        }
        out << '\n';
    }
    out.flush();
    return writeFileAtomically(path, bytes, error);
}

} // namespace magbench::recordingcsv
