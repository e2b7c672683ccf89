#include "device/AutopilotParams.h"

#include <Eigen/LU>

#include <QCoreApplication>

#include <cmath>

namespace magbench::autopilot {

namespace {
const char* const kAxes[3] = {"X", "Y", "Z"};
} // namespace

QString key(Autopilot a)
{
    return a == Autopilot::ArduPilot ? QStringLiteral("ardupilot") : QStringLiteral("px4");
}

std::optional<Autopilot> fromKey(const QString& key)
{
    if (key == QLatin1String("ardupilot"))
        return Autopilot::ArduPilot;
    if (key == QLatin1String("px4"))
        return Autopilot::Px4;
    return std::nullopt;
}

QString displayName(Autopilot a)
{
    return a == Autopilot::ArduPilot ? QStringLiteral("ArduPilot") : QStringLiteral("PX4");
}

QString arduPilotName(const char* base, int compass, const char* axis)
{
    const QString n = compass <= 1 ? QString() : QString::number(compass);
    QString name = QStringLiteral("COMPASS_") + QLatin1String(base) + n;
    if (axis)
        name += QLatin1Char('_') + QLatin1String(axis);
    return name;
}

QString px4Name(int instance, const char* suffix)
{
    return QStringLiteral("CAL_MAG%1_").arg(instance) + QLatin1String(suffix);
}

QString deviceIdParameter(Autopilot a, int compass)
{
    return a == Autopilot::ArduPilot ? arduPilotName("DEV_ID", compass)
                                     : px4Name(compass - 1, "ID");
}

QStringList correctionParameters(Autopilot a, int compass)
{
    QStringList names;
    if (a == Autopilot::ArduPilot) {
        for (const char* base : {"OFS", "DIA", "ODI"})
            for (const char* axis : kAxes)
                names << arduPilotName(base, compass, axis);
        names << arduPilotName("SCALE", compass);
    } else {
        for (const char* suffix :
             {"XOFF", "YOFF", "ZOFF", "XSCALE", "YSCALE", "ZSCALE", "XODIAG", "YODIAG", "ZODIAG"})
            names << px4Name(compass - 1, suffix);
    }
    return names;
}

std::optional<AffineModel> vehicleCorrection(Autopilot a, int compass,
                                             const std::map<QString, double>& values,
                                             std::optional<std::uint32_t> deviceId, QString* why)
{
    const QStringList names = correctionParameters(a, compass);
    double v[10] = {};
    for (int i = 0; i < names.size(); ++i) {
        const auto it = values.find(names[i]);
        if (it == values.end()) {
            if (why)
                *why =
                    QCoreApplication::translate("vehicle", "the vehicle has no %1").arg(names[i]);
            return std::nullopt;
        }
        v[i] = it->second;
        if (!std::isfinite(v[i])) {
            if (why)
                *why = QCoreApplication::translate("vehicle", "%1 is not a number (%2)")
                           .arg(names[i])
                           .arg(v[i]);
            return std::nullopt;
        }
    }
    Eigen::Matrix3d m;
    Eigen::Vector3d o;
    if (a == Autopilot::ArduPilot) {
        Eigen::Vector3d dia(v[3], v[4], v[5]);
        if (dia.isZero())
            dia.setOnes(); // AP_Compass_Backend::correct_field
        m << dia[0], v[6], v[7], v[6], dia[1], v[8], v[7], v[8], dia[2];
        const double s = v[9];
        if (s >= kArduScaleMin && s <= kArduScaleMax)
            m *= s;
        o = -Eigen::Vector3d(v[0], v[1], v[2]) * kNtPerMgauss; // added: B = M·(raw + OFS)
    } else {
        const auto id = values.find(deviceIdParameter(a, compass));
        const bool bound =
            deviceId && id != values.end() && std::isfinite(id->second) &&
            static_cast<std::uint32_t>(static_cast<std::int64_t>(id->second)) == *deviceId;
        m << v[3], v[6], v[7], v[6], v[4], v[8], v[7], v[8], v[5];
        o = Eigen::Vector3d(v[0], v[1], v[2]) * kNtPerGauss;
        if (!bound) { // PX4 applies CAL_MAGn only to the sensor whose id it holds
            m.setIdentity();
            o.setZero();
        }
    }
    const double det = m.determinant();
    if (!std::isfinite(det) || std::abs(det) < 1e-9) {
        if (why)
            *why =
                QCoreApplication::translate("vehicle", "the vehicle's compass matrix is singular");
        return std::nullopt;
    }
    return AffineModel(m, o);
}

} // namespace magbench::autopilot
