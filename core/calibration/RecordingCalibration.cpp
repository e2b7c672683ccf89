#include "RecordingCalibration.h"

#include "io/Limits.h"
#include "io/RecordingCsv.h"

#include <QCoreApplication>

#include <chrono>

namespace magbench {

RecordingCalibration calibrateRecording(const QString& path, const QString& unitsSpec,
                                        CalibrationOptions options, const QString& fieldColumn)
{
    RecordingCalibration out;
    auto report = [&](int step, const QString& what) {
        if (options.progress)
            options.progress(step, CalibrationOptions::kProgressSteps, what);
    };
    report(0, QCoreApplication::translate("calibration", "reading %1").arg(path));
    const auto began = std::chrono::steady_clock::now();
    QString why;
    if (!units::valid(unitsSpec, &why)) {
        out.error = why;
        return out;
    }
    std::vector<double> series;
    bool missingColumn = false;
    auto rec = recordingcsv::read(path, recordingcsv::Reference::Optional, &out.error, fieldColumn,
                                  &series, &missingColumn);
    if (!rec) {
        if (!fieldColumn.isEmpty() && missingColumn)
            out.error = QCoreApplication::translate("calibration", "the reference field: %1")
                            .arg(out.error);
        return out;
    }
    out.recording = std::move(*rec);
    if (!fieldColumn.isEmpty())
        options.fit.fieldSeriesNt = std::move(series);
    const auto units = units::parse(unitsSpec, out.recording.output, &why);
    if (!units) {
        out.error = QStringLiteral("%1: %2").arg(path, why); // notr
        return out;
    }
    out.units = *units;
    out.rawNt = out.units.toNt(out.recording.output);
    if (const QString bad = units::implausibleMagnitude(path, out.units, out.rawNt);
        !bad.isEmpty()) {
        out.error = bad;
        return out;
    }
    const double readMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
    out.result = calibrate(out.rawNt, options);
    out.result.timings.insert(out.result.timings.begin(), {QStringLiteral("read"), readMs});
    if (options.fit.cancel && options.fit.cancel()) {
        out.error = QCoreApplication::translate("calibration", "%1: cancelled").arg(path);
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
