#include "export/FirmwareExport.h"

#include "device/AutopilotParams.h"
#include "device/CalibrationPacket.h"
#include "io/SafeText.h"
#include "profile/CalibrationProfile.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <QCoreApplication>
#include <QJsonDocument>
#include <QMap>

#include <algorithm>
#include <cmath>

namespace magbench {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Firmware field units in nT.
constexpr double kNtPerUt = 1000.0; // MotionCal, NXPMotionSense, Adafruit
using autopilot::kArduScaleMax;
using autopilot::kArduScaleMin;
using autopilot::kNtPerGauss;
using autopilot::kNtPerMgauss;
constexpr double kArduOffsMax = 1800.0; // COMPASS_OFFS_MAX default, mGauss
constexpr double kPx4MinChange = 0.01;  // Magnetometer::set_* ignore smaller changes
const char* const kAxes[3] = {"X", "Y", "Z"};

QByteArray num(double v)
{
    return QByteArray::number(v, 'g', 9); // enough digits to round-trip a float
}

/// A C float literal: always with a point or an exponent, then "f".
QByteArray cFloat(double v)
{
    QByteArray s = num(v);
    if (!s.contains('.') && !s.contains('e'))
        s += ".0";
    return s + 'f';
}

QString fieldText(double v, int decimals)
{
    return QString::number(v, 'f', decimals);
}

bool fail(QString* error, const QString& message)
{
    if (error)
        *error = message;
    return false;
}

/// Only what every exporter needs: finite numbers and a usable matrix.
std::optional<SymmetricEquivalent> checkProfile(const CalibrationProfile& p, QString* error)
{
    // Within the bounds a profile is read with, every number an exporter writes is finite.
    const QString impossible = p.implausible();
    if (!impossible.isEmpty()) {
        fail(error, QCoreApplication::translate("export", "the profile cannot be exported: %1")
                        .arg(impossible));
        return std::nullopt;
    }
    return symmetricEquivalent(p.correction, error);
}

QString frameNote(const SymmetricEquivalent& s, const CalibrationProfile& p)
{
    if (s.wasSymmetric)
        return QCoreApplication::translate(
            "export", "The profile's matrix is symmetric, so the firmware's corrected "
                      "field is in the profile's own frame.");
    const Eigen::Matrix3d& r = s.rotation;
    const QString turn =
        r.determinant() < 0.0
            ? QCoreApplication::translate(
                  "export", "a rotation and reflection (the profile's matrix has a negative "
                            "determinant)")
            : QStringLiteral("%1°").arg(std::acos(std::clamp((r.trace() - 1.0) / 2.0, -1.0, 1.0)) *
                                            180.0 / kPi,
                                        0, 'f', 4);
    // Whether the turn matters, in words: never for |B|; for a heading, by up to the turn.
    const double degrees = std::acos(std::clamp((r.trace() - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / kPi;
    const QString matters =
        r.determinant() < 0.0
            ? QCoreApplication::translate("export", "Check the axes before using it for a heading.")
        : degrees < 0.1
            ? QCoreApplication::translate("export", "At under 0.1° this does not matter.")
            : QCoreApplication::translate(
                  "export", "It does not matter for the field's magnitude; it matters where the "
                            "axes must line up with a board or a vehicle: a compass heading from "
                            "this frame can differ by up to %1°, unless the firmware's board "
                            "alignment takes it up.")
                  .arg(degrees, 0, 'f', 1);
    return QCoreApplication::translate(
               "export", "The firmware holds only a symmetric matrix, so MagBench wrote the "
                         "symmetric equivalent S = sqrt(AᵀA) of the profile's %1 matrix A = R·S: "
                         "|B| is unchanged, but the output frame is the symmetric one, turned by "
                         "%2 from the profile's frame (B_firmware = Rᵀ·B_profile).")
               .arg(p.model.isEmpty() ? QCoreApplication::translate("export", "non-symmetric")
                                      : p.model,
                    turn) +
           QLatin1Char(' ') + matters;
}

/// The field the firmware is told to expect, in nT; 50 µT when the profile has none.
double expectedFieldNt(const CalibrationProfile& p, QStringList& notes)
{
    if (p.referenceFieldNt > 0.0)
        return p.referenceFieldNt;
    notes << QCoreApplication::translate("export",
                                         "The profile has no reference field; 50 µT was written.");
    return 50000.0;
}

/// Text for a one-line comment of any of the formats.
ExportResult motionCal(const CalibrationProfile& p, const SymmetricEquivalent& s)
{
    ExportResult r;
    // B_µT = invW·(raw_µT − V) and B_nT = S·(raw_nT − o): invW = S, V = o / 1000.
    const double fieldNt = expectedFieldNt(p, r.notes);
    r.bytes = CalibrationPacket::fromCalibration(s.model.offset() / kNtPerUt, s.model.matrix(),
                                                 fieldNt / kNtPerUt)
                  .toBytes();
    r.notes << QCoreApplication::translate(
                   "export", "MotionCal packet: hard iron V in µT (subtracted), invW unitless, "
                             "field B = %1 µT; the firmware's raw input is µT (NXPMotionSense: "
                             "counts × 0.1).")
                   .arg(fieldText(fieldNt / kNtPerUt, 3));
    return r;
}

ExportResult arduPilot(const CalibrationProfile& p, const SymmetricEquivalent& s, int instance,
                       std::optional<std::uint32_t> deviceId)
{
    ExportResult r;
    // ArduPilot: B_mG = M·k·(raw_mG + OFS). With raw_mG = raw_nT / 100 this is
    // B_nT = M·k·(raw_nT + 100·OFS), so M·k = S and OFS = −o / 100 (added, not subtracted).
    // The common scale k = det(S)^⅓ goes into COMPASS_SCALE and M = S / k keeps det 1, the shape
    // ArduPilot's own calibrator produces — but only while k lies where every ArduPilot version
    // applies COMPASS_SCALE; otherwise k stays in M and COMPASS_SCALE = 0 (no scaling), since an
    // out-of-range scale would be silently ignored.
    const Eigen::Matrix3d& sm = s.model.matrix();
    const Eigen::Vector3d ofs = -s.model.offset() / kNtPerMgauss;
    double k = std::cbrt(sm.determinant());
    double scaleParam = k;
    if (k < kArduScaleMin || k > kArduScaleMax) {
        r.notes << QCoreApplication::translate(
                       "export", "The common scale %1 is outside %2…%3, where every ArduPilot "
                                 "version applies COMPASS_SCALE, so it is folded into the matrix "
                                 "and COMPASS_SCALE is 0 (no scaling).")
                       .arg(k, 0, 'f', 5)
                       .arg(kArduScaleMin)
                       .arg(kArduScaleMax);
        k = 1.0;
        scaleParam = 0.0;
    }
    const Eigen::Matrix3d m = sm / k;
    const QString n = instance == 1 ? QString() : QString::number(instance);
    QMap<QString, double> params; // QMap keeps them sorted, as Mission Planner saves them
    const double odi[3] = {m(0, 1), m(0, 2), m(1, 2)};
    bool unusual = false;
    for (int i = 0; i < 3; ++i) {
        params.insert(autopilot::arduPilotName("OFS", instance, kAxes[i]), ofs[i]);
        params.insert(autopilot::arduPilotName("DIA", instance, kAxes[i]), m(i, i));
        params.insert(autopilot::arduPilotName("ODI", instance, kAxes[i]), odi[i]);
        if (std::abs(ofs[i]) > kArduOffsMax)
            r.notes << QCoreApplication::translate(
                           "export", "COMPASS_OFS%1_%2 = %3 mGauss is beyond COMPASS_OFFS_MAX "
                                     "(default 1800): the pre-arm check refuses it unless "
                                     "COMPASS_OFFS_MAX is raised.")
                           .arg(n, kAxes[i], fieldText(ofs[i], 1));
        unusual = unusual || !(m(i, i) > 0.2 && m(i, i) < 5.0) || std::abs(odi[i]) >= 1.0;
    }
    if (unusual)
        r.notes << QCoreApplication::translate(
                       "export", "COMPASS_DIA%1/ODI%1 are outside what ArduPilot's own calibrator "
                                 "accepts (0.2 < DIA < 5, |ODI| < 1); the firmware applies them, "
                                 "but check the profile.")
                       .arg(n);
    params.insert(autopilot::arduPilotName("SCALE", instance), scaleParam);
    const double fieldMg = expectedFieldNt(p, r.notes) / kNtPerMgauss;
    if (fieldMg < 185.0 || fieldMg > 875.0)
        r.notes << QCoreApplication::translate(
                       "export", "The field of %1 mGauss is outside ArduPilot's arming window "
                                 "185…875 mGauss.")
                       .arg(fieldText(fieldMg, 1));
    r.notes << QCoreApplication::translate(
        "export", "ArduPilot: offsets in mGauss, added before the matrix; they apply "
                  "after the board rotation (COMPASS_ORIENT, AHRS_ORIENTATION), so "
                  "the recording's axes must be those of the rotated field.");

    r.bytes = "# MagBench calibration for ArduPilot compass "; // notr
    r.bytes += QByteArray::number(instance) + ", sensor " +
               safetext::lineComment(p.sensorId).toUtf8() + ", " +
               p.created.toString(Qt::ISODate).toUtf8() + "\n";
    for (auto it = params.cbegin(); it != params.cend(); ++it)
        r.parameters.push_back({it.key(), it.value(), 9});
    if (deviceId) // the compass the values belong to; ArduPilot checks it at boot
        r.parameters.push_back(
            {autopilot::deviceIdParameter(Autopilot::ArduPilot, instance), double(*deviceId), 6});
    for (const FirmwareParameter& f : r.parameters)
        r.bytes += f.name.toLatin1() + ',' + num(f.value) + '\n';
    return r;
}

QString px4SmallChange(const char* what, double change)
{
    return QCoreApplication::translate(
               "export", "PX4 ignores a change of %1 smaller than %2 (vector norm): on a vehicle "
                         "holding the defaults these values (%3 from them) do not take effect.")
        .arg(QCoreApplication::translate("export", what))
        .arg(kPx4MinChange)
        .arg(change, 0, 'g', 3);
}

ExportResult px4(const CalibrationProfile& p, const SymmetricEquivalent& s,
                 const ExportOptions& options, int instance)
{
    ExportResult r;
    // PX4: B_G = S_px4·(raw_G − off). With raw_G = raw_nT / 1e5 this is
    // B_nT = S_px4·(raw_nT − 1e5·off), so S_px4 = S and off = o / 1e5 (subtracted).
    const Eigen::Matrix3d& sm = s.model.matrix();
    const Eigen::Vector3d off = s.model.offset() / kNtPerGauss;
    const Eigen::Vector3d scale = sm.diagonal();
    const Eigen::Vector3d odiag(sm(0, 1), sm(0, 2), sm(1, 2));
    const QString prefix = QStringLiteral("CAL_MAG%1_").arg(instance);
    r.bytes = "# Onboard parameters for Vehicle 1\n"     // notr
              "#\n"                                      // notr
              "# MagBench calibration for PX4 CAL_MAG" + // notr
              QByteArray::number(instance) +
              ", sensor " +                                       // notr
              safetext::lineComment(p.sensorId).toUtf8() + ", " + // notr
              p.created.toString(Qt::ISODate).toUtf8() +
              "\n"                                           // notr
              "#\n"                                          // notr
              "# Vehicle-Id Component-Id Name Value Type\n"; // notr
    auto line = [&](const QString& name, const QByteArray& value, double number, int type) {
        r.bytes += "1\t1\t" + (prefix + name).toLatin1() + '\t' + value + '\t' + // notr
                   QByteArray::number(type) + '\n';
        r.parameters.push_back({prefix + name, number, static_cast<std::uint8_t>(type)});
    };
    // PX4 params are int32: the id's bits, as QGC shows them
    const auto id = static_cast<std::int32_t>(*options.deviceId);
    line("ID", QByteArray::number(id), id, 6);
    const char* const names[3][3] = {
        {"XOFF", "YOFF", "ZOFF"}, {"XSCALE", "YSCALE", "ZSCALE"}, {"XODIAG", "YODIAG", "ZODIAG"}};
    const Eigen::Vector3d* values[3] = {&off, &scale, &odiag};
    for (int v = 0; v < 3; ++v)
        for (int i = 0; i < 3; ++i)
            line(names[v][i], num((*values[v])[i]), (*values[v])[i], 9);

    const double changes[3] = {off.norm(), (scale - Eigen::Vector3d::Ones()).norm(), odiag.norm()};
    const char* const what[3] = {QT_TRANSLATE_NOOP("export", "offset"),
                                 QT_TRANSLATE_NOOP("export", "scale"),
                                 QT_TRANSLATE_NOOP("export", "off-diagonals")};
    for (int v = 0; v < 3; ++v)
        if (changes[v] > 0.0 && changes[v] <= kPx4MinChange)
            r.notes << px4SmallChange(what[v], changes[v]);
    r.notes << QCoreApplication::translate(
                   "export", "PX4: offsets in gauss, subtracted before the matrix, in the "
                             "sensor_mag frame before CAL_MAG%1_ROT; QGroundControl loads the "
                             "file only into vehicle (MAV_SYS_ID) 1.")
                   .arg(instance);
    return r;
}

ExportResult cHeader(const CalibrationProfile& p)
{
    ExportResult r;
    // out = A·(raw − o/k) is B/k: the profile's matrix as it is, output in the raw units.
    const double k = p.inputNtPerUnit;
    const Eigen::Matrix3d& a = p.correction.matrix();
    const Eigen::Vector3d offset = p.correction.offset() / k;
    const double fieldNt = p.referenceFieldNt > 0.0 ? p.referenceFieldNt : 50000.0;
    // A sample of the reference field along (2, −3, 6)/7, rounded to the float the header holds.
    const Eigen::Vector3d rawD = p.correction.output(fieldNt * Eigen::Vector3d(2, -3, 6) / 7) / k;
    const Eigen::Vector3d raw = rawD.cast<float>().cast<double>();
    const Eigen::Vector3d out = p.apply(raw) / k;
    const QByteArray units = safetext::cComment(p.inputUnits).toUtf8();
    auto vec = [](const Eigen::Vector3d& v) {
        return "{" + cFloat(v[0]) + ", " + cFloat(v[1]) + ", " + cFloat(v[2]) + "}";
    };

    QByteArray h;
    // The header is C for a firmware: English, whatever the language shown.
    h += "/* MagBench calibration, generated by "; // notr
    h += safetext::cComment(p.software).toUtf8() + "\n";
    h += " * sensor: " + safetext::cComment(p.sensorId).toUtf8() + "\n";
    h += " * created: " + p.created.toString(Qt::ISODate).toUtf8() +
         ", model: " + safetext::cComment(p.model).toUtf8() + "\n";
    h += " * reference field: " + num(p.referenceFieldNt) + " nT (" + // notr
         safetext::cComment(p.referenceSource).toUtf8() + ")\n";
    h += " *\n * out = MAGBENCH_MATRIX * (raw - MAGBENCH_OFFSET),";
    h += " raw and out both in " + units;                                           // notr
    h += " (the device's own units; 1 " + units + " = MAGBENCH_NT_PER_UNIT nT).\n"; // notr
    h +=
        " * The matrix is the profile's full 3x3 matrix, row-major: out is in the profile's " // notr
        "frame.\n";
    h += " *\n * Test vector computed by MagBench: raw ("; // notr
    h += num(raw[0]) + ", " + num(raw[1]) + ", " + num(raw[2]) + ") -> out (" + num(out[0]) + ", " +
         num(out[1]) + ", " + num(out[2]) + ")\n */\n";
    h += "#ifndef MAGBENCH_CALIBRATION_H\n#define MAGBENCH_CALIBRATION_H\n\n"; // notr
    h += "#define MAGBENCH_NT_PER_UNIT " + cFloat(k) + "\n\n";                 // notr
    h += "static const float MAGBENCH_OFFSET[3] = " + vec(offset) + ";\n";     // notr
    h += "static const float MAGBENCH_MATRIX[3][3] = {\n";                     // notr
    for (int i = 0; i < 3; ++i)
        h += "    " + vec(a.row(i).transpose()) + (i < 2 ? ",\n" : "\n");   // notr
    h += "};\n\n";                                                          // notr
    h += "static const float MAGBENCH_TEST_RAW[3] = " + vec(raw) + ";\n";   // notr
    h += "static const float MAGBENCH_TEST_OUT[3] = " + vec(out) + ";\n\n"; // notr
    h +=
        "/* The corrected field of one raw sample. */\n"                        // notr
        "static inline void magbench_apply(const float raw[3], float out[3])\n" // notr
        "{\n"                                                                   // notr
        "    const float d[3] = {raw[0] - MAGBENCH_OFFSET[0], raw[1] - MAGBENCH_OFFSET[1],\n" // notr
        "                        raw[2] - MAGBENCH_OFFSET[2]};\n"                          // notr
        "    int i;\n"                                                                     // notr
        "    for (i = 0; i < 3; ++i)\n"                                                    // notr
        "        out[i] = MAGBENCH_MATRIX[i][0] * d[0] + MAGBENCH_MATRIX[i][1] * d[1] +\n" // notr
        "                 MAGBENCH_MATRIX[i][2] * d[2];\n"                                 // notr
        "}\n\n"                                                                            // notr
        "/* 1 when magbench_apply reproduces the test vector to 1e-4 of its size, else 0. */\n" // notr
        "static inline int magbench_self_test(void)\n"                   // notr
        "{\n"                                                            // notr
        "    float out[3], err = 0.0f, size = 0.0f;\n"                   // notr
        "    int i;\n"                                                   // notr
        "    magbench_apply(MAGBENCH_TEST_RAW, out);\n"                  // notr
        "    for (i = 0; i < 3; ++i) {\n"                                // notr
        "        const float e = out[i] - MAGBENCH_TEST_OUT[i];\n"       // notr
        "        err += e * e;\n"                                        // notr
        "        size += MAGBENCH_TEST_OUT[i] * MAGBENCH_TEST_OUT[i];\n" // notr
        "    }\n"                                                        // notr
        "    return err <= 1e-8f * size;\n"                              // notr
        "}\n\n"                                                          // notr
        "#endif /* MAGBENCH_CALIBRATION_H */\n";
    r.bytes = h;
    r.notes << QCoreApplication::translate(
                   "export", "C header: the profile's full matrix, output in the profile's frame "
                             "and its raw units (%1; × %2 for nT).")
                   .arg(p.inputUnits, QString::fromLatin1(num(k)));
    return r;
}

} // namespace

std::optional<SymmetricEquivalent> symmetricEquivalent(const AffineModel& model, QString* error)
{
    const Eigen::Matrix3d& a = model.matrix();
    if (!a.allFinite() || !model.offset().allFinite()) {
        fail(error, QCoreApplication::translate(
                        "export", "the profile's matrix or offset holds a non-finite number"));
        return std::nullopt;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(a.transpose() * a);
    const Eigen::Vector3d ev = eig.eigenvalues(); // ascending, the squared singular values of A
    // A condition number beyond 1e6 is no calibration; rounding in AᵀA (~1e-16) stays far below.
    if (eig.info() != Eigen::Success || !(ev[2] > 0.0) || !(ev[0] > ev[2] * 1e-12)) {
        fail(error, QCoreApplication::translate(
                        "export", "the profile's matrix is singular: it has no symmetric "
                                  "positive-definite equivalent"));
        return std::nullopt;
    }
    const Eigen::Matrix3d sym = (a + a.transpose()) / 2.0;
    if ((a - a.transpose()).norm() <= 1e-12 * a.norm() &&
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(sym, Eigen::EigenvaluesOnly)
                .eigenvalues()[0] > 0.0)
        return SymmetricEquivalent{AffineModel(sym, model.offset()), Eigen::Matrix3d::Identity(),
                                   true};
    const Eigen::Matrix3d& v = eig.eigenvectors();
    const Eigen::Vector3d root = ev.cwiseSqrt();
    const Eigen::Matrix3d s = v * root.asDiagonal() * v.transpose();
    const Eigen::Matrix3d sInv = v * root.cwiseInverse().asDiagonal() * v.transpose();
    return SymmetricEquivalent{AffineModel(s, model.offset()), a * sInv, false};
}

QString formatName(ExportFormat format)
{
    switch (format) {
    case ExportFormat::MotionCal:
        return QStringLiteral("motioncal");
    case ExportFormat::ArduPilot:
        return QStringLiteral("ardupilot");
    case ExportFormat::Px4:
        return QStringLiteral("px4");
    case ExportFormat::CHeader:
        return QStringLiteral("c-header");
    case ExportFormat::Json:
        return QStringLiteral("json");
    }
    return {};
}

QStringList formatNames()
{
    QStringList names;
    for (const auto f : {ExportFormat::MotionCal, ExportFormat::ArduPilot, ExportFormat::Px4,
                         ExportFormat::CHeader, ExportFormat::Json})
        names << formatName(f);
    return names;
}

std::optional<ExportFormat> formatFromName(const QString& name)
{
    const int i = formatNames().indexOf(name);
    if (i < 0)
        return std::nullopt;
    return static_cast<ExportFormat>(i);
}

QString optionsError(ExportFormat format, const ExportOptions& options)
{
    if (!options.instance)
        return {};
    const int n = *options.instance;
    if (format == ExportFormat::ArduPilot && (n < 1 || n > 3))
        return QCoreApplication::translate("export",
                                           "ArduPilot compass instance %1 is not 1, 2 or 3")
            .arg(n);
    if (format == ExportFormat::Px4 && (n < 0 || n > 3))
        return QCoreApplication::translate("export", "PX4 magnetometer instance %1 is not 0…3")
            .arg(n);
    return {};
}

/// The device id given, else the one of the vehicle compass the profile was recorded from.
static std::optional<std::uint32_t> deviceIdOf(const CalibrationProfile& p, const ExportOptions& o)
{
    if (o.deviceId)
        return o.deviceId;
    if (p.vehicle && p.vehicle->deviceId != 0)
        return p.vehicle->deviceId;
    return std::nullopt;
}

ExportResult exportProfile(const CalibrationProfile& profile, ExportFormat format,
                           const ExportOptions& given)
{
    ExportResult r;
    // A profile recorded from a flight controller's compass goes to that compass by default.
    ExportOptions options = given;
    if (!options.instance && profile.vehicle) {
        if (format == ExportFormat::ArduPilot && profile.vehicle->autopilot == Autopilot::ArduPilot)
            options.instance = profile.vehicle->compass;
        if (format == ExportFormat::Px4 && profile.vehicle->autopilot == Autopilot::Px4)
            options.instance = profile.vehicle->compass - 1;
    }
    r.error = optionsError(format, options);
    if (!r.error.isEmpty())
        return r;
    const auto sym = checkProfile(profile, &r.error);
    if (!sym)
        return r;
    if ((format == ExportFormat::ArduPilot || format == ExportFormat::Px4) && options.deviceId &&
        profile.vehicle && profile.vehicle->deviceId != 0 &&
        *options.deviceId != profile.vehicle->deviceId) {
        r.error = QCoreApplication::translate(
                      "export", "The profile was recorded from %1, not from device id %2: it is "
                                "another compass's calibration. Nothing was written.")
                      .arg(profile.vehicle->describe())
                      .arg(*options.deviceId);
        return r;
    }
    switch (format) {
    case ExportFormat::MotionCal:
        r = motionCal(profile, *sym);
        break;
    case ExportFormat::ArduPilot:
        r = arduPilot(profile, *sym, options.instance.value_or(1), deviceIdOf(profile, options));
        break;
    case ExportFormat::Px4: {
        ExportOptions o = options;
        o.deviceId = deviceIdOf(profile, options);
        if (!o.deviceId) {
            r.error = QCoreApplication::translate(
                "export", "PX4 binds a calibration to its compass by CAL_MAGn_ID, and the "
                          "profile does not say which compass it is: give the compass's device "
                          "id (--device-id, as the vehicle's CAL_MAGn_ID or QGroundControl "
                          "shows it). Nothing was written.");
            return r;
        }
        r = px4(profile, *sym, o, options.instance.value_or(0));
        break;
    }
    case ExportFormat::CHeader:
        r = cHeader(profile);
        break;
    case ExportFormat::Json:
        r.bytes = QJsonDocument(profile.toJson()).toJson(QJsonDocument::Indented);
        break;
    }
    if (format == ExportFormat::MotionCal || format == ExportFormat::ArduPilot ||
        format == ExportFormat::Px4)
        r.notes.prepend(frameNote(*sym, profile));
    r.ok = true;
    return r;
}

} // namespace magbench
