// The second hardening round (issue 23), a row per defect, through the real command line: a
// fake firmware on a pty (serve-sim --fault) that echoes what it likes, outputs aimed at inputs,
// databases and profiles, and hostile values. Each row names its point of the issue.
#include "TestSupport.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestHardening : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QProcessEnvironment m_env; ///< its own data folder: the default history lives there

    QString path(const QString& name) const { return m_dir.filePath(name); }

    testsupport::Run cli(const QStringList& args, int timeoutMs = 120000)
    {
        return testsupport::run(QStringLiteral(MAGBENCH_CLI), args, m_env, timeoutMs);
    }

    QString expand(QString a) const
    {
        a.replace("{dir}", m_dir.path());
        a.replace("{good}", path("good.csv"));
        a.replace("{profile}", path("good.json"));
        a.replace("{db}", path("history.sqlite"));
        a.replace("{default-db}", path("xdg/magbench/history.sqlite"));
        return a;
    }

    QStringList expand(const QStringList& args) const
    {
        QStringList out;
        for (const QString& a : args)
            out << expand(a);
        return out;
    }

    static void require(const testsupport::Run& r, int code, const QStringList& words,
                        const QStringList& absent = {})
    {
        const QByteArray said = r.out + r.err;
        QVERIFY2(!r.crashed, "crashed or hung");
        QVERIFY2(r.code == code, qPrintable(QStringLiteral("exit %1, expected %2: %3")
                                                .arg(r.code)
                                                .arg(code)
                                                .arg(QString::fromUtf8(said))));
        for (const QString& w : words)
            QVERIFY2(said.contains(w.toUtf8()),
                     qPrintable(QStringLiteral("\"%1\" not in: %2").arg(w, QString::fromUtf8(said))));
        for (const QString& w : absent)
            QVERIFY2(!said.contains(w.toUtf8()),
                     qPrintable(QStringLiteral("\"%1\" in: %2").arg(w, QString::fromUtf8(said))));
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_env = QProcessEnvironment::systemEnvironment();
        m_env.insert("XDG_DATA_HOME", path("xdg"));
        auto r = cli({"simulate", "--trajectory", "tumble", "--samples", "3000", "--params",
                      "random", "--seed", "5", "--out", path("good.csv")});
        QVERIFY2(r.code == 0, r.err.constData());
        r = cli({"calibrate", path("good.csv"), "--sensor-id", "SIM-A", "--no-history", "--out",
                 path("good.json")});
        QVERIFY2(r.code == 0, r.err.constData());
        // A history database with a calibration in it, and the default one.
        r = cli({"history", "add", path("good.json"), "--db", path("history.sqlite")});
        QVERIFY2(r.code == 0, r.err.constData());
        r = cli({"history", "add", path("good.json")});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(QFile::exists(path("xdg/magbench/history.sqlite")));
    }

    // ---- Points 1, 5, 12: what a device echoes, and what is called confirmed ----

    void writeBack_data()
    {
        QTest::addColumn<QStringList>("device");
        QTest::addColumn<QStringList>("write");
        QTest::addColumn<int>("code");
        QTest::addColumn<QStringList>("words");
        QTest::addColumn<QString>("holds"); ///< in what serve-sim says the device stored
        const QStringList quick{"--attempts", "2", "--timeout-ms", "1500", "--listen-ms", "0",
                                "--settle-ms", "800"};
        QTest::newRow("1: new Cal1:, a reboot, the old values")
            << QStringList{"--fault", "reboot"} << quick << 4
            << QStringList{"Not confirmed", "sends: 2",
                           "the latest Cal1: and the latest Cal2: must both repeat it"}
            << QString();
        QTest::newRow("1: new Cal1:, old Cal1:, new Cal2:")
            << QStringList{"--fault", "stale"} << quick << 4
            << QStringList{"Not confirmed", "Cal1: ×4 (the latest: "} << QString();
        QTest::newRow("1: the Cal1 half on one attempt, the Cal2 half on the next")
            << QStringList{"--fault", "split"} << quick << 4
            << QStringList{"Not confirmed", "sends: 2", "Cal1: ×2 (the latest: ",
                           "Cal2: ×2 (the latest matching)"}
            << QString();
        QTest::newRow("1: the new pair, a reboot, the old values (NXP's loop)")
            << QStringList{"--fault", "reboot", "--echo", "nxp", "--loop-ms", "5"}
            << QStringList{"--attempts", "1", "--timeout-ms", "2500", "--listen-ms", "0"} << 4
            << QStringList{"A later line takes the match back", "Not confirmed"} << QString();
        QTest::newRow("1: Cal1: only") << QStringList{"--fault", "partial"} << quick << 4
                                       << QStringList{"Not confirmed", "Cal2: ×0"} << QString();
        QTest::newRow("1: a device that holds what was sent")
            << QStringList{} << quick << 0
            << QStringList{"Confirmed", "attempt 1 of 2", "No line in the 0.8 s after"}
            << QString();
        QTest::newRow("1: the same, confirmed by its next echo (NXP's loop)")
            << QStringList{"--echo", "nxp", "--loop-ms", "5"} << QStringList{} << 0
            << QStringList{"Confirmed", "Its next Cal1:/Cal2: echo said the same"} << QString();
        QTest::newRow("5: the accelerometer and gyro offsets it echoed are kept")
            << QStringList{"--echo", "nxp", "--loop-ms", "5", "--imu-offsets"} << QStringList{}
            << 0
            << QStringList{"Confirmed", "kept as it echoed them (0.012, -0.034, 0.056 / 0.500, "
                                        "-0.250, 0.125)"}
            << QString("accelerometer offsets (0.012, -0.034, 0.056), gyro offsets (0.5, -0.25, "
                       "0.125)");
        QTest::newRow("5: zeroed only when it echoed none, and said")
            << QStringList{"--imu-offsets"} << quick << 0
            << QStringList{"Confirmed", "set to zero: it echoed none before the write"}
            << QString("accelerometer offsets (0, 0, 0)");
        QTest::newRow("12: an echo that comes after a send again")
            << QStringList{"--fault", "late", "--echo-delay-ms", "2200"}
            << QStringList{"--attempts", "3", "--timeout-ms", "1500", "--listen-ms", "0",
                           "--settle-ms", "300"}
            << 0
            << QStringList{"s after it was first sent", "of 2 sends",
                           "may have stored the same packet up to 2 times"}
            << QString();
        QTest::newRow("12: a port that vanishes after the send")
            << QStringList{"--echo", "silent", "--loop-ms", "5", "--seconds", "1.5"}
            << QStringList{"--attempts", "1", "--timeout-ms", "5000", "--listen-ms", "0"} << 4
            << QStringList{"Not confirmed: the link was lost"} << QString();
    }

    void writeBack()
    {
        QFETCH(QStringList, device);
        QFETCH(QStringList, write);
        QFETCH(int, code);
        QFETCH(QStringList, words);
        QFETCH(QString, holds);
        QProcess served;
        QStringList args{"serve-sim", "--rate", "50"};
        if (!device.contains("--seconds"))
            args << "--seconds" << "60";
        served.start(QStringLiteral(MAGBENCH_CLI), args + device);
        QVERIFY(served.waitForReadyRead(10000));
        const QString port = QString::fromUtf8(served.readLine()).trimmed();
        QVERIFY(!port.isEmpty());
        const auto r = cli(QStringList{"write", path("good.json"), "--port", port} + write);
        served.terminate();
        served.waitForFinished(5000);
        require(r, code, words);
        if (!holds.isEmpty()) {
            const QString said = QString::fromUtf8(served.readAllStandardError());
            const QString last = said.section("stored calibration packet", -1);
            QVERIFY2(last.contains(holds), qPrintable(said));
        }
    }

    // ---- Point 2: no output destroys an input, a database, a recording or a profile ----

    void outputGuard_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("words");
        QTest::addColumn<QString>("kept"); ///< this file stays byte for byte
        auto row = [](const char* name, const QStringList& args, int code, const QString& words,
                      const QString& kept) {
            QTest::newRow(name) << args << code << words << kept;
        };
        row("report --pdf onto its profile", {"report", "{profile}", "--pdf", "{profile}"}, 2,
            "is the input", "{profile}");
        row("report --pdf onto the profile's recording",
            {"report", "{profile}", "--pdf", "{good}"}, 2, "would be replaced", "{good}");
        row("report --pdf onto a history database", {"report", "{profile}", "--pdf", "{db}"}, 2,
            "database", "{db}");
        row("calibrate --out onto a history database",
            {"calibrate", "{good}", "--no-history", "--out", "{db}"}, 2, "database", "{db}");
        row("calibrate --out onto the default database",
            {"calibrate", "{good}", "--no-history", "--out", "{default-db}"}, 2,
            "calibration history database", "{default-db}");
        row("calibrate --out onto a profile", {"calibrate", "{good}", "--no-history", "--out",
                                               "{dir}/copy.json"},
            2, "existing calibration profile", "{dir}/copy.json");
        row("export --out onto a history database",
            {"export", "{profile}", "--format", "json", "--out", "{db}"}, 2, "database", "{db}");
        row("export --out onto another profile",
            {"export", "{profile}", "--format", "c-header", "--out", "{dir}/copy.json"}, 2,
            "existing calibration profile", "{dir}/copy.json");
        row("simulate --out onto a passing profile", {"simulate", "--out", "{dir}/copy.json"}, 2,
            "existing calibration profile", "{dir}/copy.json");
        row("record --out onto a passing profile",
            {"record", "--port", "/dev/magbench-none", "--seconds", "1", "--out",
             "{dir}/copy.json"},
            2, "existing calibration profile", "{dir}/copy.json");
        row("apply --out onto its profile", {"apply", "{profile}", "{good}", "--out", "{profile}"},
            2, "is the input", "{profile}");
        row("apply --out onto a profile", {"apply", "{profile}", "{good}", "--out",
                                           "{dir}/copy.json"},
            2, "existing calibration profile", "{dir}/copy.json");
        row("demo --out onto a profile", {"demo", "--out", "{dir}/copy.json"}, 2,
            "existing calibration profile", "{dir}/copy.json");
        row("calibrate --out a folder", {"calibrate", "{good}", "--no-history", "--out", "{dir}"},
            2, "is a folder", "{profile}");
        // --force replaces a profile, and only a profile.
        row("export --force onto a profile",
            {"export", "{profile}", "--format", "c-header", "--out", "{dir}/copy.json", "--force"},
            0, "Written", "{profile}");
        row("calibrate --force onto a database",
            {"calibrate", "{good}", "--no-history", "--force", "--out", "{db}"}, 2, "database",
            "{db}");
    }

    void outputGuard()
    {
        QFETCH(QStringList, args);
        QFETCH(int, code);
        QFETCH(QString, words);
        QFETCH(QString, kept);
        QFile::remove(path("copy.json"));
        QVERIFY(QFile::copy(path("good.json"), path("copy.json")));
        const QString keptPath = expand(kept);
        const QByteArray before = readAll(keptPath);
        QVERIFY(!before.isEmpty() || QFileInfo(keptPath).isDir());
        const auto r = cli(expand(args));
        require(r, code, {words});
        QCOMPARE(readAll(keptPath), before);
    }
};

QTEST_GUILESS_MAIN(TestHardening)
#include "tst_hardening.moc"
