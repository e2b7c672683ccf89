#pragma once

#include <QDate>
#include <QString>

#include <optional>

namespace magbench {

/// The field magnitude a calibration is fitted to, and where it came from (for the profile and
/// the certificate): a value the operator gave, the World Magnetic Model at a place and date, or
/// nothing (the field is fitted from the data and the absolute scale is unknown).
struct ReferenceField
{
    std::optional<double> nt;
    /// "given", "WMM2025 at …: F … nT, I …°, D …°", "unknown": in English, as a profile keeps
    /// it; shownReferenceSource() for a person.
    QString source;
};

/// A reference's source as a profile keeps it (ReferenceField::source, "unknown (scale not
/// absolute)", "the simulated magnetometer's own field"), in the language shown.
QString shownReferenceSource(const QString& english);

/// "the simulated magnetometer's own field", in English: the source of the simulator's field.
QString simulatedReferenceSource();
/// The other sources a profile keeps, in English: "unknown (scale not absolute)" (the field fitted
/// from the data), "given (the simulator's field)" (magbench-cli demo) and "reference
/// magnetometer, column NAME" (calibrate --field column:NAME), "given by the operator (bench
/// settings)" (the window's bench reference).
QString notAbsoluteReferenceSource();
QString operatorGivenReferenceSource();
QString simulatorGivenReferenceSource();
QString columnReferenceSource(const QString& column);

/// "NT" (a number of nT), "auto" (unknown) or "wmm:LAT,LON,ALT_M,DATE" (WMM2025); a message that
/// names the problem otherwise. The WMM is read from wmmDirectory().
std::optional<ReferenceField> resolveReference(const QString& spec, QString* error);

/// Where the WMM data are: $MAGBENCH_WMM_DIR, else share/magbench/wmm beside the executable's
/// bin/ directory.
QString wmmDirectory();

/// The reference as an operator sets it once for a bench (kept in the settings under "bench/").
struct BenchReference
{
    enum class Kind { Fitted, Value, Wmm };
    Kind kind = Kind::Fitted;
    double valueNt = 50000.0;
    double latitude = 0.0, longitude = 0.0, altitudeM = 0.0;
    QDate date; ///< for the WMM; invalid: the day of the calibration

    /// The spec resolveReference() takes.
    QString spec() const;
};

} // namespace magbench
