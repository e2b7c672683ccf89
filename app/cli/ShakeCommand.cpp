#include "CliSupport.h"
#include "Commands.h"

#include "analysis/AttitudeShake.h"
#include "io/DisplayUnits.h"
#include "io/RecordingCsv.h"
#include "io/Units.h"
#include "profile/CalibrationProfile.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>

namespace cli {

using namespace magbench;

QJsonObject shakeJson(const ShakeFigure& f, bool inSample)
{
    QJsonObject o;
    o["definition"] = shake::definition(f.stepDeg);
    o["step_deg"] = f.stepDeg;
    // No pairs: no figure (null, not 0), and why; too few: the figures, no ratio, and why.
    auto figure = [&](const std::optional<double>& v) {
        return f.valid() && v ? QJsonValue(*v) : QJsonValue();
    };
    o["raw_nT"] = figure(f.rawNt);
    o["corrected_nT"] = figure(f.correctedNt);
    o["ratio"] = f.enoughPairs() ? figure(f.ratio) : QJsonValue();
    o["raw_median_nT"] = figure(f.rawMedianNt);
    o["corrected_median_nT"] = figure(f.correctedMedianNt);
    o["pairs"] = static_cast<double>(f.pairs);
    o["min_pairs"] = static_cast<double>(ShakeFigure::kMinPairs);
    if (!f.valid())
        o["reason"] = QStringLiteral("no pairs of samples a %1 degree turn apart") // notr
                          .arg(f.stepDeg);
    else if (!f.enoughPairs())
        o["reason"] =
            QStringLiteral("only %1 pairs (fewer than %2): the largest of so few is " // notr
                           "noise, not a figure; no ratio")
                .arg(f.pairs)
                .arg(ShakeFigure::kMinPairs);
    o["pair_turn_deg"] = QJsonArray{f.pairAngleMin, f.pairAngleMax};
    o["model_degree"] = f.degree;
    o["in_sample"] = f.correctedNt ? QJsonValue(inSample) : QJsonValue();
    return o;
}

QString shakeText(const ShakeFigure& f, DisplayUnit unit, bool inSample)
{
    auto value = [&](double nt) {
        return QStringLiteral("%1 %2").arg(QString::number(display::fromNt(nt, unit), 'g', 4),
                                           display::symbol(unit));
    };
    const QString step = QString::number(f.stepDeg);
    if (!f.valid())
        return QCoreApplication::translate("cli::shake",
                                           "no shake error: no pairs of samples a %1° turn apart")
            .arg(step);
    QString s;
    if (!f.enoughPairs())
        s = QCoreApplication::translate(
                "cli::shake", "shake error per %1° of turn: raw %2%3 — only %4 pairs (fewer than "
                              "%5): too few for a figure, no ratio")
                .arg(step, value(f.rawNt),
                     f.correctedNt ? QCoreApplication::translate("cli::shake", ", corrected %1")
                                         .arg(value(*f.correctedNt))
                                   : QString())
                .arg(f.pairs)
                .arg(ShakeFigure::kMinPairs);
    else if (!f.correctedNt)
        s = QCoreApplication::translate("cli::shake", "shake error per %1° of turn: raw %2")
                .arg(step, value(f.rawNt));
    else if (!f.ratio)
        s = QCoreApplication::translate("cli::shake",
                                        "shake error per %1° of turn: raw %2, corrected %3")
                .arg(step, value(f.rawNt), value(*f.correctedNt));
    else
        s = QCoreApplication::translate(
                "cli::shake", "shake error per %1° of turn: raw %2, corrected %3 (%4× smaller)")
                .arg(step, value(f.rawNt), value(*f.correctedNt),
                     QString::number(*f.ratio, 'g', 3));
    s += QStringLiteral("\n  ");
    if (f.correctedMedianNt)
        s += QCoreApplication::translate("cli::shake", "typical (median): raw %1, corrected %2")
                 .arg(value(f.rawMedianNt), value(*f.correctedMedianNt));
    else
        s += QCoreApplication::translate("cli::shake", "typical (median): raw %1")
                 .arg(value(f.rawMedianNt));
    s += QStringLiteral("\n  ") +
         QCoreApplication::translate(
             "cli::shake", "%1 pairs of samples turned %2–%3° apart; |B| modelled to degree %4")
             .arg(QString::number(f.pairs), QString::number(f.pairAngleMin, 'f', 2),
                  QString::number(f.pairAngleMax, 'f', 2), QString::number(f.degree));
    if (f.correctedNt && inSample) {
        s += QStringLiteral("\n  ") +
             QCoreApplication::translate(
                 "cli::shake", "corrected on the samples the calibration was fitted to: "
                               "optimistic; `magbench-cli shake OTHER.csv --profile P` on another "
                               "recording gives an independent figure");
    }
    return s;
}

int runShake(const QStringList& args)
{
    Parser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "cli::shake",
        "The paper's shake error of a recording: how much the total field changes when the "
        "sensor turns by a step, because of the sensor's own errors (raw, and corrected with a "
        "profile)."));
    parser.addPositionalArgument(
        "FILE.csv", QCoreApplication::translate(
                        "cli::shake", "The raw recording (x,y,z in the device's units)."));
    parser.addOptions({
        {"profile",
         QCoreApplication::translate("cli::shake", "Also the shake error after this calibration."),
         "PROFILE.json"},
        {"step",
         QCoreApplication::translate("cli::shake", "The attitude change (degrees, 0.1–30)."), "DEG",
         "1"},
        {"units",
         QCoreApplication::translate("cli::shake",
                                     "The unit to print fields in: nT, uT (µT) or mG."),
         "U", "nT"},
        {"input-units",
         QCoreApplication::translate(
             "cli::shake",
             "The recording's raw units (nT, uT, gauss, counts:NT, auto); default the profile's, "
             "else auto."),
         QCoreApplication::translate("cli::shake", "UNITS")},
        {"json", QCoreApplication::translate("cli::shake", "Print one JSON object (always nT).")},

    });
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    const QStringList pos = parser.positionalArguments();
    if (pos.size() != 1)
        return fail(QCoreApplication::translate("cli::shake", "shake needs one FILE.csv"),
                    kUsageError);
    QString error;
    const auto step = numberOption(parser, "step", 1.0, &error, 0.1, 30.0);
    if (!step)
        return fail(error, kUsageError);
    const auto unit = display::parse(parser.value("units"));
    if (!unit) {
        return fail(QCoreApplication::translate("cli::shake", "--units \"%1\": use %2")
                        .arg(parser.value("units"), display::choices()),
                    kUsageError);
    }
    if (parser.isSet("input-units") && !units::valid(parser.value("input-units"), &error))
        return fail(QCoreApplication::translate("cli::shake", "--input-units: %1").arg(error),
                    kUsageError);
    std::optional<CalibrationProfile> profile;
    if (parser.isSet("profile")) {
        profile = CalibrationProfile::load(parser.value("profile"), &error);
        if (!profile)
            return fail(error);
    }
    const auto rec = recordingcsv::read(pos[0], recordingcsv::Reference::Optional, &error);
    if (!rec)
        return fail(error);
    const QString inputSpec = parser.isSet("input-units") ? parser.value("input-units")
                              : profile                   ? QString()
                                                          : QStringLiteral("auto");
    InputUnits inputUnits;
    if (profile) {
        inputUnits.name = profile->inputUnits;
        inputUnits.ntPerUnit = profile->inputNtPerUnit;
    }
    if (!inputSpec.isEmpty()) {
        const auto u = units::parse(inputSpec, rec->output, &error);
        if (!u)
            return fail(error, kUsageError);
        inputUnits = *u;
    }
    const std::vector<Eigen::Vector3d> raw = inputUnits.toNt(rec->output);
    if (const QString bad = units::implausibleMagnitude(pos[0], inputUnits, raw); !bad.isEmpty())
        return fail(bad);
    const ShakeFigure f =
        shake::attitude(raw, profile ? std::optional(profile->correction) : std::nullopt, *step);
    // The profile's own recording: its corrected figure is in-sample.
    const bool inSample =
        profile && !profile->recording.isEmpty() &&
        QFileInfo(profile->recording).canonicalFilePath() == QFileInfo(pos[0]).canonicalFilePath();
    if (parser.isSet("json")) {
        printJson(shakeJson(f, inSample));
    } else {
        out() << shakeText(f, *unit, inSample) << Qt::endl;
    }
    return f.valid() ? 0 : 1;
}

} // namespace cli
