#include "CalibrationProfile.h"

#include "calibration/Calibration.h"
#include "calibration/ModelChoice.h"
#include "calibration/SensorTypes.h"
#include "calibration/UncertaintyBudget.h"
#include "io/AtomicFile.h"
#include "io/OutputGuard.h"
#include "io/SafeText.h"
#include "io/Units.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QUuid>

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
    p.profileId = QUuid::createUuid().toString(QUuid::WithoutBraces);
    p.sensorId = sensorId;
    p.created = QDateTime::currentDateTimeUtc();
    p.model = scalarmodel::name(r.fit.model);
    p.weighting = sampleweighting::name(r.fit.weighting);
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
    q.insert("residual_rms_weighted_nT", r.fit.residualRmsWeighted);
    // One reading's noise, from the residuals' successive differences (UncertaintyBudget.h).
    if (const double noise = measuredNoiseNt(r.fit.residuals); std::isfinite(noise))
        q.insert("noise_nT", noise);
    q.insert("weighting", sampleweighting::name(r.fit.weighting));
    q.insert("converged", r.fit.converged);
    q.insert("iterations", r.fit.iterations);
    if (!r.scopeEnglish.isEmpty()) {
        // What a part of the sphere can claim, kept as numbers so that it reads in any language.
        QJsonArray empty;
        for (int k : emptyRegions(r.fit))
            empty.append(k);
        const double inside = insideRms(r.fit);
        q.insert("orientation_scope",
                 QJsonObject{
                     {"regions_without_samples", empty},
                     {"inside_rms_nT", std::isfinite(inside) ? QJsonValue(inside) : QJsonValue()},
                     {"text", r.scopeEnglish}});
    }
    q.insert("coverage", r.coverage);
    q.insert("samples_used",
             static_cast<int>(std::lround(r.fit.samples * (1.0 - r.fit.downWeightedShare))));
    q.insert("samples_total", r.samplesTotal);
    q.insert("identifiable", s.identifiability.identifiable);
    q.insert("well_determined", s.wellDetermined);
    q.insert("undetermined", QJsonArray::fromStringList(s.undeterminedNames));
    q.insert("max_abs_correlation", s.maxAbsCorrelation);
    // σ above is the one that survives correlated residuals; the white-noise one beside it.
    QJsonObject white;
    for (int i = 0; i < s.size() && i < static_cast<int>(s.sigmaWhite.size()); ++i)
        white.insert(s.names[i],
                     std::isfinite(s.sigmaWhite[i]) ? QJsonValue(s.sigmaWhite[i]) : QJsonValue());
    q.insert("sigma_white_noise", white);
    q.insert("sigma_method", s.sigmaMethod(true));
    q.insert("poorly_determined", QJsonArray::fromStringList(s.poorlyDeterminedText(true)));
    q.insert("passed", r.passed);
    q.insert("gates", gatesToJson(r.gates));
    q.insert("model_ladder", r.ladderJson());
    if (r.fit.robustScale > 0.0)
        q.insert("down_weighted_share", r.fit.downWeightedShare);
    p.quality = q;
    return p;
}

bool CalibrationProfile::passed() const
{
    return quality.value("passed").toBool(false);
}

QStringList CalibrationProfile::failedGates(bool hints) const
{
    if (!quality.value("passed").isBool())
        return {QCoreApplication::translate("profile", "the profile records no verdict")};
    QStringList failed;
    for (const Gate& g : gatesFromJson(quality.value("gates").toArray())) {
        if (!g.pass)
            failed << (hints ? g.describe() : g.brief());
    }
    if (failed.isEmpty() && !passed())
        failed << QCoreApplication::translate("profile", "the verdict is FAIL");
    return failed;
}

Eigen::Vector3d CalibrationProfile::apply(const Eigen::Vector3d& raw) const
{
    return correction.correct(raw * inputNtPerUnit);
}

