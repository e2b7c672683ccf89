#include "WorldMagneticModel.h"

#include "io/OutputGuard.h"

#include <GeographicLib/MagneticModel.hpp>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QStringList>
#include <QtEndian>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

namespace magbench {
namespace {

bool setError(QString* error, const QString& message)
{
    if (error)
        *error = message;
    return false;
}

QString number(double v)
{
    return QString::number(v, 'g', 10);
}

// Parses one numeric field of a query; `what` names it in the message.
std::optional<double> parseNumber(const QString& text, const char* what, QString* error)
{
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        setError(error, QCoreApplication::translate("wmm", "%1 \"%2\" is not a finite number")
                            .arg(QCoreApplication::translate("wmm", what), text));
        return std::nullopt;
    }
    return v;
}

// GeographicLib sizes its coefficient arrays from the degree and order stored in the .cof file
// before reading them, so a corrupt header could make it allocate gigabytes (or overflow an
// int). Walking the headers first keeps every allocation within the file's size; an absent file
// is left to GeographicLib to report. Returns an empty string when the layout is plausible.
QString checkCoefficientLayout(const QString& path)
{
    if (const QString why = inputRefusal(path); !why.isEmpty())
        return why;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    constexpr qint64 idLength = 8;
    constexpr int maxDegree = 5000; // EMM2017, the largest GeographicLib model, has degree 790
    const qint64 size = file.size();
    qint64 pos = idLength;
    while (pos < size) {
        qint32 nm[2] = {0, 0};
        if (!file.seek(pos) || file.read(reinterpret_cast<char*>(nm), sizeof nm) != sizeof nm)
            return QCoreApplication::translate("wmm", "%1: truncated coefficient header at byte %2")
                .arg(path)
                .arg(pos);
        const qint64 n = qFromLittleEndian(nm[0]);
        const qint64 m = qFromLittleEndian(nm[1]);
        if (!(n >= m && m >= -1 && n <= maxDegree && (n == -1) == (m == -1)))
            return QCoreApplication::translate("wmm",
                                               "%1: corrupt degree and order %2, %3 at byte %4")
                .arg(path)
                .arg(n)
                .arg(m)
                .arg(pos);
        const qint64 cosines = (m + 1) * (2 * n - m + 2) / 2;
        const qint64 sines = cosines - (n + 1);
        const qint64 bytes = qint64(sizeof nm) + 8 * (cosines + std::max<qint64>(sines, 0));
        if (pos + bytes > size)
            return QCoreApplication::translate(
                       "wmm", "%1: truncated, a degree-%2 set at byte %3 needs %4 bytes")
                .arg(path)
                .arg(n)
                .arg(pos)
                .arg(bytes);
        pos += bytes;
    }
    return {};
}

} // namespace

WorldMagneticModel::WorldMagneticModel(const QString& directory, const QString& name)
    : m_directory(directory)
{
    // An empty path would make GeographicLib fall back to its own environment-dependent default
    // directory, and a data set that silently comes from elsewhere is worse than an error.
    if (directory.isEmpty()) {
        m_error =
            QCoreApplication::translate("wmm", "World Magnetic Model: no data directory given");
        return;
    }
    if (!QFileInfo(directory).isDir()) {
        m_error = QCoreApplication::translate("wmm", "World Magnetic Model: %1: no such directory")
                      .arg(directory);
        return;
    }
    const QString layoutError =
        checkCoefficientLayout(QDir(directory).filePath(name + QStringLiteral(".wmm.cof")));
    if (!layoutError.isEmpty()) {
        m_error = QCoreApplication::translate("wmm", "World Magnetic Model: cannot load %1: %2")
                      .arg(name, layoutError);
        return;
    }
    try {
        m_model = std::make_unique<const GeographicLib::MagneticModel>(
            QFile::encodeName(name).toStdString(), QFile::encodeName(directory).toStdString());
    } catch (const std::exception& e) {
        // GeographicErr for missing, truncated or mismatched files; bad_alloc in theory.
        m_error =
            QCoreApplication::translate("wmm", "World Magnetic Model: cannot load %1 from %2: %3")
                .arg(name, QDir::toNativeSeparators(directory), QString::fromLocal8Bit(e.what()));
        return;
    }
    // GeographicLib only warns about these in its command-line tool, so a file without them
    // would leave every date accepted.
    if (!(std::isfinite(m_model->MinTime()) && std::isfinite(m_model->MaxTime()) &&
          std::isfinite(m_model->MinHeight()) && std::isfinite(m_model->MaxHeight()))) {
        m_model.reset();
        m_error = QCoreApplication::translate(
                      "wmm", "World Magnetic Model: %1/%2.wmm lacks MinTime, MaxTime, "
                             "MinHeight or MaxHeight")
                      .arg(directory, name);
    }
}

