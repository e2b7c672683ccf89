#include "ParameterText.h"

#include "ParameterAssessment.h"

#include <QCoreApplication>
#include <QHash>
#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace magbench {
namespace {

QString number(double v, int precision)
{
    return std::isfinite(v) ? QString::number(v, 'g', precision) : QStringLiteral("—");
}

/// A σ to two significant digits, without an exponent where none is needed.
QString sigmaText(double v)
{
    if (!std::isfinite(v))
        return QStringLiteral("—");
    const double a = std::abs(v);
    if (a >= 1e-4 && a < 1e6)
        return QString::number(v, 'f',
                               std::max(0, 1 - static_cast<int>(std::floor(std::log10(a)))));
    return QString::number(v, 'g', 2);
}

bool isAngle(const QString& name)
{
    return name.endsWith("_rad") || name == "alpha" || name == "beta" || name == "gamma";
}

} // namespace

ParameterQuantity parameterQuantity(const QString& name)
{
    if (isAngle(name))
        return {180.0 / M_PI, QStringLiteral("°")};
    if (name.endsWith(QLatin1String("_nT")))
        return {1.0, QStringLiteral("nT")};
    return {1.0, QString()};
}

QString parameterLabel(const QString& name)
{
    const QString symbol = parameterSymbol(name);
    const QString meaning = parameterMeaning(name);
    return meaning.isEmpty() ? symbol : QStringLiteral("%1 — %2").arg(symbol, meaning);
}

ParameterFigures parameterFigures(const QString& name, double value, double sigma)
{
    return parameterFigures(name, value, sigma, AngleText::Radians);
}

ParameterFigures parameterFigures(const QString& name, double value, double sigma, AngleText angles)
{
    const bool angle = isAngle(name);
    const bool field = name.endsWith("_nT");
    const bool scale = !angle && !field && (name.startsWith('k') || name.startsWith('s'));
    // A σ that is not a number prints as "—" alone, without a unit.
    const auto sigmaIn = [](double v, const char* unit) {
        return std::isfinite(v) ? sigmaText(v) + QString::fromUtf8(unit) : QStringLiteral("—");
    };
    if (angle) {
        constexpr double degrees = 180.0 / std::numbers::pi;
        if (angles == AngleText::Degrees) {
            // 0.00001° is 0.036″, finer than any σ a bench gives.
            const double sd = sigma * degrees;
            return {QString::number(value * degrees, 'f', 5) + QStringLiteral("°"),
                    std::abs(sd) < 1.0 ? sigmaIn(sd * 3600.0, "″") : sigmaIn(sd, "°")};
        }
        return {QString::number(value, 'f', 7) + " rad", sigmaIn(sigma * degrees * 3600.0, "″")};
    }
    if (field)
        return {QString::number(value, 'f', 2) + " nT", sigmaIn(sigma, " nT")};
    if (scale)
        return {QString::number(value, 'f', 7), sigmaIn(sigma / std::abs(value) * 1e6, " ppm")};
    // Matrix entries ("m11" … "m33") are unitless like scales, but near 0 off the diagonal: σ as
    // is.
    const bool matrix =
        name.size() == 3 && name.startsWith('m') && name[1].isDigit() && name[2].isDigit();
    if (matrix)
        return {QString::number(value, 'f', 7), sigmaIn(sigma, "")};
    return {QString::number(value, 'g', 8), sigmaIn(sigma, "")};
}

QString valueWithSigma(const QString& name, double value, double sigma)
{
    const ParameterFigures f = parameterFigures(name, value, sigma);
    return f.value + " ± " + f.sigma;
}

QString parameterSymbol(const QString& name)
{
    static const QHash<QString, QString> known = {
        {"alpha_rad", "α"}, {"beta_rad", "β"}, {"gamma_rad", "γ"}, {"alpha", "α"},
        {"beta", "β"},      {"gamma", "γ"},    {"field_nT", "F"},
    };
    if (known.contains(name))
        return known.value(name);
    // "qx_nT" is the paper's Qx; "kx" and "m12" are as the paper and the model write them.
    if (name.size() == 5 && name.startsWith('q') && name.endsWith("_nT"))
        return QStringLiteral("Q") + name[1];
    return name;
}