QString CalibrationProfile::stableId() const
{
    if (!profileId.isEmpty())
        return profileId;
    const QByteArray content = QJsonDocument(toJson()).toJson(QJsonDocument::Compact);
    return QStringLiteral("sha256:") + // notr
           QString::fromLatin1(QCryptographicHash::hash(content, QCryptographicHash::Sha256).toHex());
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
    QJsonObject o{{"format", "magbench-profile"},
            {"version", kVersion},
            {"sensor", sensorType.isEmpty()
                           ? QJsonObject{{"id", sensorId}}
                           : QJsonObject{{"id", sensorId}, {"type", sensorType}}},
            {"operator", operatorName},
            {"recording", recording},
            {"recording_sha256", recordingSha256},
            {"recording_bytes", recordingBytes},
            {"recording_samples", recordingSamples},
            {"created", created.toString(Qt::ISODate)},
            {"software", software},
            {"model", model},
            {"weighting", weighting},
            {"units", "nT"},
            {"input_units", QJsonObject{{"name", inputUnits}, {"nT_per_unit", inputNtPerUnit}}},
            {"reference_field_nT", referenceFieldNt},
            {"reference_source", referenceSource},
            {"correction", QJsonObject{{"equation", "B = matrix * (raw_nT - offset_nT)"},
                                       {"offset_nT", vectorJson(correction.offset())},
                                       {"matrix", rows}}},
            {"parameters", params},
            {"parameter_order", QJsonArray::fromStringList(parameterNames)},
            {"uncertainty", sig},
            {"correlation", correlation},
            {"quality", quality}};
    // Each only when it is there: a profile without them reads as before.
    const std::pair<const char*, const QString*> optionalTexts[] = {
        {"profile_id", &profileId}, {"bench", &bench}, {"lot", &lot}, {"disposition", &disposition}};
    for (const auto& [key, text] : optionalTexts)
        if (!text->isEmpty())
            o.insert(QLatin1String(key), *text);
    if (asFound)
        o.insert("as_found", asFoundToJson(*asFound));
    if (asLeft)
        o.insert("as_left", readingToJson(*asLeft));
    if (vehicle)
        o.insert("vehicle", vehicle->toJson());
    return o;
}