WorldMagneticModel::~WorldMagneticModel() = default;
WorldMagneticModel::WorldMagneticModel(WorldMagneticModel&&) noexcept = default;
WorldMagneticModel& WorldMagneticModel::operator=(WorldMagneticModel&&) noexcept = default;

bool WorldMagneticModel::isValid() const
{
    return m_model != nullptr;
}

QString WorldMagneticModel::errorString() const
{
    return m_error;
}

QString WorldMagneticModel::directory() const
{
    return m_directory;
}

double WorldMagneticModel::minYear() const
{
    return m_model ? m_model->MinTime() : std::numeric_limits<double>::quiet_NaN();
}

double WorldMagneticModel::maxYear() const
{
    return m_model ? m_model->MaxTime() : std::numeric_limits<double>::quiet_NaN();
}

std::optional<WorldMagneticModel::Field> WorldMagneticModel::field(double latitude,
                                                                   double longitude,
                                                                   double altitude, double year,
                                                                   QString* error) const
{
    if (!m_model) {
        setError(error, m_error);
        return std::nullopt;
    }
    const struct
    {
        const char* name;
        double value;
    } inputs[] = {{QT_TRANSLATE_NOOP("wmm", "latitude"), latitude},
                  {QT_TRANSLATE_NOOP("wmm", "longitude"), longitude},
                  {QT_TRANSLATE_NOOP("wmm", "altitude"), altitude},
                  {QT_TRANSLATE_NOOP("wmm", "date"), year}};
    for (const auto& in : inputs) {
        if (!std::isfinite(in.value)) {
            setError(error,
                     QCoreApplication::translate("wmm", "%1 %2 is not a finite number")
                         .arg(QCoreApplication::translate("wmm", in.name), number(in.value)));
            return std::nullopt;
        }
    }
    if (std::abs(latitude) > 90.0) {
        setError(error,
                 QCoreApplication::translate("wmm", "latitude %1 is outside -90 to 90 degrees")
                     .arg(number(latitude)));
        return std::nullopt;
    }
    // The model is a forecast fitted to data up to its epoch; outside its five years it drifts
    // by far more than its stated error, so a calibration must not use it there.
    if (year < m_model->MinTime() || year > m_model->MaxTime()) {
        setError(error, QCoreApplication::translate(
                            "wmm", "date %1 is outside the validity of the World Magnetic "
                                   "Model, %2 to %3")
                            .arg(number(year), QString::number(m_model->MinTime(), 'f', 1),
                                 QString::number(m_model->MaxTime(), 'f', 1)));
        return std::nullopt;
    }
    if (altitude < m_model->MinHeight() || altitude > m_model->MaxHeight()) {
        setError(error, QCoreApplication::translate(
                            "wmm", "altitude %1 m is outside the World Magnetic Model's range, "
                                   "%2 m to %3 m above the WGS84 ellipsoid")
                            .arg(number(altitude), number(m_model->MinHeight()),
                                 number(m_model->MaxHeight())));
        return std::nullopt;
    }

    Field f;
    try {
        // GeographicLib's frame is east (x), north (y), up (z).
        double bEast = 0.0, bNorth = 0.0, bUp = 0.0;
        (*m_model)(year, latitude, longitude, altitude, bEast, bNorth, bUp);
        GeographicLib::MagneticModel::FieldComponents(bEast, bNorth, bUp, f.horizontal, f.total,
                                                      f.declination, f.inclination);
        f.north = bNorth;
        f.east = bEast;
        f.down = -bUp;
    } catch (const std::exception& e) {
        setError(error, QCoreApplication::translate("wmm", "World Magnetic Model: %1")
                            .arg(QString::fromLocal8Bit(e.what())));
        return std::nullopt;
    }
    if (!(std::isfinite(f.total) && std::isfinite(f.declination) && std::isfinite(f.inclination))) {
        setError(error, QCoreApplication::translate(
                            "wmm", "World Magnetic Model: no finite field at %1, %2, %3 m")
                            .arg(number(latitude), number(longitude), number(altitude)));
        return std::nullopt;
    }
    return f;
}

