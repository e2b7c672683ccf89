#include "SensorTypes.h"

#include "SensorTypesData.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace magbench::sensortypes {
namespace {

std::optional<double> positive(const QJsonValue& v)
{
    if (!v.isDouble() || !std::isfinite(v.toDouble()) || !(v.toDouble() > 0.0))
        return std::nullopt;
    return v.toDouble();
}

std::vector<SensorType> parse()
{
    std::vector<SensorType> out;
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray(kSensorTypesJson));
    for (const QJsonValue& v : doc.object().value("types").toArray()) {
        const QJsonObject o = v.toObject();
        SensorType t;
        t.id = o.value("id").toString();
        t.name = o.value("name").toString();
        if (t.id.isEmpty() || t.name.isEmpty())
            continue;
        t.rangeNt = positive(o.value("range_nT"));
        t.resolutionNt = positive(o.value("resolution_nT"));
        t.noiseNt = positive(o.value("noise_nT"));
        t.setting = o.value("setting").toString();
        t.source = o.value("source").toString();
        t.url = o.value("url").toString();
        out.push_back(t);
    }
    return out;
}

QString nt(double v)
{
    return QStringLiteral("%1 nT").arg(v, 0, 'f', 0);
}

} // namespace

const std::vector<SensorType>& catalogue()
{
    static const std::vector<SensorType> types = parse();
    return types;
}

const SensorType* find(const QString& id)
{
    for (const SensorType& t : catalogue()) {
        if (t.id.compare(id.trimmed(), Qt::CaseInsensitive) == 0)
            return &t;
    }
    return nullptr;
}

QStringList ids()
{
    QStringList out;
    for (const SensorType& t : catalogue())
        out << t.id;
    return out;
}

QString genericBasis()
{
    return QCoreApplication::translate("sensortypes",
                                       "generic gates (no sensor type given: any magnetometer)");
}

GateThresholds thresholdsFor(const SensorType& type, const GateThresholds& generic,
                             std::optional<double> userRangeNt, QString* basis)
{
    GateThresholds g = generic;
    QStringList said;
    const std::optional<double> range = type.rangeNt ? type.rangeNt : userRangeNt;
    if (range) {
        g.sensorRangeNt = kOffsetShareOfRange * *range;
        g.fieldMaxNt = std::min(g.fieldMaxNt, *range);
        said << QCoreApplication::translate("sensortypes",
                                            "largest offset ≤ %1 % of its ±%2 range, the field "
                                            "within it")
                    .arg(kOffsetShareOfRange * 100.0, 0, 'f', 0)
                    .arg(nt(*range));
    } else {
        said << QCoreApplication::translate("sensortypes", "offset gate generic (range not known)");
    }
    if (type.noiseNt || type.resolutionNt) {
        const double floor = std::max(kResidualPerNoise * type.noiseNt.value_or(0.0),
                                      kResidualPerStep * type.resolutionNt.value_or(0.0));
        g.maxResidualNt = floor;
        said << QCoreApplication::translate("sensortypes",
                                            "residual rms ≤ %1 (%2 × its noise of %3)")
                    .arg(nt(floor))
                    .arg(kResidualPerNoise, 0, 'f', 0)
                    .arg(type.noiseNt ? nt(*type.noiseNt) : QStringLiteral("—"));
    } else {
        said << QCoreApplication::translate("sensortypes",
                                            "residual gate generic (noise not known)");
    }
    if (basis)
        *basis = QCoreApplication::translate("sensortypes", "gates of the %1: %2")
                     .arg(type.name, said.join(QStringLiteral("; ")));
    return g;
}

} // namespace magbench::sensortypes
