// libFuzzer target: the CSV recording reader with units. Any bytes: no crash, no hang. Read in one
// pass, in two halves at once (as a long file is), fed cut at three points the fuzzer chooses and
// fed byte by byte, the reader gives the same table or the same message; a table holds only
// finite numbers in whole rows on increasing lines. The table as a recording (axes by the one
// header rule, values no magnetometer gives refused) in the units the fuzzer picks gives finite
// samples in nT, or a message.
//
//   build-fuzz/bin/fuzz_csv tests/fuzz/corpus/csv -max_total_time=60

#include "FuzzSupport.h"

#include "io/CsvTable.h"
#include "io/Limits.h"
#include "io/RecordingCsv.h"
#include "io/Units.h"

#include <cmath>
#include <limits>

using namespace magbench;
using fuzzsupport::require;

namespace {

struct Read
{
    std::optional<CsvTable> table;
    QString error;
};

Read fed(const std::vector<QByteArrayView>& pieces)
{
    Read r;
    csv::Reader reader(QStringLiteral("fuzz"));
    for (const QByteArrayView piece : pieces) {
        if (!reader.feed(piece))
            break;
    }
    r.table = reader.finish(&r.error);
    return r;
}

void requireSame(const Read& a, const Read& b, const char* how)
{
    require(a.table.has_value() == b.table.has_value(), how);
    if (!a.table) {
        require(a.error == b.error && !a.error.isEmpty(), how);
        return;
    }
    require(a.table->values == b.table->values && a.table->header == b.table->header &&
                a.table->width == b.table->width && a.table->lineOfRow == b.table->lineOfRow,
            how);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    // Choices: [0] the units, [1..6] three cut points.
    const fuzzsupport::Input in(data, size, 7);
    Read one;
    one.table = csv::parse(in.payload, QStringLiteral("fuzz"), &one.error,
                           std::numeric_limits<qsizetype>::max());
    Read halves;
    halves.table = csv::parse(in.payload, QStringLiteral("fuzz"), &halves.error, 0);
    requireSame(one, halves, "one pass vs two halves");
    requireSame(one, fed(in.pieces(in.cuts(1, 3))), "whole vs cut");
    requireSame(one, fed(in.bytes()), "whole vs byte by byte");
    if (!one.table)
        return 0;
    const CsvTable& t = *one.table;
    require(t.width > 0 && t.values.size() == t.rowCount() * t.width &&
                t.lineOfRow.size() == t.rowCount(),
            "a table of broken rows");
    for (const double v : t.values)
        require(std::isfinite(v), "a value that is not finite");
    for (std::size_t i = 1; i < t.lineOfRow.size(); ++i)
        require(t.lineOfRow[i] > t.lineOfRow[i - 1], "rows not on increasing lines");

    QString error;
    const auto rec = recordingcsv::fromTable(t, QStringLiteral("fuzz"),
                                             recordingcsv::Reference::Optional, &error);
    if (!rec) {
        require(!error.isEmpty(), "a recording refused without a message");
        return 0;
    }
    require(rec->line == t.lineOfRow && rec->size() == static_cast<int>(t.rowCount()),
            "a recording that lost rows");
    static const char* const specs[] = {"auto",         "nT",         "uT",          "gauss",
                                        "counts:0.001", "counts:1e7", "counts:4.35", "bogus"};
    const auto units =
        units::parse(QString::fromLatin1(specs[in.choice(0) % 8]), rec->output, &error);
    if (!units) {
        require(!error.isEmpty(), "units refused without a message");
        return 0;
    }
    for (const auto& b : units->toNt(rec->output))
        require(b.allFinite() &&
                    b.cwiseAbs().maxCoeff() <= limits::kMaxRawValue * limits::kMaxNtPerUnit,
                "a sample in nT that is not finite");
    return 0;
}
