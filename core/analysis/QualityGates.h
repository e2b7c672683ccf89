#pragma once

#include <QJsonArray>
#include <QString>

#include <optional>
#include <vector>

namespace magbench {

struct ScalarFitReport;

/// One pass/fail criterion with its numbers, so that a failure always says why.
struct Gate
{
    QString name;  ///< machine name, e.g. "coverage"
    QString label; ///< what a technician reads, e.g. "orientation coverage" (language shown)
    double value = 0.0;
    double threshold = 0.0;
    double threshold2 = 0.0; ///< upper end for a range
    enum class Kind { AtLeast, AtMost, Within } kind = Kind::AtLeast;
    QString unit; ///< "%", "nT", ""…
    bool pass = false;
    QString hint; ///< what to do when it fails (in the language shown)
    /// label and hint in English, as a profile keeps them (gatesToJson); empty: as shown.
    QString labelEnglish, hintEnglish;

    /// "orientation coverage: 56.0 % (needs ≥ 70.0 %) — turn the sensor into …"
    QString describe() const;
    /// The same without the hint: "orientation coverage: 56.0 % (needs ≥ 70.0 %)".
    QString brief() const;
};

/// What a gate is, for the guide and the tooltips: its machine and technician's names (those
/// evaluateGates() gives it), what it checks and what to do when it fails, in the language shown.
struct GateInfo
{
    QString name;         ///< as Gate::name
    QString label;        ///< as Gate::label
    QString meaning;      ///< what it checks, in a sentence
    QString remedy;       ///< what to do when it fails
    QString labelEnglish; ///< as Gate::labelEnglish
};

/// Every gate evaluateGates() gives, in its order, in the language installed.
const std::vector<GateInfo>& gateCatalogue();
/// The entry of this gate name; nullptr for a name that is not a gate.
const GateInfo* gateInfo(const QString& name);

/// Default thresholds; every one can be set.
struct GateThresholds
{
    double minCoverage = 0.70;           ///< share of the 100 equal-area cells reached
    double maxResidualRelative = 0.02;   ///< residual rms as a share of the field…
    std::optional<double> maxResidualNt; ///< …unless given in nT
    double fieldMinNt = 22000.0, fieldMaxNt = 67000.0; ///< Earth's field, unless told otherwise
    double sensorRangeNt = 800000.0;                   ///< ±8 gauss, typical of MEMS magnetometers
    double maxCondition = 3.0;                         ///< of the correction matrix
    double maxCorrelation = 0.98;                      ///< between two fitted parameters
    int minSamples = 100;
};

/// A correction that scales the raw field by less than a third or more than three times (its
/// gain: the cube root of its determinant), with a known field: the collapse onto a huge sphere
/// that fits any small cap, or units off by as much (a guess of µT for counts); sensors are
/// within a few tens of percent of their stated sensitivity. Without a known field the scale is
/// the ellipsoid's own: no gain to judge.
constexpr double kMostGain = 3.0;
/// The gain of a fit with a known field when it lies outside 1/kMostGain … kMostGain; else none.
std::optional<double> implausibleGain(const ScalarFitReport& fit);

/// All gates of a calibration: coverage (share 0–1), the fit, samples used of those recorded.
std::vector<Gate> evaluateGates(const ScalarFitReport& fit, double coverage, int samplesTotal,
                                const GateThresholds& thresholds);

bool allPass(const std::vector<Gate>& gates);
/// The gates for a profile, their texts in English.
QJsonArray gatesToJson(const std::vector<Gate>& gates);
/// The gates as gatesToJson() wrote them (a profile's), their label and hint in the language
/// shown when MagBench wrote them; entries that are not objects are skipped.
std::vector<Gate> gatesFromJson(const QJsonArray& array);

} // namespace magbench
