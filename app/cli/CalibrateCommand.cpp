#include "CliSupport.h"
#include "Commands.h"
#include "HistoryQueue.h"

#include "calibration/AsFound.h"
#include "calibration/RecordingCalibration.h"
#include "calibration/SensorTypes.h"
#include "calibration/UncertaintyBudget.h"
#include "field/ReferenceField.h"
#include "history/BenchHistory.h"
#include "history/CalibrationHistory.h"
#include "io/SafeText.h"
#include "io/Units.h"
#include "profile/CalibrationProfile.h"

#include <QFileInfo>
#include <QJsonArray>

#include <chrono>
#include <cmath>

namespace cli {
using namespace magbench;

namespace {
/// The profile is written, but the history it was to be added to could not be written.
constexpr int kNotInHistory = 4;
} // namespace

int runCalibrate(const QStringList& args)
{
    const auto began = std::chrono::steady_clock::now();
    Parser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "cli::calibrate", "Calibrates a hand-rotated magnetometer from its samples alone: only the "
                          "field's magnitude is taken as constant.\n"
                          "Exit 0 when every gate passes, 3 when the calibration ran but a gate "
                          "failed, 4 when the profile was written (--out) but could not be added "
                          "to the history."));
    parser.addPositionalArgument(
        "FILE.csv", QCoreApplication::translate(
                        "cli::calibrate", "x,y,z columns (a header naming them, or three bare "
                                          "numeric columns)."));
    parser.addOptions({
        {"units",
         QCoreApplication::translate("cli::calibrate",
                                     "nT, uT, gauss, counts:NT_PER_COUNT or auto (guess)."),
         QCoreApplication::translate("cli::calibrate", "UNITS"), "auto"},
        {"field",
         QCoreApplication::translate(
             "cli::calibrate",
             "The field magnitude: NT, auto (unknown), wmm:LAT,LON,ALT_M,DATE, or column:NAME (a "
             "reference magnetometer's magnitude in nT, per sample, from the CSV)."),
         QCoreApplication::translate("cli::calibrate", "FIELD"), "auto"},
        {"field-uncertainty",
         QCoreApplication::translate(
             "cli::calibrate",
             "The standard uncertainty (1σ, nT) of the field given by --field NT or column:NAME, "
             "as the operator states it: the reference line of the certificate's uncertainty "
             "budget (without it: \"not stated\"). A wmm: field has the WMM2025's own."),
         "NT"},
        {"model",
         QCoreApplication::translate(
             "cli::calibrate", "offset, scale, paper9, affine12 or auto (the ladder's choice)."),
         QCoreApplication::translate("cli::calibrate", "MODEL"), "auto"},
        {"robust", QCoreApplication::translate("cli::calibrate", "none, huber or cauchy."),
         QCoreApplication::translate("cli::calibrate", "LOSS"), "none"},
        {"fix-offset",
         QCoreApplication::translate("cli::calibrate", "Hold the offsets at these values (nT)."),
         "X,Y,Z"},
        {"exact-angle",
         QCoreApplication::translate("cli::calibrate",
                                     "Fit the exact-angle projection (paper eq. 1) in paper9.")},
        {"sensor-id",
         QCoreApplication::translate("cli::calibrate",
                                     "The sensor's identifier for the profile (without one, a "
                                     "saved profile is not added to "
                                     "the history, which keeps calibrations by sensor)."),
         "ID"},
        {"operator",
         QCoreApplication::translate("cli::calibrate",
                                     "Who calibrated, for the profile and the certificate."),
         QCoreApplication::translate("cli::calibrate", "NAME")},
        {"out",
         QCoreApplication::translate(
             "cli::calibrate",
             "Write the calibration profile here (and add it to the history). It is never the "
             "recording itself, a history database or an existing profile: those are refused "
             "with the reason before anything runs (--force replaces a profile)."),
         "PROFILE.json"},
        {"force", QCoreApplication::translate("cli::calibrate",
                                              "Replace an existing calibration profile at --out.")},
        {"history",
         QCoreApplication::translate(
             "cli::calibrate",
             "The history database: a SQLite file or postgresql://… (default: the bench "
             "settings' history, else the user's data directory). A shared one that cannot be "
             "reached queues the calibration on this computer (history sync sends it)."),
         QCoreApplication::translate("cli::calibrate", "SPEC")},
        {"no-history",
         QCoreApplication::translate(
             "cli::calibrate",
             "Do not add the saved profile to the history. Without it, a history that cannot be "
             "written (nor read) is an error: the profile is written, and the exit is 4.")},
        {"json",
         QCoreApplication::translate("cli::calibrate",
                                     "Print the profile object on stdout instead of the summary.")},
        {"min-coverage",
         QCoreApplication::translate("cli::calibrate",
                                     "Gate: least share of sphere cells reached (0–1)."),
         QCoreApplication::translate("cli::calibrate", "SHARE"), "0.7"},
        {"max-rms",
         QCoreApplication::translate("cli::calibrate",
                                     "Gate: largest residual rms (nT); default 2 % of the field."),
         "NT"},
        {"field-range",
         QCoreApplication::translate("cli::calibrate", "Gate: plausible field (nT)."), "MIN,MAX",
         "22000,67000"},
        {"sensor-range",
         QCoreApplication::translate("cli::calibrate", "Gate: largest plausible offset (nT)."),
         "NT", "800000"},
        {"max-condition",
         QCoreApplication::translate("cli::calibrate",
                                     "Gate: largest condition number of the matrix."),
         "X", "3"},
        {"max-correlation",
         QCoreApplication::translate("cli::calibrate", "Gate: largest parameter correlation."), "R",
         "0.98"},
        {"min-samples", QCoreApplication::translate("cli::calibrate", "Gate: least samples used."),
         "N", "100"},
        {"sensor-type",
         QCoreApplication::translate(
             "cli::calibrate",
             "The magnetometer (docs/sensor-types.md): %1. The gates follow from its datasheet: "
             "the largest offset a quarter of its range, the residual five times its noise, the "
             "field within its range; a gate given above by name stays as given. Without it: the "
             "generic gates, and the summary says so.")
             .arg(sensortypes::ids().join(QStringLiteral(", "))),
         "TYPE"},
        {"range",
         QCoreApplication::translate("cli::calibrate",
                                     "The full-scale range of --sensor-type fluxgate (nT)."),
         "NT"},

    });
    parser.addOptions(benchOptions());
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    const QStringList files = parser.positionalArguments();
    if (files.size() != 1)
        return fail(
            QCoreApplication::translate("cli::calibrate", "calibrate needs exactly one FILE.csv"),
            kUsageError);
    // What goes into generated files and terminals is text, never a control character.
    for (const char* flag : {"sensor-id", "operator"}) {
        if (safetext::hasControl(parser.value(QLatin1String(flag))))
            return fail(QCoreApplication::translate(
                            "cli::calibrate",
                            "--%1 holds a control character (a line end, an escape, a "
                            "bidirectional override): give plain text")
                            .arg(QLatin1String(flag)),
                        kUsageError);
    }

    CalibrationOptions options;
    QString error;
    const QString modelName = parser.value("model");
    if (modelName != "auto") {
        const auto m = scalarmodel::fromName(modelName);
        if (!m)
            return fail(QCoreApplication::translate(
                            "cli::calibrate",
                            "--model \"%1\": use offset, scale, paper9, affine12 or "
                            "auto")
                            .arg(modelName),
                        kUsageError);
        options.autoModel = false;
        options.fit.model = *m;
    }
    const QString robust = parser.value("robust");
    if (robust == "huber")
        options.fit.robust = RobustLoss::Huber;
    else if (robust == "cauchy")
        options.fit.robust = RobustLoss::Cauchy;
    else if (robust != "none")
        return fail(QCoreApplication::translate("cli::calibrate",
                                                "--robust \"%1\": use none, huber or cauchy")
                        .arg(robust),
                    kUsageError);
    if (parser.isSet("fix-offset")) {
        const auto q =
            parseTriple(parser.value("fix-offset"), &error, CalibrationProfile::kMaxOffsetNt);
        if (!q)
            return fail(
                QCoreApplication::translate("cli::calibrate", "--fix-offset: %1").arg(error),
                kUsageError);
        options.fit.heldOffset = *q;
    }
    if (parser.isSet("exact-angle"))
        options.fit.projection = Projection::ExactAngle;
    auto& g = options.gates;
    g.minCoverage = numberOption(parser, "min-coverage", g.minCoverage, &error, 0, 1).value_or(0);
    g.sensorRangeNt =
        numberOption(parser, "sensor-range", g.sensorRangeNt, &error, 0, 1e12).value_or(0);
    g.maxCondition =
        numberOption(parser, "max-condition", g.maxCondition, &error, 1, 1e6).value_or(0);
    g.maxCorrelation =
        numberOption(parser, "max-correlation", g.maxCorrelation, &error, 0, 1).value_or(0);
    g.minSamples = static_cast<int>(
        numberOption(parser, "min-samples", g.minSamples, &error, 0, 1e9).value_or(0));
    if (parser.isSet("max-rms"))
        g.maxResidualNt = numberOption(parser, "max-rms", 0, &error, 0, 1e12);
    if (!error.isEmpty())
        return fail(error, kUsageError);
    const auto range =
        parseNumbers(parser.value("field-range"), 2, &error, CalibrationProfile::kMaxFieldNt);
    if (!range)
        return fail(QCoreApplication::translate("cli::calibrate", "--field-range: %1").arg(error),
                    kUsageError);
    if (!((*range)[0] > 0.0 && (*range)[0] < (*range)[1]))
        return fail(QCoreApplication::translate(
                        "cli::calibrate", "--field-range %1: give MIN,MAX with 0 < MIN < MAX (nT)")
                        .arg(parser.value("field-range")),
                    kUsageError);
    g.fieldMinNt = (*range)[0];
    g.fieldMaxNt = (*range)[1];
    // The sensor's type sets the gates it names, but for a gate given by name.
    QString gatesBasis, sensorType;
    GateThresholds typed = g;
    if (!sensorTypeGates(parser, &typed, &gatesBasis, &sensorType, &error))
        return fail(error, kUsageError);
    if (!parser.isSet("sensor-range"))
        g.sensorRangeNt = typed.sensorRangeNt;
    if (!parser.isSet("max-rms"))
        g.maxResidualNt = typed.maxResidualNt;
    if (!parser.isSet("field-range"))
        g.fieldMaxNt = typed.fieldMaxNt;
    if (!units::valid(parser.value("units"), &error))
        return fail(QCoreApplication::translate("cli::calibrate", "--units: %1").arg(error),
                    kUsageError);
    if (parser.isSet("out")) {
        if (const QString why = outputRefusal(parser, "out", files); !why.isEmpty())
            return fail(why, kUsageError);
    }

    const QString fieldSpec = parser.value("field");
    const bool fieldColumn = fieldSpec.startsWith(QLatin1String("column:"));
    if (fieldColumn && fieldSpec.mid(7).trimmed().isEmpty())
        return fail(QCoreApplication::translate(
                        "cli::calibrate", "--field column: needs the column's name (column:NAME)"),
                    kUsageError);
    // The source as the profile keeps it (English); the summary says it translated.
    const auto field = fieldColumn ? std::optional<ReferenceField>(ReferenceField{
                                         std::nullopt, columnReferenceSource(fieldSpec.mid(7))})
                                   : resolveReference(fieldSpec, &error);
    if (!field)
        return fail(QCoreApplication::translate("cli::calibrate", "--field: %1").arg(error),
                    kUsageError);
    options.fit.fieldNt = field->nt;
    const QString shownSource = shownReferenceSource(field->source);
    // The operator's stated uncertainty of the field they gave, for the uncertainty budget.
    std::optional<double> fieldUncertainty;
    if (parser.isSet("field-uncertainty")) {
        const QString text = parser.value("field-uncertainty");
        bool ok = false;
        const double u = text.toDouble(&ok);
        if (!field->nt && !fieldColumn)
            return fail(QCoreApplication::translate("cli::calibrate",
                                                    "--field-uncertainty needs the field it is of: "
                                                    "give --field NT (or column:NAME)"),
                        kUsageError);
        if (fieldSpec.startsWith(QLatin1String("wmm:"), Qt::CaseInsensitive))
            return fail(QCoreApplication::translate(
                            "cli::calibrate", "--field-uncertainty is for a field you give: a "
                                              "wmm: field has the WMM2025's own uncertainty "
                                              "(%1 nT); leave --field-uncertainty out")
                            .arg(kWmm2025FUncertaintyNt),
                        kUsageError);
        if (!ok || !std::isfinite(u) || u < 0.0 || u > CalibrationProfile::kMaxFieldNt)
            return fail(QCoreApplication::translate(
                            "cli::calibrate", "--field-uncertainty \"%1\": give the field's "
                                              "standard uncertainty in nT, a number from 0 to %2")
                            .arg(text)
                            .arg(CalibrationProfile::kMaxFieldNt, 0, 'g', 3),
                        kUsageError);
        fieldUncertainty = u;
    }

    const auto calibrating = std::chrono::steady_clock::now();
    const RecordingCalibration run = calibrateRecording(files[0], parser.value("units"), options,
                                                        fieldColumn ? fieldSpec.mid(7) : QString());
    if (!run.ok)
        return fail(run.error);
    const auto& units = run.units;
    const CalibrationResult& result = run.result;
    const CalibrationResult& judged = result;
    const double calibrateMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - calibrating)
            .count();
    CalibrationProfile profile = CalibrationProfile::fromCalibration(
        judged, units, parser.value("sensor-id"),
        result.fit.fieldKnown ? field->source
                              : notAbsoluteReferenceSource()); // kept in the profile, in English
    profile.operatorName = parser.value("operator");
    profile.sensorType = sensorType;
    if (!stampBench(parser, &profile, &error))
        return fail(error, kUsageError);
    profile.recording = QFileInfo(files[0]).absoluteFilePath();
    // A recording from a flight controller says which compass: the profile keeps it, so that it
    // is written into that compass and no other.
    QString vehicleError;
    profile.vehicle = VehicleCompass::fromRecording(files[0], &vehicleError);
    if (!vehicleError.isEmpty())
        return fail(vehicleError);
    if (fieldUncertainty)
        profile.quality.insert("reference_uncertainty_nT", *fieldUncertainty);
    // The history: for the sensor's calibration as found, and to file this one.
    BenchHistory benchHistory(historySpec(parser, QStringLiteral("history")));
    const CalibrationHistory& history = benchHistory.history();
    QString historyError;
    const bool historyOpen = !parser.isSet("no-history") &&
                             (parser.isSet("out") || !profile.sensorId.isEmpty()) &&
                             benchHistory.open(&historyError);
    // As found (with the calibration it came in with) and as left, on the same samples,
    // against the same field, by the residual gate's threshold.
    QString asFoundNote;
    scoreAsFoundAsLeft(&profile, historyOpen ? &history : nullptr, run.rawNt, judged.fit.fieldNt,
                       judged.gates, &asFoundNote);
    if (!historyOpen && benchHistory.shared() && !historyError.isEmpty() &&
        !profile.sensorId.isEmpty())
        asFoundNote = historyError; // a shared history out of reach: said, and the save queued
    if (!asFoundNote.isEmpty())
        err() << "magbench-cli: "
              << QCoreApplication::translate("cli::calibrate", "note: no as-found reading: %1")
                     .arg(asFoundNote)
              << Qt::endl;
    const auto writing = std::chrono::steady_clock::now();
    if (parser.isSet("out") && !profile.save(parser.value("out"), &error))
        return fail(error);
    QString historyNote;
    bool notInHistory = false;
    if (parser.isSet("out") && !parser.isSet("no-history")) {
        // Every saved calibration is kept; a history that cannot be written loses nothing else,
        // but it is an error: the operator believes the calibration is filed.
        // A shared history that cannot be reached queues it: kept, and sent later.
        error = historyError;
        QString filed;
        const auto kept = historyOpen || benchHistory.shared()
                              ? fileProfile(benchHistory, profile, &filed, &error)
                              : std::nullopt;
        if (kept && kept->queued)
            err() << "magbench-cli: " << filed << Qt::endl;
        if (kept && kept->queued)
            historyNote = QCoreApplication::translate("cli::calibrate", "History: %1").arg(filed) +
                          QLatin1Char('\n');
        else if (kept)
            historyNote =
                QCoreApplication::translate("cli::calibrate", "History: calibration %1 of %2 in %3")
                    .arg(kept->id)
                    .arg(profile.sensorId, history.description()) +
                QLatin1Char('\n');
        else if (profile.sensorId.isEmpty()) // the history files by sensor: nothing to file
            err() << "magbench-cli: "
                  << QCoreApplication::translate("cli::calibrate",
                                                 "note: the profile is saved, but not in the "
                                                 "history: %1 (give --sensor-id)")
                         .arg(error)
                  << Qt::endl;
        else {
            notInHistory = true;
            err() << "magbench-cli: "
                  << QCoreApplication::translate(
                         "cli::calibrate", "the profile is written to %1, but it is not saved in "
                                           "the history: %2 (exit %3; add it later with "
                                           "magbench-cli history add %1)")
                         .arg(parser.value("out"), error)
                         .arg(kNotInHistory)
                  << Qt::endl;
        }
    }
    const double writeMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - writing)
            .count();
    // The paper's shake error, raw and after this calibration, per 1° of turn.
    const auto shaking = std::chrono::steady_clock::now();
    const ShakeFigure shake = shake::attitude(run.rawNt, profile.correction, 1.0);
    const double shakeMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - shaking)
            .count();
    if (parser.isSet("json")) {
        // What each stage took, beside the profile (never in the saved file).
        QJsonObject printed = profile.toJson();
        // The models are fitted side by side: their times overlap, and the total is the wall
        // time of the whole command.
        QJsonObject timing;
        for (const auto& t : result.timings)
            timing.insert(t.stage, t.ms);
        timing.insert("write", writeMs);
        timing.insert("shake", shakeMs);
        timing.insert("calibration", calibrateMs);
        timing.insert("total", std::chrono::duration<double, std::milli>(
                                   std::chrono::steady_clock::now() - began)
                                   .count());
        printed.insert("timing_ms", timing);
        printed.insert("shake", shakeJson(shake, true));
        printed.insert("uncertainty_budget", uncertaintyBudget(profile).toJson());
        printJson(printed);
    } else {
        out() << QCoreApplication::translate("cli::calibrate", "Gates: %1").arg(gatesBasis) << "\n";
        if (profile.asFound)
            out() << asFoundLine(*profile.asFound, profile.sensorId) << "\n";
        if (profile.asLeft && profile.asFound)
            out() << asLeftLine(*profile.asLeft) << "\n";
        out() << calibrationSummary(files[0], judged, units, shownSource)
              << shakeText(shake, DisplayUnit::NanoTesla, true) << "\n";
        if (parser.isSet("out"))
            out() << QCoreApplication::translate("cli::calibrate", "Profile written to %1")
                         .arg(parser.value("out"))
                  << "\n"
                  << historyNote;
        out() << Qt::flush;
    }
    // A failed gate says more about this calibration than where it is filed.
    return !judged.passed ? kGatesFailed : notInHistory ? kNotInHistory : 0;
}

} // namespace cli
