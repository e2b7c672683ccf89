#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>

namespace magbench {

struct ParameterAssessment;

/// A parameter's value and its 1σ as text, each in the parameter's natural unit.
struct ParameterFigures
{
    QString value; ///< "0.0012345 rad", "1.0001234", "123.45 nT"
    QString sigma; ///< "3.2″", "45 ppm", "0.52 nT"; "—" when σ is not finite
};

/// Value and σ in natural units, from the parameter's MagBench name: angles ("alpha", "…_rad")
/// in rad with σ in arcseconds, scales ("k…", "s…") with σ in ppm, fields and offsets ("…_nT")
/// in nT, matrix entries ("m12") to 7 decimals. σ to two significant digits.
ParameterFigures parameterFigures(const QString& name, double value, double sigma);
/// The same as one string, "value ± σ".
QString valueWithSigma(const QString& name, double value, double sigma);

/// How a person reads an angle: in rad (as profiles and the command line keep it) or in degrees.
enum class AngleText { Radians, Degrees };
/// As parameterFigures, with angles in degrees when asked: the value in degrees and σ in
/// arcseconds (in degrees from 1° up), never rad beside arcseconds.
ParameterFigures parameterFigures(const QString& name, double value, double sigma,
                                  AngleText angles);

/// The paper's symbol of a parameter: "α", "β", "γ", "kx", "Qx", "F" …; the name itself when
/// the paper has none (the affine matrix's "m12").
QString parameterSymbol(const QString& name);
/// What a parameter is, in a few words: "axis angle α: y axis towards z", "scale factor, x
/// axis", "offset (hard iron), x axis"; empty when unknown.
QString parameterMeaning(const QString& name);

/// How a parameter is shown as a number on an axis or in a change: the factor from its stored
/// unit (angles, stored in rad, are shown in degrees) and the unit's symbol ("°", "nT", or
/// empty for a ratio).
struct ParameterQuantity
{
    double scale = 1.0;
    QString unit;
};
ParameterQuantity parameterQuantity(const QString& name);
/// "α — axis angle: y axis towards z": the symbol and what it is, for a list or a table.
QString parameterLabel(const QString& name);

/// What an identifiability verdict rests on, from a fit or from a saved profile.
struct VerdictFacts
{
    bool identifiable = false;
    bool wellDetermined = false;
    int rank = -1, freeCount = -1; ///< -1 when not known (a saved profile keeps no rank)
    double maxAbsCorrelation = 0.0;
    QStringList undetermined;
    bool undeterminedBySigma = false;
    /// Parameters the covered orientations cannot pin down (their names).
    QStringList poorlyDetermined;
    QString advice; ///< empty when not known

    static VerdictFacts of(const ParameterAssessment& a);
    /// From a profile's "quality" object.
    static VerdictFacts fromQuality(const QJsonObject& quality);
};

/// The identifiability verdict and its advice: "identifiable: yes (rank 9 of 9, largest
/// correlation 0.12)", then "advice: …" when the data do not determine everything well.
QStringList verdictLines(const VerdictFacts& facts);

} // namespace magbench
