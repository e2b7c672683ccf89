#pragma once

#include <QString>
#include <QStringList>

#include <optional>

namespace magbench {

/// The unit a field is shown in. Files, profiles and the engine stay in nT; only what a person
/// reads (the window, the CLI's text) is converted.
enum class DisplayUnit { NanoTesla, MicroTesla, MilliGauss };

namespace display {

/// How many of the unit one nT is (1, 0.001, 0.01).
double perNt(DisplayUnit unit);
/// A value in nT, in the unit.
inline double fromNt(double nt, DisplayUnit unit)
{
    return nt * perNt(unit);
}
/// The unit as a person reads it: "nT", "µT", "mG".
QString symbol(DisplayUnit unit);
/// The unit as settings and the command line spell it: "nT", "uT", "mG".
QString key(DisplayUnit unit);
/// "nT", "uT", "µT", "mG" (any case for the letters that allow it); none for anything else.
std::optional<DisplayUnit> parse(const QString& text);
/// The keys parse() takes, for a message: "nT, uT (µT), mG".
QString choices();

} // namespace display
} // namespace magbench
