#include "TestSupport.h"
#include "history/CalibrationHistory.h"
#include "profile/CalibrationProfile.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

/// magbench-cli history through its real executable, on a temporary SQLite file.
class TestCliHistory : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_db;
    QStringList m_profiles; ///< three calibrations of SIM-7, the offset drifting between them

    using Run = testsupport::Run;

    static Run cli(const QStringList& args)
    {
        return testsupport::run(QStringLiteral(MAGBENCH_CLI), args);
    }

    Run history(QStringList args) const
    {
        args.prepend("history");
        args << "--db" << m_db;
        return cli(args);
    }

    static QJsonObject json(const Run& r) { return QJsonDocument::fromJson(r.out).object(); }

private Q_SLOTS:
    void anEscapeInTheDatabaseNeverReachesTheTerminal()
    {
        // A database written by another program (or an older MagBench) may hold anything: what
        // the history prints is shown, control bytes as \xNN, never sent to the terminal.
        const QString db = m_dir.filePath("escape.sqlite");
        QString error;
        {
            magbench::CalibrationHistory h;
            QVERIFY2(h.open(db, &error), qPrintable(error));
            auto p = magbench::CalibrationProfile::load(m_profiles.value(0), &error);
            QVERIFY2(p, qPrintable(error));
            p->sensorId = QStringLiteral("EVIL\x1b[2J\a");
            p->operatorName = QStringLiteral("x\x1b]0;title\a");
            QVERIFY2(h.add(*p, &error), qPrintable(error));
        }
        const QList<QStringList> commands = {
            {"sensors"}, {"list", QStringLiteral("EVIL\x1b[2J\a")}, {"show", "1"}};
        for (const QStringList& c : commands) {
            const Run r = cli(QStringList{"history"} + c + QStringList{"--db", db});
            // The stored profile itself is refused as a profile: shown, it would be used.
            QVERIFY2(r.code == (c[0] == "show" ? 1 : 0), r.err.constData());
            if (c[0] == "show")
                QVERIFY2(r.err.contains("sensor.id holds control characters"), r.err.constData());
            for (const char b : r.out + r.err)
                QVERIFY2(static_cast<unsigned char>(b) >= 0x20 || b == '\n' || b == '\t',
                         qPrintable(c.join(' ')));
            if (c[0] == "sensors") // the list of one sensor does not repeat its id
                QVERIFY2(r.out.contains("EVIL\\x1b[2J\\x07"), r.out.constData());
        }
    }

    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_db = m_dir.filePath("history.sqlite");
        for (int i = 0; i < 3; ++i) {
            const QString params = testsupport::writeFile(
                m_dir.filePath(QStringLiteral("p%1.json").arg(i)),
                QStringLiteral(R"({"alpha":0.01,"beta":0.0,"gamma":-0.01,"kx":1.05,"ky":0.95,
                    "kz":1.0,"qx_nT":%1,"qy_nT":-20,"qz_nT":30})")
                    .arg(100 + 25 * i)
                    .toUtf8());
            const QString raw = m_dir.filePath(QStringLiteral("raw%1.csv").arg(i));
            Run r = cli({"simulate", "--trajectory", "sphere", "--samples", "800", "--noise", "3",
                         "--seed", QString::number(20 + i), "--params", params, "--out", raw});
            QVERIFY2(r.code == 0, r.err.constData());
            const QString profile = m_dir.filePath(QStringLiteral("profile%1.json").arg(i));
            r = cli({"calibrate", raw, "--units", "nT", "--field", "50000", "--sensor-id", "SIM-7",
                     "--operator", "Ada", "--out", profile});
            QVERIFY2(r.code == 0 || r.code == 3, r.err.constData());
            m_profiles << profile;
        }
    }

    void addListShowCompareDrift()
    {
        QList<qint64> ids;
        for (const QString& p : m_profiles) {
            const Run r = history({"add", p, "--json"});
            QVERIFY2(r.code == 0, r.err.constData());
            ids << json(r)["id"].toInteger();
            QCOMPARE(json(r)["sensor_id"].toString(), QString("SIM-7"));
        }
        QCOMPARE(ids.size(), 3);

        Run r = history({"sensors", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonArray sensors = json(r)["sensors"].toArray();
        QCOMPARE(sensors.size(), 1);
        QCOMPARE(sensors[0]["sensor_id"].toString(), QString("SIM-7"));
        QCOMPARE(sensors[0]["calibrations"].toInt(), 3);
        r = history({"sensors"});
        QVERIFY(r.out.contains("SIM-7") && r.out.contains("calibrations"));

        r = history({"list", "SIM-7", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonArray list = json(r)["calibrations"].toArray();
        QCOMPARE(list.size(), 3);
        for (int i = 0; i < 3; ++i) {
            QCOMPARE(list[i]["id"].toInteger(), ids[i]);
            QCOMPARE(list[i]["operator"].toString(), QString("Ada"));
            QVERIFY(list[i]["residual_rms_nT"].toDouble() > 0.0);
        }
        r = history({"list", "SIM-7"});
        QVERIFY(r.out.contains("paper9") && r.out.contains("Ada"));

        // show --json is the profile again: it can be read as one.
        r = history({"show", QString::number(ids[1]), "--json"});
        QCOMPARE(r.code, 0);
        QCOMPARE(json(r)["format"].toString(), QString("magbench-profile"));
        QCOMPARE(json(r)["sensor"].toObject()["id"].toString(), QString("SIM-7"));
        r = history({"show", QString::number(ids[1])});
        QVERIFY(r.out.contains("qx_nT") && r.out.contains("correction"));

        r = history({"compare", QString::number(ids[0]), QString::number(ids[2]), "--json"});
        QCOMPARE(r.code, 0);
        bool sawQx = false;
        for (const QJsonValue& v : json(r)["parameters"].toArray()) {
            const QJsonObject c = v.toObject();
            const double combined = std::hypot(c["sigma_a"].toDouble(), c["sigma_b"].toDouble());
            QVERIFY(std::abs(c["change"].toDouble() - (c["b"].toDouble() - c["a"].toDouble())) <
                    1e-9);
            if (combined > 0.0) // field_nT, given and fixed, has σ 0: no σ-units for it
                QVERIFY(std::abs(c["change_sigmas"].toDouble() -
                                 c["change"].toDouble() / combined) < 1e-9);
            else
                QVERIFY(c["change_sigmas"].isNull());
            if (c["name"].toString() == "qx_nT") {
                sawQx = true;
                QVERIFY(std::abs(c["change"].toDouble() - 50.0) < 5.0);
            }
        }
        QVERIFY(sawQx);
        r = history({"compare", QString::number(ids[0]), QString::number(ids[2])});
        QVERIFY(r.out.contains("σ") && r.out.contains("qx_nT"));

        r = history({"drift", "SIM-7", "qx_nT", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonArray points = json(r)["points"].toArray();
        QCOMPARE(points.size(), 3);
        for (int i = 0; i < 3; ++i)
            QCOMPARE(points[i]["id"].toInteger(), ids[i]);
        QVERIFY(points[2]["value"].toDouble() - points[0]["value"].toDouble() > 40.0);
        r = history({"drift", "SIM-7", "qx_nT"});
        QVERIFY(r.out.contains("since first"));
    }

    void errorsAreMessagesAndExitCodes()
    {
        Run r = history({"drift", "SIM-7", "nonsense"});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("no calibration of sensor \"SIM-7\" has a parameter") &&
                     r.err.contains("qx_nT"),
                 r.err.constData());
        r = history({"show", "99999"});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("no calibration 99999"));
        r = history({"show", "abc"});
        QCOMPARE(r.code, 2);
        r = history({"frobnicate"});
        QCOMPARE(r.code, 2);
        r = history({"compare", "1"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("compare ID1 ID2"));

        r = history({"add", testsupport::writeFile(m_dir.filePath("bad.json"), "{\"x\": 1}")});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("not a MagBench profile"));

        r = cli({"history", "sensors", "--db", m_dir.filePath("missing/dir/h.sqlite")});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("does not exist"), r.err.constData());
        r = cli({"history", "sensors", "--db", m_profiles[0]}); // a JSON file, not a database
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("not a calibration history"), r.err.constData());
        QVERIFY(!r.crashed);
    }
};

QTEST_GUILESS_MAIN(TestCliHistory)
#include "tst_cli_history.moc"