QString parameterMeaning(const QString& name)
{
    static const QHash<QString, const char*> known = {
        {"alpha_rad", QT_TRANSLATE_NOOP("parameters", "axis angle α: y axis towards z")},
        {"beta_rad", QT_TRANSLATE_NOOP("parameters", "axis angle β: x axis out of plane xoz")},
        {"gamma_rad", QT_TRANSLATE_NOOP("parameters", "axis angle γ: x axis out of plane xoy")},
        {"field_nT", QT_TRANSLATE_NOOP("parameters", "field magnitude")},
    };
    if (known.contains(name))
        return QCoreApplication::translate("parameters", known.value(name));
    const QString axis = name.size() >= 2 ? name.mid(1, 1) : QString();
    if (name.startsWith('k'))
        return QCoreApplication::translate("parameters", "scale factor, %1 axis").arg(axis);
    if (name.startsWith('q') && name.endsWith("_nT"))
        return QCoreApplication::translate("parameters", "offset (hard iron), %1 axis").arg(axis);
    if (name.size() == 3 && name.startsWith('m'))
        return QCoreApplication::translate("parameters", "correction matrix, row %1 column %2")
            .arg(name[1])
            .arg(name[2]);
    return QString();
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
    f.poorlyDetermined = a.poorlyDeterminedNames();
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
    for (const QJsonValue& v : q.value("poorly_determined").toArray())
        f.poorlyDetermined << v.toString().section(QStringLiteral(" ("), 0, 0);
    return f;
}

QStringList verdictLines(const VerdictFacts& f)
{
    const bool ranked = f.rank >= 0;
    // With the rank, "%1 of %2" come first; the other numbers follow.
    const auto withRank = [&](const QString& text) {
        return ranked ? text.arg(f.rank).arg(f.freeCount) : text;
    };
    QStringList lines;
    if (f.wellDetermined) {
        lines << withRank(ranked ? QCoreApplication::translate(
                                       "parameters",
                                       "identifiable: yes (rank %1 of %2, largest correlation %3)")
                                 : QCoreApplication::translate(
                                       "parameters", "identifiable: yes (largest correlation %1)"))
                     .arg(number(f.maxAbsCorrelation, 4));
        return lines;
    }
    if (f.identifiable && !f.poorlyDetermined.isEmpty())
        lines << withRank(ranked ? QCoreApplication::translate(
                                       "parameters",
                                       "identifiable: yes (rank %1 of %2, largest correlation %3), "
                                       "but the orientations covered cannot pin down %4")
                                 : QCoreApplication::translate(
                                       "parameters",
                                       "identifiable: yes (largest correlation %1), but the "
                                       "orientations covered cannot pin down %2"))
                     .arg(number(f.maxAbsCorrelation, 4),
                          f.poorlyDetermined.size() <= 3
                              ? f.poorlyDetermined.join(QStringLiteral(", "))
                              : QCoreApplication::translate("parameters",
                                                            "%1 parameters (marked in the table)")
                                    .arg(f.poorlyDetermined.size()));
    else if (f.identifiable)
        lines << withRank(ranked ? QCoreApplication::translate(
                                       "parameters",
                                       "identifiable: barely (rank %1 of %2, largest correlation "
                                       "%3; mind the large σ)")
                                 : QCoreApplication::translate(
                                       "parameters",
                                       "identifiable: barely (largest correlation %1; mind the "
                                       "large σ)"))
                     .arg(QString::number(f.maxAbsCorrelation, 'f', 6));
    else if (f.undeterminedBySigma)
        lines << withRank(ranked ? QCoreApplication::translate(
                                       "parameters",
                                       "identifiable: NO (rank %1 of %2, but with σ too large to "
                                       "mean anything); undetermined: %3")
                                 : QCoreApplication::translate(
                                       "parameters",
                                       "identifiable: NO (but with σ too large to mean anything); "
                                       "undetermined: %1"))
                     .arg(f.undetermined.join(", "));
    else
        lines << withRank(ranked ? QCoreApplication::translate(
                                       "parameters",
                                       "identifiable: NO (rank %1 of %2); undetermined: %3")
                                 : QCoreApplication::translate(
                                       "parameters", "identifiable: NO; undetermined: %1"))
                     .arg(f.undetermined.join(", "));
    if (!f.advice.isEmpty())
        lines << QCoreApplication::translate("parameters", "advice: %1").arg(f.advice);
    return lines;
}

} // namespace magbench
