#include "TestSupport.h"

#include "calibration/RecordingCalibration.h"
#include "profile/CalibrationProfile.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <csignal>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace magbench;

/// The profile file: what it keeps, how it refuses a bad one, and how an older one is read.
class TestProfile : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QJsonObject m_good; ///< a real calibration's profile, as JSON

    static QJsonObject set(QJsonObject o, const QString& path, const QJsonValue& v)
    {
        // "a.b" sets a member of a member; a value of undefined removes it.
        const QString head = path.section('.', 0, 0), rest = path.section('.', 1);
        if (rest.isEmpty()) {
            if (v.isUndefined())
                o.remove(head);
            else
                o.insert(head, v);
            return o;
        }
        o.insert(head, set(o.value(head).toObject(), rest, v));
        return o;
    }

private Q_SLOTS:
    void initTestCase()
    {
        CalibrationOptions options;
        const RecordingCalibration run = calibrateRecording(
            MAGBENCH_SOURCE_DIR "/tests/data/sunsided_set2_full_sphere_hmc5883l_gauss.csv", "auto",
            options);
        QVERIFY2(run.ok, qPrintable(run.error));
        CalibrationProfile p = CalibrationProfile::fromCalibration(run.result, run.units, "HMC-7",
                                                                   "unknown (scale not absolute)");
        p.operatorName = "A. Technician";
        p.recording = "/data/hmc7.csv";
        m_good = p.toJson();
    }

    void whatALabNeedsIsKept()
    {
        const QString path = m_dir.filePath("good.json");
        const auto p = CalibrationProfile::fromJson(m_good, nullptr);
        QVERIFY(p);
        QString error;
        QVERIFY2(p->save(path, &error), qPrintable(error));
        const auto back = CalibrationProfile::load(path, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->sensorId, QString("HMC-7"));
        QCOMPARE(back->operatorName, QString("A. Technician"));
        QCOMPARE(back->recording, QString("/data/hmc7.csv"));
        QCOMPARE(back->inputUnits, QString("gauss"));
        QCOMPARE(back->model, QString("paper9"));
        // How the samples were weighed, as the calibration chose it (issue 21).
        QCOMPARE(back->weighting, p->weighting);
        QVERIFY(sampleweighting::fromName(back->weighting).has_value());
        QCOMPARE(back->quality.value("weighting").toString(), back->weighting);
        QVERIFY(back->quality.value("converged").toBool());
        QVERIFY(back->software.startsWith("magbench "));
        QCOMPARE(back->created.toSecsSinceEpoch(), p->created.toSecsSinceEpoch());
        QCOMPARE(back->parameterNames, p->parameterNames);
        QCOMPARE(back->parameterNames.last(), QString("field_nT")); // the model's order, kept
        for (int i = 0; i < p->parameterNames.size(); ++i) {
            QCOMPARE(back->parameters[i], p->parameters[i]);
            QCOMPARE(back->sigma[i], p->sigma[i]);
        }
        QVERIFY((back->correction.matrix() - p->correction.matrix()).norm() == 0.0);
        QVERIFY(back->quality.value("gates").toArray().size() == 8);
        QVERIFY(back->quality.value("model_ladder").toObject().contains("recommended"));
        QCOMPARE(back->quality.value("samples_total").toInt(),
                 p->quality.value("samples_total").toInt());
        QCOMPARE(back->migratedFrom, 0);
        // Atomic: the file is whole, and nothing else is left beside it.
        QCOMPARE(QDir(m_dir.path()).entryList(QDir::Files), QStringList{"good.json"});
    }

    void aBadProfileIsNamed_data()
    {
        QTest::addColumn<QJsonObject>("profile");
        QTest::addColumn<QString>("says");
        const QJsonArray mirror{QJsonArray{-1.0, 0.0, 0.0}, QJsonArray{0.0, 1.0, 0.0},
                                QJsonArray{0.0, 0.0, 1.0}};
        const QJsonArray flat{QJsonArray{1.0, 0.0, 0.0}, QJsonArray{0.0, 1.0, 0.0},
                              QJsonArray{0.0, 0.0, 0.0}};
        QTest::newRow("format") << set(m_good, "format", "something") << "not a MagBench profile";
        QTest::newRow("version text") << set(m_good, "version", "2") << "whole number";
        QTest::newRow("newer") << set(m_good, "version", 3) << "newer";
        QTest::newRow("version 0") << set(m_good, "version", 0) << "not supported";
        QTest::newRow("offset size")
            << set(m_good, "correction.offset_nT", QJsonArray{1.0, 2.0}) << "offset_nT";
        QTest::newRow("offset text")
            << set(m_good, "correction.offset_nT", QJsonArray{1.0, "2", 3.0}) << "offset_nT";
        QTest::newRow("matrix missing")
            << set(m_good, "correction.matrix", QJsonValue::Undefined) << "3 rows of 3";
        QTest::newRow("matrix singular") << set(m_good, "correction.matrix", flat) << "singular";
        QTest::newRow("matrix mirrors")
            << set(m_good, "correction.matrix", mirror) << "not positive definite";
        QTest::newRow("units") << set(m_good, "input_units.nT_per_unit", -3) << "nT_per_unit";
        QTest::newRow("units name") << set(m_good, "input_units.name", 7) << "input_units.name";
        QTest::newRow("sensor id") << set(m_good, "sensor.id", 42) << "sensor.id";
        QTest::newRow("date") << set(m_good, "created", "yesterday") << "yesterday";
        QTest::newRow("model") << set(m_good, "model", "magic") << "magic";
        QTest::newRow("weighting") << set(m_good, "weighting", "heavy")
                                   << "\"weighting\" must be \"equal\" or \"balanced\"";
        QTest::newRow("weighting number") << set(m_good, "weighting", 2) << "\"weighting\"";
        QTest::newRow("field") << set(m_good, "reference_field_nT", "50000")
                               << "reference_field_nT";
        QTest::newRow("field zero") << set(m_good, "reference_field_nT", 0) << "reference_field_nT";
        QTest::newRow("parameter text") << set(m_good, "parameters.kx", "1.0") << "\"kx\"";
        QTest::newRow("negative sigma") << set(m_good, "uncertainty.ky", -1) << "\"ky\"";
        QTest::newRow("parameters") << set(m_good, "parameters", 5) << "\"parameters\"";
        // Wrong types are refused by name, never read as a default (issue 12).
        QTest::newRow("units as text")
            << set(m_good, "input_units.nT_per_unit", "100") << "nT_per_unit must be a number";
        QTest::newRow("units object as text")
            << set(m_good, "input_units", "uT") << "input_units must be an object";
        QTest::newRow("operator as number")
            << set(m_good, "operator", 7) << "\"operator\" must be text";
        // Values no magnetometer can have are refused on reading: docs/profile-format.md.
        const QJsonArray huge{QJsonArray{1e300, 0.0, 0.0}, QJsonArray{0.0, 1e300, 0.0},
                              QJsonArray{0.0, 0.0, 1e300}};
        QTest::newRow("offset 1e308")
            << set(m_good, "correction.offset_nT", QJsonArray{1e308, 0.0, 0.0})
            << "beyond any magnetometer's range";
        QTest::newRow("matrix 1e300")
            << set(m_good, "correction.matrix", huge) << "correction.matrix scales by";
        QTest::newRow("units 1e300")
            << set(m_good, "input_units.nT_per_unit", 1e300) << "nT_per_unit must be a number from";
        QTest::newRow("field 1e300") << set(m_good, "reference_field_nT", 1e300)
                                     << "reference_field_nT must be a number from 1 to";
        QTest::newRow("parameter 1e300")
            << set(m_good, "parameters.qx_nT", 1e300) << "\"qx_nT\" is 1e+300";
        QTest::newRow("version 1e300") << set(m_good, "version", 1e300) << "version 1e+300";
        // A sensor id that would start a new line in a firmware file is refused.
        QTest::newRow("sensor id with CR") << set(m_good, "sensor.id", "HMC-1\rARMING_CHECK,0")
                                           << "sensor.id holds control characters";
        QTest::newRow("operator with ESC")
            << set(m_good, "operator", "\x1b[2J") << "control characters";
    }

    void aBadProfileIsNamed()
    {
        QFETCH(QJsonObject, profile);
        QFETCH(QString, says);
        QString error;
        QVERIFY(!CalibrationProfile::fromJson(profile, &error));
        QVERIFY2(error.contains(says), qPrintable(error));
        // The same through a file: the message names the file too.
        const QString path =
            testsupport::writeFile(m_dir.filePath("bad.json"), QJsonDocument(profile).toJson());
        QVERIFY(!CalibrationProfile::load(path, &error));
        QVERIFY2(error.startsWith(path) && error.contains(says), qPrintable(error));
    }

    void notJsonAtAll()
    {
        QString error;
        const QString path = testsupport::writeFile(m_dir.filePath("junk.json"), "\x01\x02{{");
        QVERIFY(!CalibrationProfile::load(path, &error));
        QVERIFY(error.contains("not JSON"));
        QVERIFY(!CalibrationProfile::load(m_dir.filePath("absent.json"), &error));
        QVERIFY(error.contains("cannot be read"));
        // JSON that is not an object: said so, not "not JSON (no error occurred)".
        const QString array = testsupport::writeFile(m_dir.filePath("array.json"), "[1, 2, 3]");
        QVERIFY(!CalibrationProfile::load(array, &error));
        QVERIFY2(error.contains("JSON, but not an object") && !error.contains("no error"),
                 qPrintable(error));
    }

    void aProfileWithoutWeightingWasWeighedAlike()
    {
        // Before issue 21 there was no key: every fit weighed its samples alike.
        QJsonObject old = m_good;
        old.remove("weighting");
        const auto p = CalibrationProfile::fromJson(old, nullptr);
        QVERIFY(p);
        QCOMPARE(p->weighting, QString("equal"));
        QCOMPARE(p->toJson().value("weighting").toString(), QString("equal"));
    }

    void undeterminedParametersStayNull()
    {
        QJsonObject o = set(m_good, "parameters.alpha_rad", QJsonValue::Null);
        o = set(o, "uncertainty.alpha_rad", QJsonValue::Null);
        const auto p = CalibrationProfile::fromJson(o, nullptr);
        QVERIFY(p);
        const int i = static_cast<int>(p->parameterNames.indexOf("alpha_rad"));
        QVERIFY(std::isnan(p->parameters[i]) && std::isnan(p->sigma[i]));
        QVERIFY(p->toJson().value("parameters").toObject().value("alpha_rad").isNull());
    }

    void versionOneIsMigrated()
    {
        // A version 1 file as MagBench 0.1 wrote it: no operator, no recording.
        QJsonObject v1 = set(m_good, "version", 1);
        v1.remove("operator");
        v1.remove("recording");
        const QString path =
            testsupport::writeFile(m_dir.filePath("v1.json"), QJsonDocument(v1).toJson());
        QString error;
        const auto p = CalibrationProfile::load(path, &error);
        QVERIFY2(p, qPrintable(error));
        QCOMPARE(p->migratedFrom, 1);
        QVERIFY(p->operatorName.isEmpty() && p->recording.isEmpty());
        QCOMPARE(p->sensorId, QString("HMC-7"));
        // Saved again, it is a current profile.
        QVERIFY(p->save(path, &error));
        const auto again = CalibrationProfile::load(path, &error);
        QVERIFY(again);
        QCOMPARE(again->migratedFrom, 0);
        QCOMPARE(again->toJson().value("version").toInt(), CalibrationProfile::kVersion);
    }

    void aSaveCutOffHalfWayLeavesThePreviousProfileWhole()
    {
        // The disk takes only the first 300 bytes of the new profile (a file-size limit, which
        // binds root too), as when it fills up or the power goes mid-write.
        QTemporaryDir dir;
        const QString path = dir.filePath("p.json");
        QString error;
        auto before = CalibrationProfile::fromJson(m_good, nullptr);
        QVERIFY2(before->save(path, &error), qPrintable(error));
        const QByteArray whole = [&] {
            QFile f(path);
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        }();
        QVERIFY(whole.size() > 1000);
        auto after = *before;
        after.sensorId = "HMC-8";
        rlimit old{};
        QCOMPARE(getrlimit(RLIMIT_FSIZE, &old), 0);
        const auto previousHandler = std::signal(SIGXFSZ, SIG_IGN); // a short write, not a kill
        rlimit small = old;
        small.rlim_cur = 300;
        QCOMPARE(setrlimit(RLIMIT_FSIZE, &small), 0);
        const bool saved = after.save(path, &error);
        setrlimit(RLIMIT_FSIZE, &old);
        std::signal(SIGXFSZ, previousHandler);
        QVERIFY(!saved);
        QVERIFY2(error.contains("cannot be written"), qPrintable(error));
        // The file is the previous profile, byte for byte, and no half-written one lies beside.
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), whole);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"p.json"});
        const auto back = CalibrationProfile::load(path, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->sensorId, QString("HMC-7"));
    }

    void leftoversOfAKilledWriteAreRemoved()
    {
        // A write killed between its temporary file and the rename leaves that file: the next
        // write of the same profile removes it, and leaves alone one whose process still runs.
        QTemporaryDir dir;
        const QString path = dir.filePath("p.json");
        const pid_t child = fork();
        if (child == 0)
            _exit(0);
        QVERIFY(child > 0);
        waitpid(child, nullptr, 0); // gone: its pid names no process now
        const QString dead = QStringLiteral("p.json.magbench-tmp-%1-0badf00d").arg(child);
        const QString live = QStringLiteral("p.json.magbench-tmp-%1-0000beef").arg(getppid());
        const QString other = QStringLiteral("q.json.magbench-tmp-%1-00000001").arg(child);
        for (const QString& name : {dead, live, other})
            testsupport::writeFile(dir.filePath(name), "{\"half\":");
        const auto p = CalibrationProfile::fromJson(m_good, nullptr);
        QString error;
        QVERIFY2(p->save(path, &error), qPrintable(error));
        QStringList left = QDir(dir.path()).entryList(QDir::Files);
        left.sort();
        QCOMPARE(left, QStringList({"p.json", live, other}));
        // Written through a link to its target; the mode of an existing file is kept.
        QVERIFY(QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner));
        QVERIFY(QFile::link(path, dir.filePath("link.json")));
        QVERIFY2(p->save(dir.filePath("link.json"), &error), qPrintable(error));
        QVERIFY(QFileInfo(dir.filePath("link.json")).isSymLink());
        struct stat st
        {
        };
        QCOMPARE(::stat(QFile::encodeName(path).constData(), &st), 0);
        QCOMPARE(st.st_mode & 0777, 0600u);
        // A device is written to, never replaced: /dev/full says it is full.
        QVERIFY(QFile::link("/dev/full", dir.filePath("full.json")));
        QVERIFY(!p->save(dir.filePath("full.json"), &error));
        QVERIFY2(error.contains("No space left on device"), qPrintable(error));
        QVERIFY(QFileInfo("/dev/full").exists() && !QFileInfo("/dev/full").isFile());
    }

    void anUnwritablePathSaysSo()
    {
        const auto p = CalibrationProfile::fromJson(m_good, nullptr);
        QString error;
        QVERIFY(!p->save("/nonexistent/dir/p.json", &error));
        QVERIFY(error.contains("cannot be written"));
    }
};

QTEST_GUILESS_MAIN(TestProfile)
#include "tst_profile.moc"