std::optional<CalibrationProfile> CalibrationProfile::fromJson(const QJsonObject& o, QString* error)
{
    auto refuse = [error](const QString& why) {
        setError(error, why);
        return std::optional<CalibrationProfile>();
    };
    if (o.value("format").toString() != "magbench-profile")
        return refuse(QCoreApplication::translate(
            "profile", "not a MagBench profile (no \"format\": \"magbench-profile\")"));
    const QJsonValue v = o.value("version");
    if (!v.isDouble() || v.toDouble() != std::floor(v.toDouble()))
        return refuse(QCoreApplication::translate("profile", "\"version\" must be a whole number"));
    if (std::abs(v.toDouble()) > 1e6) // not a version any MagBench will ever write
        return refuse(QCoreApplication::translate(
                          "profile", "profile version %1 is not supported (this MagBench reads "
                                     "versions 1 to %2)")
                          .arg(v.toDouble(), 0, 'g', 6)
                          .arg(kVersion));
    const int version = v.toInt();
    if (version > kVersion)
        return refuse(QCoreApplication::translate(
                          "profile", "profile version %1 is newer than this MagBench reads (up to "
                                     "version %2): update MagBench to open it")
                          .arg(version)
                          .arg(kVersion));
    if (version < 1)
        return refuse(QCoreApplication::translate(
                          "profile", "profile version %1 is not supported (this MagBench reads "
                                     "versions 1 to %2)")
                          .arg(version)
                          .arg(kVersion));
    CalibrationProfile p;
    p.migratedFrom = version < kVersion ? version : 0;
    const QJsonObject c = o.value("correction").toObject();
    Eigen::Vector3d offset;
    if (!readVector(c.value("offset_nT"), &offset))
        return refuse(QCoreApplication::translate(
            "profile", "correction.offset_nT must be three finite numbers"));

    const QJsonArray rows = c.value("matrix").toArray();
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r) {
        Eigen::Vector3d row;
        if (rows.size() != 3 || !readVector(rows[r], &row))
            return refuse(QCoreApplication::translate(
                "profile", "correction.matrix must be 3 rows of 3 finite numbers"));
        m.row(r) = row.transpose();
    }
    // A correction scales and shears a little; it never mirrors an axis or squashes one flat.
    const Eigen::Matrix3d sym = 0.5 * (m + m.transpose());
    const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(sym).eigenvalues()(0);
    if (!(std::abs(m.determinant()) > 0.0))
        return refuse(QCoreApplication::translate("profile", "correction.matrix is singular"));
    if (!(smallest > 0.0))
        return refuse(QCoreApplication::translate(
                          "profile", "correction.matrix is not positive definite (its symmetric "
                                     "part has the eigenvalue %1): a correction never mirrors an "
                                     "axis")
                          .arg(smallest));
    p.correction = AffineModel(m, offset);
    const QJsonValue unitsValue = o.value("input_units");
    if (!unitsValue.isUndefined() && !unitsValue.isObject())
        return refuse(QCoreApplication::translate(
            "profile", "input_units must be an object {\"name\", \"nT_per_unit\"}"));
    const QJsonObject units = unitsValue.toObject();
    if (!units.value("name").isUndefined() && !units.value("name").isString())
        return refuse(QCoreApplication::translate("profile", "input_units.name must be text"));
    p.inputUnits = units.value("name").toString("nT");
    const QJsonValue perUnit = units.value("nT_per_unit");
    if (!perUnit.isUndefined() && !perUnit.isDouble())
        return refuse(perUnit.isString()
                          ? QCoreApplication::translate(
                                "profile", "input_units.nT_per_unit must be a number, not text")
                          : QCoreApplication::translate(
                                "profile", "input_units.nT_per_unit must be a number, not that"));
    p.inputNtPerUnit = perUnit.toDouble(1.0);
    const QJsonValue sensor = o.value("sensor").toObject().value("id");
    if (!sensor.isString())
        return refuse(QCoreApplication::translate("profile", "sensor.id must be text"));
    p.sensorId = sensor.toString();
    if (safetext::hasControl(p.sensorId))
        return refuse(QCoreApplication::translate("profile", "sensor.id holds control characters"));
    // As found and as left: absent or null when not known; anything else must be whole.
    if (const QJsonValue v = o.value("as_found"); !v.isUndefined() && !v.isNull()) {
        p.asFound = v.isObject() ? asFoundFromJson(v.toObject()) : std::nullopt;
        if (!p.asFound)
            return refuse(QCoreApplication::translate(
                "profile", "\"as_found\" must hold history_id, created, model, residual_rms_nT, "
                           "reference_nT, threshold_nT, samples and verdict"));
    }
    if (const QJsonValue v = o.value("as_left"); !v.isUndefined() && !v.isNull()) {
        p.asLeft = v.isObject() ? readingFromJson(v.toObject()) : std::nullopt;
        if (!p.asLeft)
            return refuse(QCoreApplication::translate(
                "profile", "\"as_left\" must hold residual_rms_nT, reference_nT, threshold_nT, "
                           "samples and verdict"));
    }
    if (const QJsonValue v = o.value("vehicle"); !v.isUndefined() && !v.isNull()) {
        QString why = QCoreApplication::translate("profile", "\"vehicle\" must be an object");
        p.vehicle = v.isObject() ? VehicleCompass::fromJson(v.toObject(), &why) : std::nullopt;
        if (!p.vehicle)
            return refuse(why);
    }
    if (const QJsonValue type = o.value("sensor").toObject().value("type"); !type.isUndefined()) {
        if (!type.isString() || !sensortypes::find(type.toString()))
            return refuse(QCoreApplication::translate(
                              "profile", "sensor.type must be one of %1")
                              .arg(sensortypes::ids().join(QStringLiteral(", "))));
        p.sensorType = type.toString();
    }
    p.created = QDateTime::fromString(o.value("created").toString(), Qt::ISODate);
    if (!p.created.isValid())
        return refuse(QCoreApplication::translate(
                          "profile", "\"created\" must be an ISO 8601 date and time, not \"%1\"")
                          .arg(o.value("created").toVariant().toString()));
    p.model = o.value("model").toString();
    if (!QStringList{"offset", "scale", "paper9", "affine12"}.contains(p.model))
        return refuse(QCoreApplication::translate(
                          "profile", "\"model\" \"%1\" is none of offset, scale, paper9, affine12")
                          .arg(p.model));
    // Before issue 21 every fit weighed its samples alike: no key, "equal".
    if (const QJsonValue w = o.value("weighting"); !w.isUndefined()) {
        if (!w.isString() || !sampleweighting::fromName(w.toString()))
            return refuse(QCoreApplication::translate(
                "profile", "\"weighting\" must be \"equal\" or \"balanced\""));
        p.weighting = w.toString();
    }
    const QJsonValue field = o.value("reference_field_nT");
    if (!field.isDouble())
        return refuse(
            QCoreApplication::translate("profile", "reference_field_nT must be a number"));
    p.referenceFieldNt = field.toDouble();
    p.referenceSource = o.value("reference_source").toString();
    p.software = o.value("software").toString();
    // Version 1 had no operator and no recording: they stay empty.
    for (const char* key : {"operator", "recording", "reference_source", "software", "model",
                            "profile_id", "bench", "lot", "disposition"}) {
        const QJsonValue text = o.value(QLatin1String(key));
        if (!text.isUndefined() && !text.isString())
            return refuse(QCoreApplication::translate("profile", "\"%1\" must be text")
                              .arg(QLatin1String(key)));
    }
    p.operatorName = o.value("operator").toString();
    p.recording = o.value("recording").toString();
    p.profileId = o.value("profile_id").toString();
    p.bench = o.value("bench").toString();
    p.lot = o.value("lot").toString();
    p.disposition = o.value("disposition").toString();
    if (!p.disposition.isEmpty() && p.disposition != QLatin1String("rejected"))
        return refuse(QCoreApplication::translate(
                          "profile", "\"disposition\" must be \"rejected\" or absent, not \"%1\"")
                          .arg(p.disposition));
    // An id is a name, not a text: letters, digits and - _ . : only, at most 100.
    if (!p.profileId.isEmpty() &&
        !QRegularExpression(QStringLiteral("^[A-Za-z0-9_.:-]{1,100}$")).match(p.profileId).hasMatch())
        return refuse(QCoreApplication::translate(
            "profile", "\"profile_id\" must be at most 100 letters, digits, -, _, . or :"));
    // No text of a profile starts a line, ends one or turns the writing direction round where
    // it is shown or written (history, certificate, a C header): docs/profile-format.md.
    const std::pair<const char*, const QString*> texts[] = {
        {"operator", &p.operatorName},
        {"bench", &p.bench},
        {"lot", &p.lot},
        {"recording", &p.recording},
        {"reference_source", &p.referenceSource},
        {"software", &p.software},
        {"input_units.name", &p.inputUnits}};
    for (const auto& [key, text] : texts) {
        if (safetext::hasControl(*text))
            return refuse(QCoreApplication::translate("profile", "\"%1\" holds control characters")
                              .arg(QLatin1String(key)));
    }
    // Older profiles name no checksum: it stays empty.
    p.recordingSha256 = o.value("recording_sha256").toString();
    if (!p.recordingSha256.isEmpty() &&
        (p.recordingSha256.size() != 64 ||
         !QRegularExpression(QStringLiteral("^[0-9a-f]{64}$")).match(p.recordingSha256).hasMatch()))
        return refuse(
            QCoreApplication::translate("profile", "\"recording_sha256\" must be 64 hex digits"));
    // Checked as numbers before they become integers (a cast of 1e40 is undefined).
    const double bytes = o.value("recording_bytes").toDouble(0);
    const double samples = o.value("recording_samples").toDouble(0);
    if (!(bytes >= 0.0 && bytes <= 9e15) || !(samples >= 0.0 && samples <= 9e15))
        return refuse(QCoreApplication::translate(
            "profile", "\"recording_bytes\" and \"recording_samples\" must not be negative"));
    p.recordingBytes = static_cast<qint64>(bytes);
    p.recordingSamples = static_cast<long long>(samples);
    if (!o.value("parameters").isObject())
        return refuse(
            QCoreApplication::translate("profile", "\"parameters\" must be an object of numbers"));
    const QJsonObject params = o.value("parameters").toObject();
    const QJsonObject sig = o.value("uncertainty").toObject();
    // JSON objects keep no order: the model's own order is kept beside them (not in version 1).
    QStringList order;
    for (const QJsonValue& n : o.value("parameter_order").toArray()) {
        if (params.contains(n.toString()) && !order.contains(n.toString()))
            order << n.toString();
    }
    for (auto it = params.begin(); it != params.end(); ++it) {
        if (!order.contains(it.key()))
            order << it.key();
    }
    for (const QString& name : order) {
        const auto it = params.find(name);
        const QJsonValue s = sig.value(it.key());
        const bool valueOk = it.value().isDouble() || it.value().isNull();
        const bool sigmaOk = s.isDouble() || s.isNull() || s.isUndefined();
        if (!valueOk || !sigmaOk || (s.isDouble() && s.toDouble() < 0.0))
            return refuse(QCoreApplication::translate(
                              "profile", "parameter \"%1\": its value and σ must be numbers (σ "
                                         "not negative), or null where undetermined")
                              .arg(it.key()));
        p.parameterNames << it.key();
        p.parameters.push_back(it.value().isDouble() ? it.value().toDouble() : std::nan(""));
        p.sigma.push_back(s.isDouble() ? s.toDouble() : std::nan(""));
    }
    p.correlation = o.value("correlation").toObject();
    p.quality = o.value("quality").toObject();
    const QString impossible = p.implausible();
    if (!impossible.isEmpty())
        return refuse(impossible);
    return p;
}

