#include "RecordingCalibration.h"

#include "io/CsvTable.h"
#include "io/RecordingCsv.h"

#include <chrono>

namespace magbench {
namespace {

std::optional<std::vector<double>> csvColumn(const QString& path, const QString& name,
                                             QString* error)
{
    const auto table = csv::read(path, error);
    if (!table)
        return std::nullopt;
    const int c = table->column(name);
    if (c < 0) {
        *error = QStringLiteral("%1 has no column \"%2\" (columns: %3)")
                     .arg(path, name, table->header.join(", "));
        return std::nullopt;
    }
    std::vector<double> v;
    v.reserve(table->rowCount());
    for (std::size_t r = 0; r < table->rowCount(); ++r)
        v.push_back(table->at(r, c));
    return v;
}

} // namespace

RecordingCalibration calibrateRecording(const QString& path, const QString& unitsSpec,
                                        CalibrationOptions options, const QString& fieldColumn)
{
    RecordingCalibration out;
    auto report = [&](int step, const QString& what) {
        if (options.progress)
            options.progress(step, CalibrationOptions::kProgressSteps, what);
    };
    report(0, QStringLiteral("reading %1").arg(path));
    const auto began = std::chrono::steady_clock::now();
    auto rec = recordingcsv::read(path, recordingcsv::Reference::Optional, &out.error);
    if (!rec)
        return out;
    out.recording = std::move(*rec);
    if (!fieldColumn.isEmpty()) {
        QString why;
        const auto series = csvColumn(path, fieldColumn, &why);
        if (!series) {
            out.error = QStringLiteral("the reference field: %1").arg(why);
            return out;
        }
        options.fit.fieldSeriesNt = *series;
    }
    QString why;
    const auto units = units::parse(unitsSpec, out.recording.output, &why);
    if (!units) {
        out.error = QStringLiteral("%1: %2").arg(path, why);
        return out;
    }
    out.units = *units;
    out.rawNt = out.units.toNt(out.recording.output);
    const double readMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
    out.result = calibrate(out.rawNt, options);
    out.result.timings.insert(out.result.timings.begin(), {QStringLiteral("read"), readMs});
    if (options.fit.cancel && options.fit.cancel()) {
        out.error = QStringLiteral("%1: cancelled").arg(path);
        return out;
    }
    if (!out.result.ok) {
        out.error = QStringLiteral("%1: %2").arg(path, out.result.error);
        return out;
    }
    out.ok = true;
    return out;
}

LiveTraces plotTraces(const RecordingCalibration& run, const std::optional<AffineModel>& correction)
{
    const std::vector<double>& t = run.recording.time;
    const bool timed = t.size() == run.rawNt.size();
    LiveTraces traces;
    for (std::size_t i = 0; i < run.rawNt.size(); ++i)
        traces.append(timed ? t[i] : static_cast<double>(i), run.rawNt[i]);
    if (correction)
        traces.setCorrection(correction);
    else if (run.ok && run.result.fit.ok)
        traces.setCorrection(run.result.fit.correction);
    traces.advance(traces.size()); // all of it, here
    return traces;
}

} // namespace magbench
