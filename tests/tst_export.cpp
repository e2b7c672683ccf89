#include "ExportTestSupport.h"

#include "device/CalibrationPacket.h"
#include "export/FirmwareExport.h"
#include "model/PaperModel.h"
#include "profile/CalibrationProfile.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <QJsonDocument>
#include <QMap>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <bit>
#include <cmath>
#include <random>

using namespace magbench;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

using namespace exporttest;

/// A firmware's corrected field (nT) against MagBench's: |B| always, and the vector itself for a
/// symmetric profile, or the symmetric frame's vector for a non-symmetric one.
bool sameField(const Vector3d& firmwareNt, const CalibrationProfile& p, const Vector3d& raw,
               QString* why)
{
    const Vector3d b = p.apply(raw);
    const auto sym = symmetricEquivalent(p.correction);
    const Vector3d expected = sym->wasSymmetric ? b : sym->model.correct(raw * p.inputNtPerUnit);
    const double magnitudeError = std::abs(firmwareNt.norm() - b.norm()) / b.norm();
    const double vectorError = (firmwareNt - expected).norm() / b.norm();
    *why = QStringLiteral("firmware (%1, %2, %3) nT, MagBench (%4, %5, %6) nT: |B| error %7, "
                          "vector error %8")
               .arg(firmwareNt[0])
               .arg(firmwareNt[1])
               .arg(firmwareNt[2])
               .arg(expected[0])
               .arg(expected[1])
               .arg(expected[2])
               .arg(magnitudeError)
               .arg(vectorError);
    return magnitudeError < 1e-6 && vectorError < 1e-6;
}

float floatAt(const QByteArray& bytes, int offset)
{
    std::uint32_t bits = 0;
    for (int i = 0; i < 4; ++i)
        bits |= std::uint32_t(static_cast<unsigned char>(bytes[offset + i])) << (8 * i);
    return std::bit_cast<float>(bits);
}

/// A Mission Planner .param file as its loader reads it: # lines skipped, NAME and VALUE split
/// on space, comma or tab.
QMap<QString, double> readParam(const QByteArray& text, QStringList* order)
{
    QMap<QString, double> params;
    for (const QString& line : QString::fromUtf8(text).split('\n', Qt::SkipEmptyParts)) {
        if (line.startsWith('#'))
            continue;
        const QStringList t = line.split(QRegularExpression("[ ,\t]"), Qt::SkipEmptyParts);
        if (t.size() != 2)
            return {};
        params.insert(t[0], t[1].toDouble());
        *order << t[0];
    }
    return params;
}

/// ArduPilot's correct_field(), in mGauss, for COMPASS_SCALE bounds [scaleMin, scaleMax].
Vector3d arduPilotCorrect(const QMap<QString, double>& p, const QString& n, Vector3d mag,
                          double scaleMin, double scaleMax)
{
    auto v = [&](const QString& name) { return p.value("COMPASS_" + name.arg(n)); };
    Vector3d dia(v("DIA%1_X"), v("DIA%1_Y"), v("DIA%1_Z"));
    if (dia.isZero())
        dia = Vector3d::Ones();
    const Vector3d odi(v("ODI%1_X"), v("ODI%1_Y"), v("ODI%1_Z"));
    mag += Vector3d(v("OFS%1_X"), v("OFS%1_Y"), v("OFS%1_Z"));
    const double scale = v("SCALE%1");
    if (scale >= scaleMin && scale <= scaleMax)
        mag *= scale;
    Matrix3d m;
    m << dia.x(), odi.x(), odi.y(), odi.x(), dia.y(), odi.z(), odi.y(), odi.z(), dia.z();
    return m * mag;
}

/// A QGroundControl .params file: TAB-separated sysid, compid, name, value, type.
QMap<QString, QStringList> readParams(const QByteArray& text)
{
    QMap<QString, QStringList> params;
    for (const QString& line : QString::fromUtf8(text).split('\n', Qt::SkipEmptyParts)) {
        if (line.startsWith('#'))
            continue;
        const QStringList f = line.split('\t');
        if (f.size() != 5)
            return {};
        params.insert(f[2], f);
    }
    return params;
}

