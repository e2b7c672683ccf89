#include "DisplayUnits.h"

namespace magbench::display {

double perNt(DisplayUnit unit)
{
    switch (unit) {
    case DisplayUnit::MicroTesla:
        return 1e-3;
    case DisplayUnit::MilliGauss:
        return 1e-2; // 1 mG = 100 nT
    case DisplayUnit::NanoTesla:
        break;
    }
    return 1.0;
}

QString symbol(DisplayUnit unit)
{
    switch (unit) {
    case DisplayUnit::MicroTesla:
        return QStringLiteral("µT");
    case DisplayUnit::MilliGauss:
        return QStringLiteral("mG");
    case DisplayUnit::NanoTesla:
        break;
    }
    return QStringLiteral("nT");
}

QString key(DisplayUnit unit)
{
    return unit == DisplayUnit::MicroTesla ? QStringLiteral("uT") : symbol(unit);
}

std::optional<DisplayUnit> parse(const QString& text)
{
    const QString t = text.trimmed();
    if (t.compare(QLatin1String("nT"), Qt::CaseInsensitive) == 0)
        return DisplayUnit::NanoTesla;
    if (t.compare(QLatin1String("uT"), Qt::CaseInsensitive) == 0 || t == QStringLiteral("µT") ||
        t == QStringLiteral("μT"))
        return DisplayUnit::MicroTesla;
    if (t == QLatin1String("mG") || t == QLatin1String("mgauss"))
        return DisplayUnit::MilliGauss;
    return std::nullopt;
}

QString choices()
{
    return QStringLiteral("nT, uT (µT), mG");
}

} // namespace magbench::display
