#include "TestSupport.h"
#include "profile/CalibrationProfile.h"

#include <QDateTime>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

/// magbench-cli through its real executable.
class TestCli : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

    using Run = testsupport::Run;

    static Run cli(const QStringList& args)
    {
        return testsupport::run(QStringLiteral(MAGBENCH_CLI), args);
    }

    QString file(const QString& name, const QByteArray& content)
    {
        return testsupport::writeFile(m_dir.filePath(name), content);
    }

    static QJsonObject json(const Run& r) { return QJsonDocument::fromJson(r.out).object(); }

private Q_SLOTS:
    void paperJsonHasEverySection()
    {
        const Run r = cli({"paper", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = json(r);
        for (const char* key : {"raw", "fit_known_offset", "fit_free_offset",
                                "corrected_paper_estimates", "corrected_own_estimates"})
            QVERIFY2(o.contains(key), key);
        const double shake1 = o["raw"]["sweep"]["1"]["shake_max_nT"].toDouble();
        QVERIFY(std::abs(shake1 - 109.50) < 0.01);
    }

    void paperTableShowsPaperBesideOurs()
    {
        const Run r = cli({"paper"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("109.50"));
        QVERIFY(r.out.contains("546.9"));
        QVERIFY(r.out.contains("identifiable: NO"));
        QVERIFY(r.out.contains("within 0.015"));
    }

    void simulateThenFitRecoversTheParameters()
    {
        const QString path = m_dir.filePath("sphere.csv");
        Run r = cli({"simulate", "--trajectory", "sphere", "--samples", "300", "--seed", "5",
                     "--out", path});
        QCOMPARE(r.code, 0);
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readLine().trimmed(), QByteArray("t,x,y,z,ref_x,ref_y,ref_z"));

        r = cli({"fit-reference", path, "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = json(r);
        QVERIFY(o["identifiable"].toBool());
        QVERIFY(std::abs(o["kz"].toDouble() - 1.109) < 1e-9);
        QVERIFY(std::abs(o["qy_nT"].toDouble() - 99.7) < 1e-6);
    }

    void yawRecordingNeedsOffsets()
    {
        const QString path = m_dir.filePath("yaw.csv");
        QCOMPARE(cli({"simulate", "--trajectory", "yaw", "--samples", "90", "--noise", "2", "--lsb",
                      "1", "--out", path})
                     .code,
                 0);
        Run r = cli({"fit-reference", path, "--json"});
        QCOMPARE(r.code, 0);
        QCOMPARE(json(r)["identifiable"].toBool(true), false);
        QCOMPARE(json(r)["undetermined"].toArray().size(), 6);

        r = cli({"fit-reference", path});
        QVERIFY(r.out.contains("undetermined"));
        QVERIFY(r.out.contains("advice"));

        r = cli({"fit-reference", path, "--fix-offset", "147,99.7,119.7", "--json"});
        QCOMPARE(r.code, 0);
        QVERIFY(json(r)["identifiable"].toBool());
        QVERIFY(std::abs(json(r)["kz"].toDouble() - 1.109) < 1e-3);
    }

    void simulateWithParamsFile()
    {
        const QString params = file("p.json", R"({"alpha":0.01,"beta":0.0,"gamma":-0.01,
            "kx":1.05,"ky":0.95,"kz":1.0,"qx_nT":10,"qy_nT":-20,"qz_nT":30})");
        const QString path = m_dir.filePath("custom.csv");
        QCOMPARE(cli({"simulate", "--params", params, "--samples", "50", "--out", path}).code, 0);
        const Run r = cli({"fit-reference", path, "--json"});
        QVERIFY(std::abs(json(r)["qz_nT"].toDouble() - 30.0) < 1e-6);
    }

    void calibrateWritesAProfileThatApplies()
    {
        const QString raw = m_dir.filePath("bench.csv");
        QCOMPARE(cli({"simulate", "--trajectory", "sphere", "--samples", "1500", "--noise", "3",
                      "--seed", "11", "--out", raw})
                     .code,
                 0);
        const QString profile = m_dir.filePath("bench.json");
        Run r = cli({"calibrate", raw, "--units", "nT", "--field", "50000", "--sensor-id", "SIM-1",
                     "--out", profile});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("Verdict: PASS"));
        QVERIFY(r.out.contains("recommended: paper9 with"));
        QVERIFY(r.out.contains("weights"));
        QVERIFY(r.out.contains("ppm"));
        QVERIFY(r.out.contains("″"));

        r = cli({"calibrate", raw, "--units", "nT", "--field", "50000", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject p = json(r);
        QCOMPARE(p["format"].toString(), QString("magbench-profile"));
        QCOMPARE(p["version"].toInt(), magbench::CalibrationProfile::kVersion);
        QCOMPARE(p["model"].toString(), QString("paper9"));
        // The weighting chosen, and every rung of the ladder with its own and its convergence.
        QVERIFY2(QStringList({"equal", "balanced"}).contains(p["weighting"].toString()),
                 qPrintable(p["weighting"].toString()));
        const QJsonObject ladder = p["quality"]["model_ladder"].toObject();
        QCOMPARE(ladder["recommended_weighting"].toString(), p["weighting"].toString());
        QCOMPARE(ladder["models"].toArray().size(), 8);
        for (const QJsonValue& rung : ladder["models"].toArray()) {
            QVERIFY(rung["weighting"].isString());
            QVERIFY(rung["converged"].toBool());
            QCOMPARE(rung["held_out_regions_rms_nT"].toArray().size(), 12);
        }
        QVERIFY(r.out.isEmpty() || !p["timing_ms"].toObject().isEmpty());
        QCOMPARE(p["reference_field_nT"].toDouble(), 50000.0);
        QVERIFY(std::abs(p["parameters"]["kz"].toDouble() - 1.109) < 1e-3);
        QVERIFY(p["uncertainty"]["alpha_rad"].toDouble() > 0.0);
        QCOMPARE(p["correction"]["matrix"].toArray().size(), 3);
        QVERIFY(p["quality"]["identifiable"].toBool());
        QVERIFY(p["quality"]["gates"].toArray().size() >= 7);
        const QJsonArray corr = p["correlation"]["matrix"].toArray();
        QCOMPARE(corr.size(), 10);
        QCOMPARE(corr[3].toArray()[3].toDouble(), 1.0);
        QVERIFY(std::abs(corr[3].toArray()[6].toDouble()) < 1.0);
        QVERIFY(!QDateTime::fromString(p["created"].toString(), Qt::ISODate).isNull());

        const QString corrected = m_dir.filePath("corrected.csv");
        r = cli({"apply", profile, raw, "--out", corrected});
        QCOMPARE(r.code, 0);
        QFile f(corrected);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readLine().trimmed(), QByteArray("t,x,y,z"));
        const QList<QByteArray> first = f.readLine().trimmed().split(',');
        const double norm =
            std::sqrt(std::pow(first[1].toDouble(), 2) + std::pow(first[2].toDouble(), 2) +
                      std::pow(first[3].toDouble(), 2));
        QVERIFY2(std::abs(norm - 50000.0) < 15.0, qPrintable(QString::number(norm)));
    }

    void everySavedCalibrationGoesIntoTheHistory()
    {
        const QString db = m_dir.filePath("history.sqlite");
        const QString data =
            MAGBENCH_SOURCE_DIR "/tests/data/sunsided_set2_full_sphere_hmc5883l_gauss.csv";
        for (int n = 1; n <= 2; ++n) {
            const Run r = cli({"calibrate", data, "--sensor-id", "HIST-1", "--out",
                               m_dir.filePath(QStringLiteral("h%1.json").arg(n)), "--history", db});
            QCOMPARE(r.code, 0);
            QVERIFY2(
                r.out.contains(QStringLiteral("History: calibration %1 of HIST-1").arg(n).toUtf8()),
                r.out.constData());
        }
        const Run none = cli({"calibrate", data, "--sensor-id", "HIST-1", "--out",
                              m_dir.filePath("h.json"), "--history", db, "--no-history"});
        QVERIFY(!none.out.contains("History:"));
        // Without a sensor id it is saved, but never filed under a made-up name.
        const Run anonymous =
            cli({"calibrate", data, "--out", m_dir.filePath("anon.json"), "--history", db});
        QCOMPARE(anonymous.code, 0);
        QVERIFY(QFile::exists(m_dir.filePath("anon.json")));
        QVERIFY2(anonymous.err.contains("not in the history") &&
                     anonymous.err.contains("--sensor-id"),
                 anonymous.err.constData());
        const Run sensors = cli({"history", "--db", db, "sensors"});
        QVERIFY2(sensors.out.contains("HIST-1") && !sensors.out.contains("unnamed"),
                 sensors.out.constData());
        // A history that cannot be written: the profile is saved all the same, and it says so.
        const Run bad = cli({"calibrate", data, "--out", m_dir.filePath("h3.json"), "--history",
                             "/nonexistent/dir/h.sqlite"});
        QCOMPARE(bad.code, 0);
        QVERIFY(QFile::exists(m_dir.filePath("h3.json")));
        QVERIFY2(bad.err.contains("not in the history"), bad.err.constData());
    }

    void calibrateFlagsAPoorRecording()
    {
        const QString raw = m_dir.filePath("yaw-only.csv");
        QCOMPARE(cli({"simulate", "--trajectory", "yaw", "--samples", "300", "--noise", "3",
                      "--out", raw})
                     .code,
                 0);
        const Run r = cli({"calibrate", raw, "--field", "50000"});
        QCOMPARE(r.code, 3); // ran, but gates failed
        QVERIFY(r.out.contains("Verdict: FAIL"));
        QVERIFY(r.out.contains("[FAIL] orientation coverage"));
    }

    void calibrateWithAReferenceMagnetometerColumn()
    {
        const QString raw = m_dir.filePath("with-f.csv");
        QCOMPARE(cli({"simulate", "--samples", "600", "--noise", "2", "--out", raw}).code, 0);
        // Add the magnitude a reference magnetometer beside the bench would read: 50 000 nT.
        QFile f(raw);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray text = f.readAll();
        f.close();
        text.replace("ref_z\n", "ref_z,f\n");
        text.replace("\n", ",50000\n");
        text.replace("ref_z,f,50000\n", "ref_z,f\n");
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(text);
        f.close();
        Run r = cli({"calibrate", raw, "--units", "nT", "--field", "column:f", "--json"});
        QCOMPARE(r.code, 0);
        QCOMPARE(json(r)["reference_field_nT"].toDouble(), 50000.0);
        QVERIFY(json(r)["reference_source"].toString().contains("column f"));
        r = cli({"calibrate", raw, "--field", "column:g"});
        QVERIFY(r.code != 0 && r.err.contains("no column"));
    }

    void calibrateWithTheWorldMagneticModel()
    {
        const Run r =
            cli({"calibrate",
                 QStringLiteral(MAGBENCH_SOURCE_DIR
                                "/tests/data/sunsided_set2_full_sphere_hmc5883l_gauss.csv"),
                 "--field", "wmm:48.1,11.6,500,2026-06-01", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject p = json(r);
        QVERIFY(std::abs(p["reference_field_nT"].toDouble() - 48793.1) < 0.5);
        QVERIFY(p["reference_source"].toString().startsWith("WMM2025"));
    }

    void serveSimThenRecordThenCalibrate()
    {
        // The simulated device as its own process, recorded by another, calibrated by a third.
        QProcess device;
        device.start(QStringLiteral(MAGBENCH_CLI),
                     {"serve-sim", "--protocol", "hmr2300-ascii", "--rate", "200", "--trajectory",
                      "sphere", "--noise", "10", "--seconds", "30"});
        QVERIFY(device.waitForReadyRead(10000));
        const QString path = QString::fromUtf8(device.readLine()).trimmed();
        QVERIFY2(path.startsWith("/dev/pts/"), qPrintable(path));

        const QString out = m_dir.filePath("recorded.csv");
        const Run r =
            cli({"record", "--port", path, "--baud", "9600", "--seconds", "3", "--out", out});
        device.terminate();
        device.waitForFinished(5000);
        QCOMPARE(r.code, 0);
        QVERIFY2(r.out.contains("(hmr2300-ascii)"), r.out.constData());
        QVERIFY2(r.out.contains("; nothing rejected"), r.out.constData());
        const int samples = QString::fromUtf8(r.out).section(' ', 1, 1).toInt();
        QVERIFY2(samples > 300, r.out.constData()); // ~200/s for ~3 s, after the port opens
        QVERIFY(QFile::exists(out + ".bytes"));

        const Run cal = cli({"calibrate", out, "--units", "nT", "--field", "50000", "--json"});
        QVERIFY2(cal.code == 0 || cal.code == 3, cal.err.constData());
        QVERIFY(std::abs(json(cal)["parameters"].toObject()["kz"].toDouble() - 1.109) < 0.01);
    }

    void writeBackOverAPtyIsConfirmed_data()
    {
        QTest::addColumn<QStringList>("fault");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("says");
        QTest::newRow("echoed") << QStringList{} << 0 << "Confirmed";
        QTest::newRow("one packet lost, retried")
            << QStringList{"--lose-calibrations", "1"} << 0 << "(attempt 2 of 2;";
        QTest::newRow("never echoed") << QStringList{"--lose-calibrations", "9"} << 4
                                      << "Not confirmed: the calibration was sent (sends: 2)";
    }

    void writeBackOverAPtyIsConfirmed()
    {
        QFETCH(QStringList, fault);
        QFETCH(int, code);
        QFETCH(QString, says);
        const QString profile = m_dir.filePath(
            QStringLiteral("write-%1.json")
                .arg(QString::fromLatin1(QTest::currentDataTag()).replace(' ', '-').remove(',')));
        const Run cal =
            cli({"calibrate",
                 MAGBENCH_SOURCE_DIR "/tests/data/sunsided_set2_full_sphere_hmc5883l_gauss.csv",
                 "--out", profile});
        QCOMPARE(cal.code, 0);
        // The firmware's side: the simulated magnetometer speaking MotionCal, in its own process.
        QProcess device;
        device.start(
            QStringLiteral(MAGBENCH_CLI),
            QStringList{"serve-sim", "--protocol", "motioncal", "--rate", "50", "--seconds", "30"} +
                fault);
        QVERIFY(device.waitForReadyRead(10000));
        const QString path = QString::fromUtf8(device.readLine()).trimmed();
        const Run r =
            cli({"write", profile, "--port", path, "--attempts", "2", "--timeout-ms", "700"});
        device.terminate();
        device.waitForFinished(5000);
        QVERIFY(!r.crashed);
        QCOMPARE(r.code, code);
        QVERIFY2(r.out.contains(says.toUtf8()), r.out.constData());
        QVERIFY2(r.out.contains("symmetric"), r.out.constData()); // paper9 goes out symmetric
    }

    void writeBackRefusesABadProfile()
    {
        const QString junk = m_dir.filePath("junk-profile.json");
        QFile f(junk);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"format\": \"magbench-profile\", \"version\": 2, \"correction\": {}}");
        f.close();
        const Run r = cli({"write", junk, "--port", "/dev/null"});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("offset_nT"), r.err.constData());
        QCOMPARE(r.err.count('\n'), 1);
        QCOMPARE(cli({"write", junk}).code, 2);
    }

    void demoRunsTheWholeJob()
    {
        const QString profile = m_dir.filePath("demo.json");
        const Run r = cli({"demo", "--speed", "4", "--seconds", "60", "--out", profile});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("Step 1/4"));
        QVERIFY(r.out.contains("Every gate passes"));
        QVERIFY(r.out.contains("Verdict: PASS"));
        // The paper's shake error of the default simulated bench: corrected ≥ 10× smaller.
        const auto m = QRegularExpression("shake error per 1° of turn: raw ([0-9.e+]+) nT, "
                                          "corrected ([0-9.e+-]+) nT")
                           .match(QString::fromUtf8(r.out));
        QVERIFY2(m.hasMatch(), r.out.constData());
        QVERIFY2(m.captured(1).toDouble() >= 10.0 * m.captured(2).toDouble(),
                 qPrintable(m.captured(0)));
        QFile f(profile);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject p = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(p["format"].toString(), QString("magbench-profile"));
        QVERIFY(p["quality"]["passed"].toBool());
    }

    void demoCutShortShowsTheGatesAsTheyStand()
    {
        const Run r = cli({"demo", "--seconds", "2", "--out", m_dir.filePath("short.json")});
        QCOMPARE(r.code, 3);
        QVERIFY(r.out.contains("Gave up; the gates as they stand"));
        QVERIFY(r.out.contains("[FAIL] orientation coverage"));
    }

    void recordFromAMissingPortSaysSo()
    {
        const Run r = cli({"record", "--port", "/dev/magbench-none", "--seconds", "1", "--out",
                           m_dir.filePath("none.csv")});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("no such port"));
    }

    void badInputFailsWithOneLine_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QString words =
            file("words.csv", "x,y,z,ref_x,ref_y,ref_z\n1,2,3,4,5,6\n1,two,3,4,5,6\n");
        const QString nan =
            file("nan.csv", "x,y,z,ref_x,ref_y,ref_z\n1,2,3,4,5,6\nnan,2,3,4,5,6\n");
        const QString noRef = file("noref.csv", "x,y,z\n1,2,3\n");
        const QString few = file("few.csv", "x,y,z,ref_x,ref_y,ref_z\n1,2,3,4,5,6\n2,3,4,5,6,7\n");
        const QString garbage =
            file("garbage.bin", QByteArray("\x00\xff\xfe\x01garbage\n\x02\x03", 14));
        const QString badParams = file("bad.json", "{\"alpha\": 1");
        QTest::newRow("no command") << QStringList{} << "usage";
        QTest::newRow("unknown command") << QStringList{"frobnicate"} << "unknown command";
        QTest::newRow("missing file")
            << QStringList{"fit-reference", m_dir.filePath("nope.csv")} << "no such file";
        QTest::newRow("no file") << QStringList{"fit-reference"} << "exactly one";
        QTest::newRow("non-numbers")
            << QStringList{"fit-reference", words} << "\"two\" is not a number";
        QTest::newRow("nan") << QStringList{"fit-reference", nan} << "not a usable value";
        QTest::newRow("wrong columns") << QStringList{"fit-reference", noRef} << "ref_x";
        QTest::newRow("too few samples") << QStringList{"fit-reference", few} << "fewer than";
        QTest::newRow("garbage bytes") << QStringList{"fit-reference", garbage} << "line";
        QTest::newRow("bad offset")
            << QStringList{"fit-reference", few, "--fix-offset", "1,2"} << "three numbers";
        QTest::newRow("bad trajectory")
            << QStringList{"simulate", "--trajectory", "loop", "--out", m_dir.filePath("x.csv")}
            << "--trajectory";
        QTest::newRow("bad number")
            << QStringList{"simulate", "--noise", "lots", "--out", m_dir.filePath("x.csv")}
            << "not a number";
        QTest::newRow("negative noise")
            << QStringList{"simulate", "--noise", "-1", "--out", m_dir.filePath("x.csv")}
            << "out of range";
        QTest::newRow("no out") << QStringList{"simulate"} << "--out";
        QTest::newRow("bad params")
            << QStringList{"simulate", "--params", badParams, "--out", m_dir.filePath("x.csv")}
            << "not a JSON object";
        QTest::newRow("unwritable")
            << QStringList{"simulate", "--out", "/nonexistent/dir/x.csv"} << "cannot be written";
        QTest::newRow("unknown option") << QStringList{"paper", "--frob"} << "frob";
        QTest::newRow("serve-sim bad protocol")
            << QStringList{"serve-sim", "--protocol", "morse"} << "--protocol";
        QTest::newRow("serve-sim bad trajectory")
            << QStringList{"serve-sim", "--trajectory", "loop"} << "--trajectory";
        QTest::newRow("record without port") << QStringList{"record", "--out", "x.csv"} << "--port";
        QTest::newRow("calibrate missing file")
            << QStringList{"calibrate", m_dir.filePath("nope.csv")} << "no such file";
        QTest::newRow("calibrate garbage") << QStringList{"calibrate", garbage} << "line";
        QTest::newRow("calibrate too few") << QStringList{"calibrate", few} << "too few";
        QTest::newRow("calibrate bad units")
            << QStringList{"calibrate", few, "--units", "furlongs"} << "furlongs";
        QTest::newRow("calibrate bad field")
            << QStringList{"calibrate", few, "--field", "strong"} << "--field";
        QTest::newRow("calibrate wmm out of date")
            << QStringList{"calibrate", few, "--field", "wmm:0,0,0,2040-01-01"} << "2030";
        QTest::newRow("calibrate bad model")
            << QStringList{"calibrate", few, "--model", "magic"} << "--model";
        QTest::newRow("calibrate bad robust")
            << QStringList{"calibrate", few, "--robust", "maybe"} << "--robust";
        QTest::newRow("apply bad profile")
            << QStringList{"apply", badParams, few, "--out", m_dir.filePath("o.csv")} << "not JSON";
        QTest::newRow("apply not a profile")
            << QStringList{"apply", few, few, "--out", m_dir.filePath("o.csv")} << "not JSON";
    }

    void badInputFailsWithOneLine()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const Run r = cli(args);
        QVERIFY(!r.crashed);
        QVERIFY(r.code != 0);
        const QString err = QString::fromUtf8(r.err);
        QVERIFY2(err.contains(message), qPrintable(err));
        QVERIFY2(err.startsWith("magbench-cli: ") || message == "usage", qPrintable(err));
        if (message != "usage" && !err.contains("unknown command"))
            QCOMPARE(err.trimmed().count('\n'), 0);
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
