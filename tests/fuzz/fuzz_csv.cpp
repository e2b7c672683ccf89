// libFuzzer target: the CSV reader, fed any bytes, must neither crash nor hang; a table it gives
// holds only finite numbers in whole rows on increasing lines; and read in two halves at once
// (as a long file is) it gives the same table or the same message as read in one pass.
//
//   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DMAGBENCH_FUZZ=ON
//   cmake --build build-fuzz --target fuzz_csv && build-fuzz/bin/fuzz_csv -max_total_time=60

#include "io/CsvTable.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

using namespace magbench;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const QByteArrayView text(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    QString oneError, halvesError;
    const auto one =
        csv::parse(text, QStringLiteral("fuzz"), &oneError, std::numeric_limits<qsizetype>::max());
    const auto halves = csv::parse(text, QStringLiteral("fuzz"), &halvesError, 0);
    if (one.has_value() != halves.has_value())
        std::abort();
    if (!one) {
        if (oneError != halvesError || oneError.isEmpty())
            std::abort();
        return 0;
    }
    if (one->values != halves->values || one->header != halves->header ||
        one->width != halves->width || one->lineOfRow != halves->lineOfRow)
        std::abort();
    if (one->width <= 0 || one->values.size() != one->rowCount() * one->width ||
        one->lineOfRow.size() != one->rowCount())
        std::abort();
    for (double v : one->values) {
        if (!std::isfinite(v))
            std::abort();
    }
    for (std::size_t i = 1; i < one->lineOfRow.size(); ++i) {
        if (one->lineOfRow[i] <= one->lineOfRow[i - 1])
            std::abort();
    }
    return 0;
}
