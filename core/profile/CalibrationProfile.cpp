#include "CalibrationProfile.h"

#include "calibration/Calibration.h"
#include "io/Units.h"

#include <Eigen/LU>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include <cmath>

namespace magbench {
namespace {

QJsonArray vectorJson(const Eigen::Vector3d& v)
{
    return {v.x(), v.y(), v.z()};
}

bool setError(QString* error, const QString& message)
{
    if (error)
        *error = message;
    return false;
}

bool readVector(const QJsonValue& v, Eigen::Vector3d* out)
{
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 3)
        return false;
    for (int i = 0; i < 3; ++i) {
        if (!a[i].isDouble() || !std::isfinite(a[i].toDouble()))
            return false;
        (*out)[i] = a[i].toDouble();
    }
    return true;
}

} // namespace

CalibrationProfile CalibrationProfile::fromCalibration(const CalibrationResult& r,
                                                       const InputUnits& units,
                                                       const QString& sensorId,
                                                       const QString& referenceSource)
{
    CalibrationProfile p;
    p.sensorId = sensorId;
    p.created = QDateTime::currentDateTimeUtc();
    p.model = scalarmodel::name(r.fit.model);
    p.inputUnits = units.name;
    p.inputNtPerUnit = units.ntPerUnit;
    p.referenceFieldNt = r.fit.fieldNt;
    p.referenceSource = referenceSource;
    p.correction = r.fit.correction;
    const auto& s = r.fit.stats;
    for (int i = 0; i < s.size(); ++i) {
        p.parameterNames << s.names[i];
        p.parameters.push_back(s.values[i]);
        p.sigma.push_back(s.sigma[i]);
    }
    p.correlation = s.correlationJson();
    QJsonObject q;
    q.insert("residual_rms_nT", r.fit.residualRms);
    q.insert("coverage", r.coverage);
    q.insert("samples_used",
             static_cast<int>(std::lround(r.fit.samples * (1.0 - r.fit.downWeightedShare))));
    q.insert("samples_total", r.samplesTotal);
    q.insert("identifiable", s.identifiability.identifiable);
    q.insert("well_determined", s.wellDetermined);
    q.insert("undetermined", QJsonArray::fromStringList(s.undeterminedNames));
    q.insert("max_abs_correlation", s.maxAbsCorrelation);
    q.insert("passed", r.passed);
    q.insert("gates", gatesToJson(r.gates));
    q.insert("model_ladder", r.ladderJson());
    if (r.fit.robustScale > 0.0)
        q.insert("down_weighted_share", r.fit.downWeightedShare);
    p.quality = q;
    return p;
}

Eigen::Vector3d CalibrationProfile::apply(const Eigen::Vector3d& raw) const
{
    return correction.correct(raw * inputNtPerUnit);
}

QJsonObject CalibrationProfile::toJson() const
{
    auto number = [](double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); };
    QJsonObject params, sig;
    for (int i = 0; i < parameterNames.size(); ++i) {
        params.insert(parameterNames[i], number(parameters[i]));
        sig.insert(parameterNames[i], number(sigma[i]));
    }
    QJsonArray rows;
    for (int r = 0; r < 3; ++r)
        rows.append(vectorJson(correction.matrix().row(r).transpose()));
    return {{"format", "magbench-profile"},
            {"version", kVersion},
            {"sensor", QJsonObject{{"id", sensorId}}},
            {"operator", operatorName},
            {"recording", recording},
            {"created", created.toString(Qt::ISODate)},
            {"software", software},
            {"model", model},
            {"units", "nT"},
            {"input_units", QJsonObject{{"name", inputUnits}, {"nT_per_unit", inputNtPerUnit}}},
            {"reference_field_nT", referenceFieldNt},
            {"reference_source", referenceSource},
            {"correction", QJsonObject{{"equation", "B = matrix * (raw_nT - offset_nT)"},
                                       {"offset_nT", vectorJson(correction.offset())},
                                       {"matrix", rows}}},
            {"parameters", params},
            {"uncertainty", sig},
            {"correlation", correlation},
            {"quality", quality}};
}

