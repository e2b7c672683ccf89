#include "ParameterText.h"

#include "ParameterAssessment.h"

#include <QJsonArray>

#include <cmath>
#include <numbers>

namespace magbench {
namespace {

QString number(double v, int precision)
{
    return std::isfinite(v) ? QString::number(v, 'g', precision) : QStringLiteral("—");
}

} // namespace

ParameterFigures parameterFigures(const QString& name, double value, double sigma)
{
    const bool angle =
        name.endsWith("_rad") || name == "alpha" || name == "beta" || name == "gamma";
    const bool field = name.endsWith("_nT");
    const bool scale = !angle && !field && (name.startsWith('k') || name.startsWith('s'));
    if (angle) {
        constexpr double arcsec = 180.0 / std::numbers::pi * 3600.0;
        return {QString::number(value, 'f', 7) + " rad", number(sigma * arcsec, 2) + "″"};
    }
    if (field)
        return {QString::number(value, 'f', 2) + " nT", number(sigma, 2) + " nT"};
    if (scale)
        return {QString::number(value, 'f', 7), number(sigma / std::abs(value) * 1e6, 2) + " ppm"};
    return {QString::number(value, 'g', 8), number(sigma, 2)};
}

QString valueWithSigma(const QString& name, double value, double sigma)
{
    const ParameterFigures f = parameterFigures(name, value, sigma);
    return f.value + " ± " + f.sigma;
}

VerdictFacts VerdictFacts::of(const ParameterAssessment& a)
{
    VerdictFacts f;
    f.identifiable = a.identifiability.identifiable;
    f.wellDetermined = a.wellDetermined;
    f.rank = a.identifiability.rank;
    f.freeCount = a.identifiability.freeCount;
    f.maxAbsCorrelation = a.maxAbsCorrelation;
    f.undetermined = a.undeterminedNames;
    f.undeterminedBySigma = a.undeterminedBySigma;
    f.advice = a.advice;
    return f;
}

VerdictFacts VerdictFacts::fromQuality(const QJsonObject& q)
{
    VerdictFacts f;
    f.identifiable = q.value("identifiable").toBool();
    f.wellDetermined = q.value("well_determined").toBool();
    f.maxAbsCorrelation = q.value("max_abs_correlation").toDouble(std::nan(""));
    for (const QJsonValue& v : q.value("undetermined").toArray())
        f.undetermined << v.toString();
    return f;
}

QStringList verdictLines(const VerdictFacts& f)
{
    const QString rank = f.rank >= 0 ? QStringLiteral("rank %1 of %2").arg(f.rank).arg(f.freeCount)
                                     : QString();
    const QString sep = rank.isEmpty() ? QString() : QStringLiteral(", ");
    QStringList lines;
    if (f.wellDetermined) {
        lines << QStringLiteral("identifiable: yes (%1%2largest correlation %3)")
                     .arg(rank, sep, number(f.maxAbsCorrelation, 4));
        return lines;
    }
    if (f.identifiable)
        lines << QStringLiteral("identifiable: barely (%1%2largest correlation %3; mind the large "
                                "σ)")
                     .arg(rank, sep, QString::number(f.maxAbsCorrelation, 'f', 6));
    else {
        const QString why =
            rank + (f.undeterminedBySigma ? sep + QStringLiteral("but with σ too large to mean "
                                                                 "anything")
                                          : QString());
        lines << QStringLiteral("identifiable: NO%1; undetermined: %2")
                     .arg(why.isEmpty() ? QString() : QStringLiteral(" (") + why + ")",
                          f.undetermined.join(", "));
    }
    if (!f.advice.isEmpty())
        lines << QStringLiteral("advice: ") + f.advice;
    return lines;
}

} // namespace magbench
