#include "ReferenceField.h"

#include "WorldMagneticModel.h"
#include "io/Language.h"
#include "io/Limits.h"

#include <QCoreApplication>

#include <cmath>

namespace magbench {
namespace {

// The sources a profile may keep, in English.
const char* const kUnknown = QT_TRANSLATE_NOOP("reference", "unknown");
const char* const kGiven = QT_TRANSLATE_NOOP("reference", "given");
const char* const kNotAbsolute = QT_TRANSLATE_NOOP("reference", "unknown (scale not absolute)");
const char* const kSimulated =
    QT_TRANSLATE_NOOP("reference", "the simulated magnetometer's own field");
const char* const kWmm = QT_TRANSLATE_NOOP("reference", "WMM2025 at %1: F %2 nT, I %3°, D %4°");
const char* const kSimulatorGiven = QT_TRANSLATE_NOOP("reference", "given (the simulator's field)");
const char* const kColumn = QT_TRANSLATE_NOOP("reference", "reference magnetometer, column %1");
const char* const kOperatorGiven =
    QT_TRANSLATE_NOOP("reference", "given by the operator (bench settings)");

} // namespace

QString shownReferenceSource(const QString& english)
{
    return language::shownFromEnglish("reference", english,
                                      {kUnknown, kGiven, kNotAbsolute, kSimulated, kWmm,
                                       kSimulatorGiven, kColumn, kOperatorGiven});
}

QString simulatedReferenceSource()
{
    return QString::fromUtf8(kSimulated);
}

QString notAbsoluteReferenceSource()
{
    return QString::fromUtf8(kNotAbsolute);
}

QString simulatorGivenReferenceSource()
{
    return QString::fromUtf8(kSimulatorGiven);
}

QString operatorGivenReferenceSource()
{
    return QString::fromUtf8(kOperatorGiven);
}

QString columnReferenceSource(const QString& column)
{
    return QString::fromUtf8(kColumn).arg(column);
}

QString wmmDirectory()
{
    const QString env = qEnvironmentVariable("MAGBENCH_WMM_DIR");
    if (!env.isEmpty())
        return env;
    return QCoreApplication::applicationDirPath() + QStringLiteral("/../share/magbench/wmm");
}

std::optional<ReferenceField> resolveReference(const QString& spec, QString* error)
{
    if (spec == QLatin1String("auto"))
        return ReferenceField{std::nullopt, QString::fromUtf8(kUnknown)};
    if (spec.startsWith(QLatin1String("wmm:"))) {
        const auto query = WorldMagneticModel::parseQuery(spec.mid(4), error);
        if (!query)
            return std::nullopt;
        const WorldMagneticModel wmm(wmmDirectory());
        const auto f = wmm.field(*query, error);
        if (!f)
            return std::nullopt;
        return ReferenceField{f->total, QString::fromUtf8(kWmm)
                                            .arg(spec.mid(4))
                                            .arg(f->total, 0, 'f', 1)
                                            .arg(f->inclination, 0, 'f', 2)
                                            .arg(f->declination, 0, 'f', 2)};
    }
    bool ok = false;
    const double nt = spec.toDouble(&ok);
    if (ok && std::isfinite(nt) && nt > 0.0 && nt <= limits::kMaxFieldNt)
        return ReferenceField{nt, QString::fromUtf8(kGiven)};
    if (ok && std::isfinite(nt) && nt > 0.0) {
        if (error)
            *error = QCoreApplication::translate(
                         "reference", "%1 nT is no magnetometer's field (at most %2 nT, 100 gauss)")
                         .arg(spec)
                         .arg(limits::kMaxFieldNt, 0, 'g', 3);
        return std::nullopt;
    }
    if (error)
        *error = QCoreApplication::translate(
                     "reference", "\"%1\": give a field in nT, auto, or wmm:LAT,LON,ALT_M,DATE")
                     .arg(spec);
    return std::nullopt;
}

QString BenchReference::spec() const
{
    switch (kind) {
    case Kind::Fitted:
        return QStringLiteral("auto");
    case Kind::Value:
        return QString::number(valueNt, 'g', 12);
    case Kind::Wmm:
        return QStringLiteral("wmm:%1,%2,%3,%4")
            .arg(latitude, 0, 'g', 10)
            .arg(longitude, 0, 'g', 10)
            .arg(altitudeM, 0, 'g', 10)
            .arg((date.isValid() ? date : QDate::currentDate()).toString(Qt::ISODate));
    }
    return QStringLiteral("auto");
}

} // namespace magbench