std::optional<CalibrationProfile> CalibrationProfile::fromJson(const QJsonObject& o, QString* error)
{
    if (o.value("format").toString() != "magbench-profile") {
        setError(error,
                 QStringLiteral("not a MagBench profile (no \"format\": \"magbench-profile\")"));
        return std::nullopt;
    }
    const int version = o.value("version").toInt(-1);
    if (version < 1 || version > kVersion) {
        setError(error, QStringLiteral("profile version %1 is not supported (this MagBench reads "
                                       "version %2)")
                            .arg(version)
                            .arg(kVersion));
        return std::nullopt;
    }
    CalibrationProfile p;
    const QJsonObject c = o.value("correction").toObject();
    Eigen::Vector3d offset;
    if (!readVector(c.value("offset_nT"), &offset)) {
        setError(error, QStringLiteral("correction.offset_nT must be three finite numbers"));
        return std::nullopt;
    }
    const QJsonArray rows = c.value("matrix").toArray();
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r) {
        Eigen::Vector3d row;
        if (rows.size() != 3 || !readVector(rows[r], &row)) {
            setError(error, QStringLiteral("correction.matrix must be 3 rows of 3 finite numbers"));
            return std::nullopt;
        }
        m.row(r) = row.transpose();
    }
    if (!(std::abs(m.determinant()) > 0.0)) {
        setError(error, QStringLiteral("correction.matrix is singular"));
        return std::nullopt;
    }
    p.correction = AffineModel(m, offset);
    const QJsonObject units = o.value("input_units").toObject();
    p.inputUnits = units.value("name").toString("nT");
    p.inputNtPerUnit = units.value("nT_per_unit").toDouble(1.0);
    if (!(p.inputNtPerUnit > 0.0) || !std::isfinite(p.inputNtPerUnit)) {
        setError(error, QStringLiteral("input_units.nT_per_unit must be a positive number"));
        return std::nullopt;
    }
    p.sensorId = o.value("sensor").toObject().value("id").toString();
    // Version 1 had no operator and no recording: they stay empty.
    p.operatorName = o.value("operator").toString();
    p.recording = o.value("recording").toString();
    p.created = QDateTime::fromString(o.value("created").toString(), Qt::ISODate);
    p.model = o.value("model").toString();
    p.referenceFieldNt = o.value("reference_field_nT").toDouble();
    p.referenceSource = o.value("reference_source").toString();
    p.software = o.value("software").toString();
    const QJsonObject params = o.value("parameters").toObject();
    const QJsonObject sig = o.value("uncertainty").toObject();
    for (auto it = params.begin(); it != params.end(); ++it) {
        p.parameterNames << it.key();
        p.parameters.push_back(it.value().isDouble() ? it.value().toDouble() : std::nan(""));
        p.sigma.push_back(sig.value(it.key()).isDouble() ? sig.value(it.key()).toDouble()
                                                         : std::nan(""));
    }
    p.correlation = o.value("correlation").toObject();
    p.quality = o.value("quality").toObject();
    return p;
}

std::optional<CalibrationProfile> CalibrationProfile::load(const QString& path, QString* error)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        setError(error, QStringLiteral("%1: cannot be read (%2)").arg(path, f.errorString()));
        return std::nullopt;
    }
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &pe);
    if (!doc.isObject()) {
        setError(error, QStringLiteral("%1: not JSON (%2)").arg(path, pe.errorString()));
        return std::nullopt;
    }
    QString why;
    auto p = fromJson(doc.object(), &why);
    if (!p)
        setError(error, QStringLiteral("%1: %2").arg(path, why));
    return p;
}

bool CalibrationProfile::save(const QString& path, QString* error) const
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return setError(error,
                        QStringLiteral("%1: cannot be written (%2)").arg(path, f.errorString()));
    f.write(QJsonDocument(toJson()).toJson(QJsonDocument::Indented));
    if (!f.commit())
        return setError(error,
                        QStringLiteral("%1: cannot be written (%2)").arg(path, f.errorString()));
    return true;
}

} // namespace magbench
