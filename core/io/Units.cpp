#include "Units.h"

#include "Limits.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace magbench {

std::vector<Eigen::Vector3d> InputUnits::toNt(const std::vector<Eigen::Vector3d>& raw) const
{
    std::vector<Eigen::Vector3d> out;
    out.reserve(raw.size());
    for (const auto& y : raw)
        out.push_back(y * ntPerUnit);
    return out;
}

namespace units {

namespace {

/// The units a spec names, or "auto" as nullopt with no error; a message when it names none.
std::optional<InputUnits> named(const QString& spec, QString* error)
{
    if (error)
        error->clear();
    const QString s = spec.trimmed();
    if (s.compare("auto", Qt::CaseInsensitive) == 0 || s.isEmpty())
        return std::nullopt;
    if (s == "nT")
        return InputUnits{"nT", 1.0, false, {}};
    if (s == "uT" || s == QStringLiteral("µT"))
        return InputUnits{"uT", 1000.0, false, {}};
    if (s.compare("gauss", Qt::CaseInsensitive) == 0 || s == "G")
        return InputUnits{"gauss", 100000.0, false, {}};
    QString why = QCoreApplication::translate(
                      "units", "units \"%1\": use nT, uT, gauss, counts:NT_PER_COUNT or auto")
                      .arg(spec);
    if (s.startsWith("counts:")) {
        bool ok = false;
        const double perCount = s.mid(7).toDouble(&ok);
        if (ok && perCount >= limits::kMinNtPerUnit && perCount <= limits::kMaxNtPerUnit)
            return InputUnits{s, perCount, false, {}};
        if (ok && std::isfinite(perCount))
            why =
                QCoreApplication::translate("units", "units \"%1\": a count of %2 nT is no "
                                                     "magnetometer's (give %3 to %4 nT per count)")
                    .arg(spec, s.mid(7))
                    .arg(limits::kMinNtPerUnit)
                    .arg(limits::kMaxNtPerUnit, 0, 'g', 3);
    }
    if (error)
        *error = why;
    return std::nullopt;
}

} // namespace

bool valid(const QString& spec, QString* error)
{
    QString why;
    named(spec, &why);
    if (error)
        *error = why;
    return why.isEmpty();
}

std::optional<InputUnits> parse(const QString& spec, const std::vector<Eigen::Vector3d>& raw,
                                QString* error)
{
    QString why;
    if (auto u = named(spec, &why))
        return u;
    if (why.isEmpty())
        return guess(raw, error);
    if (error)
        *error = why;
    return std::nullopt;
}

std::optional<double> medianMagnitude(const std::vector<Eigen::Vector3d>& samples)
{
    if (samples.empty())
        return std::nullopt;
    std::vector<double> m;
    m.reserve(samples.size());
    for (const auto& y : samples)
        m.push_back(y.stableNorm()); // 1e-300 · a field is not 0
    std::nth_element(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(m.size() / 2), m.end());
    return m[m.size() / 2];
}

QString implausibleMagnitude(const QString& source, const InputUnits& units,
                             const std::vector<Eigen::Vector3d>& samplesNt)
{
    const std::optional<double> middle = medianMagnitude(samplesNt);
    if (!middle || (*middle >= limits::kMinMedianNt && *middle <= limits::kMaxMedianNt))
        return {};
    QString text = QCoreApplication::translate("calibration",
                                               "%1: in %2 the median magnitude is %3 nT, which no "
                                               "magnetometer on a bench measures (%4 to %5 nT): "
                                               "the units are wrong; give --units")
                       .arg(source, units.name)
                       .arg(*middle, 0, 'g', 3)
                       .arg(limits::kMinMedianNt)
                       .arg(limits::kMaxMedianNt, 0, 'g', 3);
    if (units.guessed && !units.note.isEmpty())
        text += QStringLiteral(" (") + units.note + QLatin1Char(')');
    return text;
}

std::optional<InputUnits> guess(const std::vector<Eigen::Vector3d>& raw, QString* error)
{
    const std::optional<double> middle = medianMagnitude(raw);
    if (!middle) {
        if (error)
            *error = QCoreApplication::translate("units", "no samples to guess the units from");
        return std::nullopt;
    }
    const double median = *middle;
    // Earth's field is 0.22–0.67 gauss = 22–67 µT = 22 000–67 000 nT; hard iron can add a few
    // times that, so the decades between the ranges decide.
    InputUnits u;
    if (median >= 5000.0)
        u = {"nT", 1.0, true, {}};
    else if (median >= 5.0)
        u = {"uT", 1000.0, true, {}};
    else if (median >= 0.05)
        u = {"gauss", 100000.0, true, {}};
    else {
        if (error)
            *error = QCoreApplication::translate(
                         "units", "cannot guess the units (median magnitude %1): give --units")
                         .arg(median, 0, 'g', 3);
        return std::nullopt;
    }
    u.note = QCoreApplication::translate("units", "units guessed as %1 from the median raw "
                                                  "magnitude %2; give --units if that is wrong")
                 .arg(u.name)
                 .arg(median, 0, 'g', 4);
    return u;
}

} // namespace units
} // namespace magbench