QString CalibrationProfile::implausible() const
{
    const Eigen::Vector3d offset = correction.offset();
    if (!offset.allFinite() || offset.cwiseAbs().maxCoeff() > kMaxOffsetNt)
        return QCoreApplication::translate(
                   "profile", "correction.offset_nT %1 nT is beyond any magnetometer's range (at "
                              "most %2 nT)")
            .arg(offset.cwiseAbs().maxCoeff(), 0, 'g', 4)
            .arg(kMaxOffsetNt, 0, 'g', 3);
    // A correction's scales are near one: a singular value outside kMinScale … kMaxScale would
    // turn a magnetometer's reading into something no field is.
    const Eigen::Matrix3d& m = correction.matrix();
    if (!m.allFinite())
        return QCoreApplication::translate("profile", "correction.matrix is not finite");
    const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3d>(m).singularValues();
    if (sv.maxCoeff() > kMaxScale || sv.minCoeff() < kMinScale)
        return QCoreApplication::translate(
                   "profile", "correction.matrix scales by %1 … %2, outside %3 … %4: no sensor "
                              "needs that")
            .arg(sv.minCoeff(), 0, 'g', 3)
            .arg(sv.maxCoeff(), 0, 'g', 3)
            .arg(kMinScale)
            .arg(kMaxScale);
    if (!(inputNtPerUnit >= kMinNtPerUnit && inputNtPerUnit <= kMaxNtPerUnit))
        return QCoreApplication::translate("profile",
                                           "input_units.nT_per_unit must be a number from %1 to %2")
            .arg(kMinNtPerUnit)
            .arg(kMaxNtPerUnit, 0, 'g', 3);
    if (!(referenceFieldNt >= limits::kMinFieldNt && referenceFieldNt <= kMaxFieldNt))
        return QCoreApplication::translate("profile",
                                           "reference_field_nT must be a number from %1 to %2 nT")
            .arg(limits::kMinFieldNt)
            .arg(kMaxFieldNt, 0, 'g', 3);
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        if (std::isfinite(parameters[i]) && std::abs(parameters[i]) > kMaxOffsetNt)
            return QCoreApplication::translate(
                       "profile", "parameter \"%1\" is %2, beyond any magnetometer's range")
                .arg(parameterNames.value(static_cast<qsizetype>(i)))
                .arg(parameters[i], 0, 'g', 4);
    }
    return {};
}