std::optional<WorldMagneticModel::Field>
WorldMagneticModel::field(double latitude, double longitude, double altitude, const QDate& date,
                          QString* error) const
{
    if (!date.isValid()) {
        setError(error, QCoreApplication::translate("wmm", "invalid date"));
        return std::nullopt;
    }
    QString why;
    auto f = field(latitude, longitude, altitude, decimalYear(date), &why);
    if (!f)
        setError(error, QStringLiteral("%1: %2").arg(date.toString(Qt::ISODate), why));
    return f;
}

std::optional<WorldMagneticModel::Field> WorldMagneticModel::field(const Query& query,
                                                                   QString* error) const
{
    return field(query.latitude, query.longitude, query.altitude, query.year, error);
}

double WorldMagneticModel::decimalYear(const QDate& date)
{
    if (!date.isValid())
        return std::numeric_limits<double>::quiet_NaN();
    return date.year() + double(date.dayOfYear() - 1) / double(date.daysInYear());
}

std::optional<WorldMagneticModel::Query> WorldMagneticModel::parseQuery(const QString& spec,
                                                                        QString* error)
{
    const QStringList parts = spec.split(QLatin1Char(','));
    if (parts.size() != 4) {
        setError(error, QCoreApplication::translate(
                            "wmm", "\"%1\" is not LAT,LON,ALT_M,DATE (4 comma-separated "
                                   "values, DATE as YYYY-MM-DD or a decimal year)")
                            .arg(spec));
        return std::nullopt;
    }
    Query q;
    const auto lat = parseNumber(parts[0].trimmed(), QT_TRANSLATE_NOOP("wmm", "latitude"), error);
    if (!lat)
        return std::nullopt;
    const auto lon = parseNumber(parts[1].trimmed(), QT_TRANSLATE_NOOP("wmm", "longitude"), error);
    if (!lon)
        return std::nullopt;
    const auto alt = parseNumber(parts[2].trimmed(), QT_TRANSLATE_NOOP("wmm", "altitude"), error);
    if (!alt)
        return std::nullopt;
    q.latitude = *lat;
    q.longitude = *lon;
    q.altitude = *alt;

    const QString date = parts[3].trimmed();
    static const QRegularExpression iso(QStringLiteral("^\\d{4}-\\d{2}-\\d{2}$"));
    if (iso.match(date).hasMatch()) {
        const QDate d = QDate::fromString(date, Qt::ISODate);
        if (!d.isValid()) {
            setError(
                error,
                QCoreApplication::translate("wmm", "date \"%1\" is not a calendar date").arg(date));
            return std::nullopt;
        }
        q.year = decimalYear(d);
        return q;
    }
    bool ok = false;
    q.year = date.toDouble(&ok);
    if (!ok || !std::isfinite(q.year)) {
        setError(error, QCoreApplication::translate(
                            "wmm", "date \"%1\" is neither YYYY-MM-DD nor a decimal year")
                            .arg(date));
        return std::nullopt;
    }
    return q;
}

} // namespace magbench