/// The numbers of `static const float NAME[3] = {…};` in a C header.
Vector3d cArray(const QByteArray& header, const QString& name)
{
    const auto m = QRegularExpression(name + R"(\[3\] = \{([^}]*)\})").match(header);
    const QStringList t = m.captured(1).remove('f').split(',');
    return t.size() == 3 ? Vector3d(t[0].toDouble(), t[1].toDouble(), t[2].toDouble())
                         : Vector3d::Constant(std::nan(""));
}

} // namespace

class TestExport : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void formatNamesRoundTrip()
    {
        for (const auto f : {ExportFormat::MotionCal, ExportFormat::ArduPilot, ExportFormat::Px4,
                             ExportFormat::CHeader, ExportFormat::Json})
            QCOMPARE(formatFromName(formatName(f)), std::optional(f));
        QCOMPARE(formatNames(), QStringList({"motioncal", "ardupilot", "px4", "c-header", "json"}));
        QVERIFY(!formatFromName("mavlink"));
        QVERIFY(!formatFromName(""));
    }

    void symmetricEquivalentOfATriangularMatrix()
    {
        for (const Case& c : cases()) {
            const Matrix3d& a = c.profile.correction.matrix();
            const auto s = symmetricEquivalent(c.profile.correction);
            QVERIFY(s);
            const Matrix3d& sm = s->model.matrix();
            const Matrix3d& r = s->rotation;
            QVERIFY((sm - sm.transpose()).norm() <= 1e-12 * sm.norm());
            QVERIFY(Eigen::SelfAdjointEigenSolver<Matrix3d>(sm).eigenvalues().minCoeff() > 0.0);
            QVERIFY((r.transpose() * r - Matrix3d::Identity()).norm() < 1e-12);
            QVERIFY((r * sm - a).norm() < 1e-12 * a.norm());
            QCOMPARE(s->model.offset(), c.profile.correction.offset());
            QCOMPARE(s->wasSymmetric, c.profile.model == "affine12");
            if (s->wasSymmetric) {
                QCOMPARE(sm, a);
                QCOMPARE(r, Matrix3d::Identity());
            }
            std::mt19937_64 rng(3);
            std::normal_distribution<double> g;
            for (int i = 0; i < 50; ++i) {
                const Vector3d x(g(rng), g(rng), g(rng));
                QVERIFY(std::abs((sm * x).norm() - (a * x).norm()) < 1e-12 * (a * x).norm());
            }
        }
    }

    void symmetricEquivalentOfAReflection()
    {
        const Matrix3d a = Vector3d(1.0, 2.0, -3.0).asDiagonal();
        const auto s = symmetricEquivalent(AffineModel(a, Vector3d::Zero()));
        QVERIFY(s);
        QVERIFY(!s->wasSymmetric); // symmetric, but not positive-definite
        QVERIFY((s->model.matrix() - Matrix3d(Vector3d(1.0, 2.0, 3.0).asDiagonal())).norm() <
                1e-12);
        QVERIFY((s->rotation - Matrix3d(Vector3d(1.0, 1.0, -1.0).asDiagonal())).norm() < 1e-12);
    }

    void motionCalTestVectors()
    {
        // protocols.md §1.4: identity with B = 50 µT, and the [computed] test vector.
        CalibrationProfile identity = baseProfile("offset", "uT", 1000.0);
        identity.referenceFieldNt = 50000.0;
        ExportResult r = exportProfile(identity, ExportFormat::MotionCal);
        QVERIFY2(r.ok, qPrintable(r.error));
        QCOMPARE(r.bytes.toHex().toUpper(), QByteArray("7554") + QByteArray(72, '0') +
                                                "000048420000803F0000803F0000803F" +
                                                QByteArray(24, '0') + "6AA4");

        CalibrationProfile p = baseProfile("affine12", "uT", 1000.0);
        Matrix3d invW;
        invW << 1, 0.02, -0.01, 0.02, 0.98, 0.005, -0.01, 0.005, 1.03;
        p.correction = AffineModel(invW, Vector3d(10000, -20000, 30000));
        p.referenceFieldNt = 45000.0;
        r = exportProfile(p, ExportFormat::MotionCal);
        QVERIFY2(r.ok, qPrintable(r.error));
        QCOMPARE(r.bytes.toHex().toUpper(),
                 QByteArray("7554000000000000000000000000000000000000000000000000"
                            "000020410000A0C10000F04100003442"
                            "0000803F48E17A3F0AD7833F0AD7A33C0AD723BC0AD7A33B22E6"));
        QCOMPARE(CalibrationPacket::crc16(r.bytes), std::uint16_t(0));
    }

    void motionCalFirmwareReproduces()
    {
        for (const Case& c : cases()) {
            const ExportResult r = exportProfile(c.profile, ExportFormat::MotionCal);
            QVERIFY2(r.ok, qPrintable(r.error));
            QVERIFY(CalibrationPacket::fromBytes(r.bytes));
            QCOMPARE(r.bytes.size(), 68);
            float cal[16];
            for (int i = 0; i < 16; ++i)
                cal[i] = floatAt(r.bytes, 2 + 4 * i);
            QCOMPARE(cal[9], float(c.profile.referenceFieldNt / 1000.0));
            const bool counts = c.profile.inputUnits == "counts";
            for (const Vector3d& raw : rawSamples(c.profile)) {
                // NXPMotionSense.h takes counts of 0.1 µT; Adafruit's calibrate() takes µT.
                const Vector3d ut = counts ? Vector3d(raw * 0.1)
                                           : Vector3d(raw * c.profile.inputNtPerUnit / 1000.0);
                const double x = ut.x() - cal[6], y = ut.y() - cal[7], z = ut.z() - cal[8];
                const Vector3d m(x * cal[10] + y * cal[13] + z * cal[14],
                                 x * cal[13] + y * cal[11] + z * cal[15],
                                 x * cal[14] + y * cal[15] + z * cal[12]);
                QString why;
                QVERIFY2(sameField(m * 1000.0, c.profile, raw, &why),
                         qPrintable(c.name + ": " + why));
            }
            QVERIFY(r.notes.join(' ').contains(c.profile.model == "paper9"
                                                   ? "the output frame is the symmetric one"
                                                   : "the profile's own frame"));
        }
    }

    void arduPilotFirmwareReproduces()
    {
        for (const Case& c : cases()) {
            for (int instance = 1; instance <= 3; ++instance) {
                ExportOptions options;
                options.instance = instance;
                const ExportResult r = exportProfile(c.profile, ExportFormat::ArduPilot, options);
                QVERIFY2(r.ok, qPrintable(r.error));
                QStringList order;
                const auto params = readParam(r.bytes, &order);
                QCOMPARE(params.size(), 10);
                QStringList sorted = order;
                sorted.sort();
                QCOMPARE(order, sorted);
                const QString n = instance == 1 ? QString() : QString::number(instance);
                QVERIFY(params.contains("COMPASS_OFS" + n + "_Z"));
                QVERIFY(params.contains("COMPASS_SCALE" + n));
                for (const Vector3d& raw : rawSamples(c.profile)) {
                    const Vector3d mg = raw * c.profile.inputNtPerUnit / 100.0;
                    // Both bounds ArduPilot versions use for COMPASS_SCALE.
                    for (const auto& [lo, hi] : {std::pair(1 / 1.5, 1.5), std::pair(0.85, 1.4)}) {
                        QString why;
                        QVERIFY2(sameField(arduPilotCorrect(params, n, mg, lo, hi) * 100.0,
                                           c.profile, raw, &why),
                                 qPrintable(c.name + ": " + why));
                    }
                }
                const double scale = params.value("COMPASS_SCALE" + n);
                QVERIFY(scale == 0.0 || (scale >= 0.85 && scale <= 1.3));
                QCOMPARE(r.notes.join(' ').contains("COMPASS_SCALE is 0"), scale == 0.0);
            }
        }
        // A 0.6 common scale cannot be COMPASS_SCALE.
        QCOMPARE(exportProfile(cases()[4].profile, ExportFormat::ArduPilot)
                     .bytes.contains("COMPASS_SCALE,0\n"),
                 true);
    }

    void arduPilotWarnsOfLargeOffsets()
    {
        CalibrationProfile p = affine12(9, "uT", 1000.0);
        p.correction = AffineModel(p.correction.matrix(), Vector3d(250000, 0, 0)); // 2500 mG
        const ExportResult r = exportProfile(p, ExportFormat::ArduPilot);
        QVERIFY(r.ok);
        QVERIFY(r.bytes.contains("COMPASS_OFS_X,-2500\n"));
        QVERIFY2(r.notes.join(' ').contains("COMPASS_OFFS_MAX"), qPrintable(r.notes.join('\n')));
        QVERIFY(!r.notes.join(' ').contains("arming window"));
        p.referenceFieldNt = 10000.0;
        QVERIFY(exportProfile(p, ExportFormat::ArduPilot).notes.join(' ').contains("arming"));
    }

    void px4FirmwareReproduces()
    {
        for (const Case& c : cases()) {
            for (int instance = 0; instance <= 3; ++instance) {
                ExportOptions options;
                options.instance = instance;
                // PX4 ties a calibration to its sensor by CAL_MAGn_ID: none, no file.
                QVERIFY(!exportProfile(c.profile, ExportFormat::Px4, options).ok);
                options.deviceId = instance == 3 ? 3000000000u // above INT32_MAX
                                                 : 396825u + static_cast<unsigned>(instance);
                const ExportResult r = exportProfile(c.profile, ExportFormat::Px4, options);
                QVERIFY2(r.ok, qPrintable(r.error));
                QVERIFY(r.bytes.contains("# Vehicle-Id Component-Id Name Value Type\n"));
                const auto params = readParams(r.bytes);
                QCOMPARE(params.size(), 10);
                QCOMPARE(r.parameters.size(), std::size_t(10));
                const QString pre = QStringLiteral("CAL_MAG%1_").arg(instance);
                auto v = [&](const char* name) {
                    const QStringList f = params.value(pre + name);
                    return f.size() == 5 && f[0] == "1" && f[1] == "1" && f[4] == "9"
                               ? f[3].toDouble()
                               : std::nan("");
                };
                {
                    const QStringList id = params.value(pre + "ID");
                    QCOMPARE(id.value(4), QString("6"));
                    QCOMPARE(static_cast<std::uint32_t>(id.value(3).toInt()), *options.deviceId);
                }
                Matrix3d s;
                s << v("XSCALE"), v("XODIAG"), v("YODIAG"), v("XODIAG"), v("YSCALE"), v("ZODIAG"),
                    v("YODIAG"), v("ZODIAG"), v("ZSCALE");
                const Vector3d off(v("XOFF"), v("YOFF"), v("ZOFF"));
                QVERIFY(s.allFinite() && off.allFinite());
                QVERIFY(s.diagonal().minCoeff() > 0.0); // set_scale rejects ≤ 0
                for (const Vector3d& raw : rawSamples(c.profile)) {
                    const Vector3d gauss = raw * c.profile.inputNtPerUnit / 1e5;
                    QString why;
                    QVERIFY2(sameField(s * (gauss - off) * 1e5, c.profile, raw, &why),
                             qPrintable(c.name + ": " + why));
                }
            }
        }
    }

    void px4WarnsOfChangesItIgnores()
    {
        CalibrationProfile p = baseProfile("offset", "gauss", 1e5);
        p.correction = AffineModel(Matrix3d::Identity(), Vector3d(500, 0, 0)); // 0.005 G
        ExportOptions o;
        o.deviceId = 396825u;
        const ExportResult r = exportProfile(p, ExportFormat::Px4, o);
        QVERIFY(r.ok);
        QVERIFY2(r.notes.join(' ').contains("PX4 ignores a change of offset"),
                 qPrintable(r.notes.join('\n')));
        QVERIFY(!r.notes.join(' ').contains("change of scale"));
    }

    void cHeaderCompilesAndReproduces()
    {
        QString cc;
        for (const char* name : {"cc", "gcc", "clang"})
            if (cc.isEmpty())
                cc = QStandardPaths::findExecutable(name);
        if (cc.isEmpty())
            QSKIP("no C compiler (cc, gcc, clang) found");
        QTemporaryDir dir;
        const QString program = testsupport::writeFile(dir.filePath("main.c"), R"(
#include <stdio.h>
#include "calibration.h"
#include "calibration.h" /* twice: the guard must hold */
int main(void)
{
    float raw[3], out[3];
    magbench_apply(MAGBENCH_TEST_RAW, out);
    printf("%.9g %.9g %.9g %d\n", out[0], out[1], out[2], magbench_self_test());
    while (scanf("%f %f %f", &raw[0], &raw[1], &raw[2]) == 3) {
        magbench_apply(raw, out);
        printf("%.9g %.9g %.9g\n", out[0], out[1], out[2]);
    }
    return 0;
}
)");
        for (const Case& c : cases()) {
            const ExportResult r = exportProfile(c.profile, ExportFormat::CHeader);
            QVERIFY2(r.ok, qPrintable(r.error));
            testsupport::writeFile(dir.filePath("calibration.h"), r.bytes);
            QVERIFY(r.bytes.contains("SN-* /42"));
            QVERIFY(r.bytes.contains("2026-03-04T05:06:07Z"));
            QVERIFY(r.bytes.contains("paper9") || r.bytes.contains("affine12"));

            QProcess build;
            build.setWorkingDirectory(dir.path());
            build.start(cc, {"-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror", "-o", "prog",
                             program});
            QVERIFY(build.waitForFinished(60000));
            QVERIFY2(build.exitCode() == 0, build.readAllStandardError().constData());

            const std::vector<Vector3d> raws = rawSamples(c.profile, 50);
            QByteArray input;
            for (const Vector3d& raw : raws)
                input += QByteArray::number(raw[0], 'g', 9) + ' ' +
                         QByteArray::number(raw[1], 'g', 9) + ' ' +
                         QByteArray::number(raw[2], 'g', 9) + '\n';
            QProcess run;
            run.start(dir.filePath("prog"), {});
            QVERIFY(run.waitForStarted());
            run.write(input);
            run.closeWriteChannel();
            QVERIFY(run.waitForFinished(30000));
            QCOMPARE(run.exitCode(), 0);
            const QList<QByteArray> lines = run.readAllStandardOutput().trimmed().split('\n');
            QCOMPARE(lines.size(), qsizetype(raws.size() + 1));

            const double k = c.profile.inputNtPerUnit;
            const Vector3d testRaw = cArray(r.bytes, "MAGBENCH_TEST_RAW");
            const Vector3d testOut = cArray(r.bytes, "MAGBENCH_TEST_OUT");
            const Vector3d magbench = c.profile.apply(testRaw) / k;
            QVERIFY((testOut - magbench).norm() < 1e-8 * magbench.norm());
            QVERIFY2(r.bytes.contains("raw (" + QByteArray::number(testRaw[0], 'g', 9)),
                     "the test vector is also in the comment");
            // Float arithmetic on raw numbers several times the field: 1e-5 of |B|.
            auto parse = [](const QByteArray& line) {
                const QList<QByteArray> t = line.split(' ');
                return Vector3d(t.value(0).toDouble(), t.value(1).toDouble(),
                                t.value(2).toDouble());
            };
            QVERIFY2((parse(lines[0]) - testOut).norm() < 1e-5 * testOut.norm(), lines[0]);
            QCOMPARE(lines[0].split(' ').value(3), QByteArray("1")); // magbench_self_test()
            for (std::size_t i = 0; i < raws.size(); ++i) {
                // The raw number as the C program read it, as a float.
                const Vector3d raw = raws[i].cast<float>().cast<double>();
                const Vector3d expected = c.profile.apply(raw) / k; // the profile's own frame
                QVERIFY2((parse(lines[int(i) + 1]) - expected).norm() < 1e-5 * expected.norm(),
                         qPrintable(c.name + ": " + lines[int(i) + 1]));
            }
        }
    }

    void jsonIsTheProfile()
    {
        const CalibrationProfile p = cases()[0].profile;
        const ExportResult r = exportProfile(p, ExportFormat::Json);
        QVERIFY(r.ok);
        QVERIFY(r.bytes.contains("\n    \"format\": \"magbench-profile\""));
        QString error;
        const auto back =
            CalibrationProfile::fromJson(QJsonDocument::fromJson(r.bytes).object(), &error);
        QVERIFY2(back, qPrintable(error));
        for (const Vector3d& raw : rawSamples(p, 10))
            QVERIFY((back->apply(raw) - p.apply(raw)).norm() < 1e-9 * p.apply(raw).norm());
    }
};

QTEST_GUILESS_MAIN(TestExport)
#include "tst_export.moc"
