#include "BenchSettings.h"

#include <algorithm>

#include "HistorySettingsBox.h"

#include "calibration/SensorTypes.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QVBoxLayout>

#include <cmath>

#include "analysis/QualityGates.h"
#include "history/SessionStore.h"

namespace magbench {
BenchSettings BenchSettings::load()
{
    QSettings s;
    BenchSettings b;
    const QString kind = s.value("bench/reference", "fitted").toString();
    b.reference.kind = kind == QLatin1String("value") ? BenchReference::Kind::Value
                       : kind == QLatin1String("wmm") ? BenchReference::Kind::Wmm
                                                      : BenchReference::Kind::Fitted;
    b.reference.valueNt = s.value("bench/referenceNt", 50000.0).toDouble();
    b.reference.latitude = s.value("bench/latitude", 0.0).toDouble();
    b.reference.longitude = s.value("bench/longitude", 0.0).toDouble();
    b.reference.altitudeM = s.value("bench/altitudeM", 0.0).toDouble();
    b.reference.date = QDate::fromString(s.value("bench/date").toString(), Qt::ISODate);
    b.units = s.value("bench/units", b.units).toString();
    b.sound = s.value("bench/sound", true).toBool();
    b.sessionsDir = s.value("bench/sessionsDir", SessionStore::defaultRoot()).toString();
    b.sessionsLimitMb = s.value("bench/sessionsLimitMb", b.sessionsLimitMb).toInt();
    b.lineProfileDir =
        s.value("bench/line/profileDir",
                QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/profiles")
            .toString();
    b.linePolicy.certificate = s.value("bench/line/certificate", false).toBool();
    b.linePolicy.certificateDir = s.value("bench/line/certificateDir").toString();
    b.linePolicy.writeDevice = s.value("bench/line/writeDevice", false).toBool();
    b.decisionRule = decisionrule::fromName(s.value("bench/decisionRule").toString())
                         .value_or(DecisionRule::Simple);
    b.history = BenchHistorySettings::load();
    b.sensorType = s.value("bench/sensorType").toString();
    if (!b.sensorType.isEmpty() && !sensortypes::find(b.sensorType))
        b.sensorType.clear(); // a type this MagBench does not know: the generic gates, named so
    b.sensorRangeNt = s.value("bench/sensorRangeNt", 0.0).toDouble();
    b.mavlinkSystemId = std::clamp(s.value("bench/mavlinkSystemId", 255).toInt(), 1, 255);
    return b;
}

GateThresholds BenchSettings::gates(const GateThresholds& generic, QString* basis) const
{
    *basis = sensortypes::genericBasis();
    const SensorType* type = sensortypes::find(sensorType);
    if (!type)
        return generic;
    const std::optional<double> range =
        sensorRangeNt > 0.0 ? std::optional<double>(sensorRangeNt) : std::nullopt;
    if (!type->rangeNt && !range)
        return generic;
    return sensortypes::thresholdsFor(*type, generic, range, basis);
}

void BenchSettings::save() const
{
    QSettings s;
    s.setValue("bench/reference", reference.kind == BenchReference::Kind::Value ? "value"
                                  : reference.kind == BenchReference::Kind::Wmm ? "wmm"
                                                                                : "fitted");
    s.setValue("bench/referenceNt", reference.valueNt);
    s.setValue("bench/latitude", reference.latitude);
    s.setValue("bench/longitude", reference.longitude);
    s.setValue("bench/altitudeM", reference.altitudeM);
    s.setValue("bench/date",
               reference.date.isValid() ? reference.date.toString(Qt::ISODate) : QString());
    s.setValue("bench/units", units);
    s.setValue("bench/sound", sound);
    s.setValue("bench/sessionsDir", sessionsDir);
    s.setValue("bench/sessionsLimitMb", sessionsLimitMb);
    s.setValue("bench/line/profileDir", lineProfileDir);
    s.setValue("bench/line/certificate", linePolicy.certificate);
    s.setValue("bench/line/certificateDir", linePolicy.certificateDir);
    s.setValue("bench/line/writeDevice", linePolicy.writeDevice);
    s.setValue("bench/decisionRule", decisionrule::name(decisionRule));
    history.save();
    s.setValue("bench/sensorType", sensorType);
    s.setValue("bench/sensorRangeNt", sensorRangeNt);
    s.setValue("bench/mavlinkSystemId", mavlinkSystemId);
}

std::optional<ReferenceField> BenchSettings::resolve(QString* error) const
{
    // What was typed is what is used, or refused with the range: never clamped.
    const auto outside = [error](const QString& what, double v, double lo, double hi,
                                 const QString& unit) {
        *error = QObject::tr("%1 %2%3 is outside %4 to %5%3")
                     .arg(what)
                     .arg(v, 0, 'g', 10)
                     .arg(unit)
                     .arg(lo, 0, 'g', 10)
                     .arg(hi, 0, 'g', 10);
        return std::nullopt;
    };
    if (reference.kind == BenchReference::Kind::Wmm) {
        if (!(std::abs(reference.latitude) <= 90.0))
            return outside(QObject::tr("latitude"), reference.latitude, -90.0, 90.0, "°");
        if (!(std::abs(reference.longitude) <= 180.0))
            return outside(QObject::tr("longitude"), reference.longitude, -180.0, 180.0, "°");
        if (!(reference.altitudeM >= -1000.0 && reference.altitudeM <= 850000.0))
            return outside(QObject::tr("altitude"), reference.altitudeM, -1000.0, 850000.0,
                           QObject::tr(" m"));
    }
    const GateThresholds gates;
    if (reference.kind == BenchReference::Kind::Value &&
        !(reference.valueNt >= gates.fieldMinNt && reference.valueNt <= gates.fieldMaxNt)) {
        *error = QObject::tr("a known field of %1 nT is outside the field-magnitude gate's %2 to "
                             "%3 nT: every calibration to it would fail")
                     .arg(reference.valueNt, 0, 'f', 0)
                     .arg(gates.fieldMinNt, 0, 'f', 0)
                     .arg(gates.fieldMaxNt, 0, 'f', 0);
        return std::nullopt;
    }
    if (sessionsLimitMb < 0) {
        *error = QObject::tr("the sessions folder's limit must not be negative");
        return std::nullopt;
    }
    auto r = resolveReference(reference.spec(), error);
    if (r && reference.kind == BenchReference::Kind::Value)
        r->source = operatorGivenReferenceSource(); // English in the profile, translated when shown
    if (r && reference.kind == BenchReference::Kind::Fitted)
        r->source.clear();
    return r;
}

QString BenchSettings::describe() const
{
    QString why;
    const auto r = resolve(&why);
    QString ref;
    if (!r)
        ref = QObject::tr("Reference: not usable (%1)").arg(why);
    else if (!r->nt)
        ref = QObject::tr("Reference: none, fitted from the data");
    else if (reference.kind == BenchReference::Kind::Wmm)
        ref = QObject::tr("Reference: %1 nT, WMM2025 at %2°, %3°, %4 m")
                  .arg(*r->nt, 0, 'f', 0)
                  .arg(reference.latitude)
                  .arg(reference.longitude)
                  .arg(reference.altitudeM);
    else
        ref = QObject::tr("Reference: %1 nT, given").arg(*r->nt, 0, 'f', 0);
    // The units as the settings keep them ("nT", "counts:…"), but the word "auto" in the window's
    // language.
    const QString shownUnits = units == QLatin1String("auto") ? QObject::tr("auto") : units;
    return QObject::tr("%1 · units: %2").arg(ref, shownUnits);
}

} // namespace magbench