std::optional<CalibrationProfile> CalibrationProfile::load(const QString& path, QString* error)
{
    if (const QString why = inputRefusal(path); !why.isEmpty()) {
        setError(error, why);
        return std::nullopt;
    }
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        setError(error, QCoreApplication::translate("profile", "%1: cannot be read (%2)")
                            .arg(path, f.errorString()));
        return std::nullopt;
    }
    if (f.size() > kMaxFileBytes) { // a profile is a few kB; no reader takes gigabytes
        setError(error, QCoreApplication::translate(
                            "profile", "%1: %2 MB is not a calibration profile (at most %3 MB)")
                            .arg(path)
                            .arg(f.size() >> 20)
                            .arg(kMaxFileBytes >> 20));
        return std::nullopt;
    }
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &pe);
    if (pe.error != QJsonParseError::NoError) {
        setError(error, QCoreApplication::translate("profile", "%1: not JSON (%2 at byte %3)")
                            .arg(path, pe.errorString())
                            .arg(pe.offset));
        return std::nullopt;
    }
    if (!doc.isObject()) {
        setError(error, QCoreApplication::translate(
                            "profile", "%1: JSON, but not an object: not a MagBench profile")
                            .arg(path));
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
    return writeFileAtomically(path, QJsonDocument(toJson()).toJson(QJsonDocument::Indented),
                               error);
}

} // namespace magbench
