#include "device/VehicleCompass.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonDocument>
#include <QRegularExpression>

#include <cmath>

namespace magbench {

namespace {
constexpr char kNotePrefix[] = "# vehicle: "; // notr
} // namespace

QString VehicleCompass::describe() const
{
    const QString what =
        QStringLiteral("%1 %2").arg(autopilot::displayName(autopilot), vehicleType).trimmed();
    if (deviceId == 0)
        return QCoreApplication::translate("vehicle", "%1, compass %2 (device id not known)")
            .arg(what)
            .arg(compass);
    return QCoreApplication::translate("vehicle", "%1, compass %2 (device id %3)")
        .arg(what)
        .arg(compass)
        .arg(deviceId);
}

QJsonObject VehicleCompass::toJson() const
{
    QJsonObject o{{"autopilot", autopilot::key(autopilot)},
                  {"vehicle_type", vehicleType},
                  {"compass", compass},
                  {"device_id", static_cast<double>(deviceId)},
                  {"system_id", systemId}};
    if (!asFoundParameters.empty()) {
        QJsonObject params;
        for (const auto& [name, value] : asFoundParameters)
            params.insert(name, value);
        o.insert("as_found_parameters", params);
    }
    return o;
}

std::optional<VehicleCompass> VehicleCompass::fromJson(const QJsonObject& o, QString* error)
{
    const auto bad = [&](const QString& why) {
        if (error)
            *error = QCoreApplication::translate("vehicle", "the vehicle's compass: %1").arg(why);
        return std::nullopt;
    };
    VehicleCompass v;
    const auto a = autopilot::fromKey(o.value("autopilot").toString());
    if (!a)
        return bad(QCoreApplication::translate("vehicle",
                                               "\"autopilot\" must be \"ardupilot\" or \"px4\""));
    v.autopilot = *a;
    const QJsonValue type = o.value("vehicle_type");
    if (!type.isUndefined() && (!type.isString() || type.toString().size() > 32))
        return bad(QCoreApplication::translate("vehicle", "\"vehicle_type\" is not a short text"));
    v.vehicleType = type.toString();
    for (QChar c : std::as_const(v.vehicleType))
        if (!c.isLetterOrNumber() && c != QLatin1Char(' '))
            return bad(QCoreApplication::translate("vehicle",
                                                   "\"vehicle_type\" holds a character that is "
                                                   "not a letter, digit or space"));
    const double compass = o.value("compass").toDouble(-1);
    if (compass != 1 && compass != 2 && compass != 3)
        return bad(QCoreApplication::translate("vehicle", "\"compass\" must be 1, 2 or 3"));
    v.compass = static_cast<int>(compass);
    const double id = o.value("device_id").toDouble(-1);
    if (!(id >= 0 && id <= 4294967295.0) || id != std::floor(id))
        return bad(QCoreApplication::translate(
            "vehicle", "\"device_id\" must be a whole number from 0 to 4294967295"));
    v.deviceId = static_cast<std::uint32_t>(id);
    const double sys = o.value("system_id").toDouble(-1);
    if (!(sys >= 1 && sys <= 255) || sys != std::floor(sys))
        return bad(
            QCoreApplication::translate("vehicle", "\"system_id\" must be a whole number 1…255"));
    v.systemId = static_cast<int>(sys);
    if (const QJsonValue p = o.value("as_found_parameters"); !p.isUndefined()) {
        const QJsonObject params = p.toObject();
        static const QRegularExpression name(QStringLiteral("^[A-Z0-9_]{1,16}$")); // notr
        if (!p.isObject() || params.size() > 32)
            return bad(QCoreApplication::translate(
                "vehicle", "\"as_found_parameters\" must be an object of at most 32 numbers"));
        for (auto it = params.begin(); it != params.end(); ++it) {
            if (!name.match(it.key()).hasMatch() || !it.value().isDouble() ||
                !std::isfinite(it.value().toDouble()))
                return bad(QCoreApplication::translate(
                               "vehicle", "\"as_found_parameters\": \"%1\" is not a parameter "
                                          "name with a number")
                               .arg(it.key().left(40)));
            v.asFoundParameters[it.key()] = it.value().toDouble();
        }
    }
    return v;
}

QString VehicleCompass::recordingNote() const
{
    return QLatin1String(kNotePrefix + 2) +
           QString::fromUtf8(QJsonDocument(toJson()).toJson(QJsonDocument::Compact));
}

std::optional<VehicleCompass> VehicleCompass::fromRecording(const QString& csvPath, QString* error)
{
    QFile f(csvPath);
    if (!f.open(QIODevice::ReadOnly))
        return std::nullopt; // the recording's own reader says why it cannot be read
    for (int i = 0; i < 64 && !f.atEnd(); ++i) {
        const QByteArray line = f.readLine(4096).trimmed();
        if (!line.startsWith(QByteArrayView(kNotePrefix, sizeof kNotePrefix - 2)))
            continue;
        QJsonParseError parse;
        const QJsonDocument doc = QJsonDocument::fromJson(line.mid(sizeof kNotePrefix - 1), &parse);
        if (!doc.isObject()) {
            if (error)
                *error =
                    QCoreApplication::translate("vehicle", "%1, line %2: the vehicle note does not "
                                                           "read: %3")
                        .arg(csvPath)
                        .arg(i + 1)
                        .arg(parse.errorString());
            return std::nullopt;
        }
        return fromJson(doc.object(), error);
    }
    return std::nullopt;
}

QString vehicleTypeName(int mavType)
{
    switch (mavType) {
    case 1:
        return QStringLiteral("Plane");
    case 2:
    case 3:
    case 4:
    case 13:
    case 14:
    case 15:
        return QStringLiteral("Copter");
    case 10:
    case 11:
        return QStringLiteral("Rover");
    case 12:
        return QStringLiteral("Sub");
    default:
        return QCoreApplication::translate("vehicle", "vehicle");
    }
}

} // namespace magbench
