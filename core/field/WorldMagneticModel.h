#pragma once

#include <QDate>
#include <QString>

#include <memory>
#include <optional>

namespace GeographicLib {
class MagneticModel;
}

namespace magbench {

/// The World Magnetic Model (WMM2025), evaluated by GeographicLib::MagneticModel from the data
/// files in resources/wmm/ (wmm2025.wmm and wmm2025.wmm.cof, made by convert_wmm.py).
///
/// Nothing here throws: a missing or corrupt data file, or a query outside the model's validity
/// (dates 2025.0 to 2030.0, heights −1 km to 850 km, latitudes within ±90°), comes back as an
/// empty result with a message.
class WorldMagneticModel
{
public:
    /// The field at one place and time in the local north-east-down frame (nT, degrees).
    struct Field
    {
        double north = 0.0;       ///< X, towards geographic north (nT)
        double east = 0.0;        ///< Y (nT)
        double down = 0.0;        ///< Z, positive downwards (nT)
        double total = 0.0;       ///< F, the magnitude (nT)
        double horizontal = 0.0;  ///< H (nT)
        double inclination = 0.0; ///< I, positive when the field points below the horizon (deg)
        double declination = 0.0; ///< D, positive east of geographic north (deg)
    };

    /// A place and time: geodetic latitude and longitude (deg), height above the WGS84
    /// ellipsoid (m) and a decimal year.
    struct Query
    {
        double latitude = 0.0;
        double longitude = 0.0;
        double altitude = 0.0;
        double year = 0.0;
    };

    /// Loads `name`.wmm and `name`.wmm.cof from `directory`; check isValid() or any query.
    explicit WorldMagneticModel(const QString& directory,
                                const QString& name = QStringLiteral("wmm2025"));
    ~WorldMagneticModel();
    WorldMagneticModel(WorldMagneticModel&&) noexcept;
    WorldMagneticModel& operator=(WorldMagneticModel&&) noexcept;

    /// True when the data files were read and accepted.
    bool isValid() const;
    /// Why loading failed; empty when isValid().
    QString errorString() const;
    /// The directory the model was loaded from.
    QString directory() const;
    /// First decimal year the model is valid for (from the data file; NaN when not loaded).
    double minYear() const;
    /// Last decimal year the model is valid for, inclusive.
    double maxYear() const;

    /// The field at a latitude and longitude (deg), a height above the ellipsoid (m) and a
    /// decimal year; nothing, with a message in `error`, when the model or the input is unusable.
    std::optional<Field> field(double latitude, double longitude, double altitude, double year,
                               QString* error = nullptr) const;
    /// The same for a calendar date (taken at 00:00 of that day).
    std::optional<Field> field(double latitude, double longitude, double altitude,
                               const QDate& date, QString* error = nullptr) const;
    /// The same for a parsed query.
    std::optional<Field> field(const Query& query, QString* error = nullptr) const;

    /// The decimal year of 00:00 on `date`, as the WMM software counts it: year plus
    /// (day of year − 1) / days in that year. NaN for an invalid date.
    static double decimalYear(const QDate& date);

    /// Parses "LAT,LON,ALT_M,DATE" as given on the command line, where DATE is ISO YYYY-MM-DD
    /// or a decimal year such as 2027.5. Checks the syntax only; field() checks the ranges.
    static std::optional<Query> parseQuery(const QString& spec, QString* error = nullptr);

private:
    std::unique_ptr<const GeographicLib::MagneticModel> m_model;
    QString m_directory;
    QString m_error;
};

} // namespace magbench
