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

#include <functional>

#include <sys/stat.h>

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
    QJsonObject m_profile; ///< the good profile

    /// The good profile with one value changed (KEY or GROUP.KEY), written as {in}.
    QByteArray profileWith(const QString& key, const QJsonValue& value) const
    {
        QJsonObject o = m_profile;
        if (key.contains('.')) {
            QJsonObject g = o[key.section('.', 0, 0)].toObject();
            g[key.section('.', 1)] = value;
            o[key.section('.', 0, 0)] = g;
        } else {
            o[key] = value;
        }
        return QJsonDocument(o).toJson(QJsonDocument::Compact);
    }

    testsupport::Run cli(const QStringList& args, int timeoutMs = 120000)
    {
        return testsupport::run(QStringLiteral(MAGBENCH_CLI), args, m_env, timeoutMs);
    }

    QString expand(QString a) const
    {
        a.replace("{dir}", m_dir.path());
        a.replace("{in}", path("in.json"));
        a.replace("{fifo}", path("fifo"));
        a.replace("{hmc}", path("hmc5883l-counts.csv"));
        a.replace("{few-pairs}", path("few-pairs.csv"));
        a.replace("{no-pairs}", path("no-pairs.csv"));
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
            QVERIFY2(
                said.contains(w.toUtf8()),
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
        QCOMPARE(::mkfifo(QFile::encodeName(path("fifo")).constData(), 0600), 0);
        m_profile = QJsonDocument::fromJson(readAll(path("good.json"))).object();
        // An HMC5883L's counts (1090 per gauss) of a real full-sphere recording.
        const QList<QByteArray> gauss =
            readAll(MAGBENCH_SOURCE_DIR "/tests/data/sunsided_set2_full_sphere_hmc5883l_gauss.csv")
                .split('\n');
        QByteArray counts = "x,y,z\n";
        for (qsizetype i = 1; i < gauss.size(); ++i) {
            const QList<QByteArray> f = gauss[i].split(',');
            if (f.size() < 3)
                continue;
            for (int k = 0; k < 3; ++k)
                counts +=
                    QByteArray::number(qRound(f[k].toDouble() * 1090.0)) + (k < 2 ? "," : "\n");
        }
        testsupport::writeFile(path("hmc5883l-counts.csv"), counts);
        // A sweep's first ten samples (8 pairs a 1° turn apart), and one sample four times.
        r = cli({"simulate", "--trajectory", "sweep", "--step", "1", "--out", path("sweep.csv")});
        QVERIFY2(r.code == 0, r.err.constData());
        const QList<QByteArray> sweep = readAll(path("sweep.csv")).split('\n');
        testsupport::writeFile(path("few-pairs.csv"), sweep.mid(0, 11).join('\n') + '\n');
        testsupport::writeFile(path("no-pairs.csv"), sweep[0] + '\n' + sweep[1] + '\n' + sweep[1] +
                                                         '\n' + sweep[1] + '\n' + sweep[1] + '\n');
    }

    // ---- Points 1, 5, 12: what a device echoes, and what is called confirmed ----

    void writeBack_data()
    {
        QTest::addColumn<QStringList>("device");
        QTest::addColumn<QStringList>("write");
        QTest::addColumn<int>("code");
        QTest::addColumn<QStringList>("words");
        QTest::addColumn<QString>("holds"); ///< in what serve-sim says the device stored
        const QStringList quick{"--attempts",  "2", "--timeout-ms", "1500",
                                "--listen-ms", "0", "--settle-ms",  "800"};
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
            << QStringList{"Not confirmed", "sends: 2",
                           "Cal1: ×2 (the latest: ", "Cal2: ×2 (the latest matching)"}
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
            << QStringList{"--echo", "nxp", "--loop-ms", "5", "--imu-offsets"} << QStringList{} << 0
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
            << QStringList{"--attempts",  "3", "--timeout-ms", "1500",
                           "--listen-ms", "0", "--settle-ms",  "300"}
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
            args << "--seconds"
                 << "60";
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
        row("report --pdf onto the profile's recording", {"report", "{profile}", "--pdf", "{good}"},
            2, "would be replaced", "{good}");
        row("report --pdf onto a history database", {"report", "{profile}", "--pdf", "{db}"}, 2,
            "database", "{db}");
        row("calibrate --out onto a history database",
            {"calibrate", "{good}", "--no-history", "--out", "{db}"}, 2, "database", "{db}");
        row("calibrate --out onto the default database",
            {"calibrate", "{good}", "--no-history", "--out", "{default-db}"}, 2,
            "calibration history database", "{default-db}");
        row("calibrate --out onto a profile",
            {"calibrate", "{good}", "--no-history", "--out", "{dir}/copy.json"}, 2,
            "existing calibration profile", "{dir}/copy.json");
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
        row("apply --out onto a profile",
            {"apply", "{profile}", "{good}", "--out", "{dir}/copy.json"}, 2,
            "existing calibration profile", "{dir}/copy.json");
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

    // ---- Points 6, 8, 9, 10, 11, 14: pipes, empty figures, units, hostile text ----

    void hostile_data()
    {
        QTest::addColumn<QByteArray>("profile"); ///< written as {in} when not empty
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("code");
        QTest::addColumn<QStringList>("words");
        QTest::addColumn<QStringList>("absent");
        auto row = [](const char* name, const QByteArray& profile, const QStringList& args,
                      int code, const QStringList& words, const QStringList& absent = {}) {
            QTest::newRow(name) << profile << args << code << words << absent;
        };
        const QString regular = "is not a regular file";
        row("6: calibrate a FIFO nobody writes", {}, {"calibrate", "{fifo}", "--no-history"}, 1,
            {regular});
        row("6: report with a FIFO as its recording", {},
            {"report", "{profile}", "--recording", "{fifo}", "--text"}, 1, {regular});
        row("6: a FIFO as the profile", {}, {"shake", "{good}", "--profile", "{fifo}"}, 1,
            {regular});
        row("6: a device for ever", {}, {"calibrate", "/dev/zero", "--no-history"}, 1, {regular});
        row("8: no pairs: null, and why", {}, {"shake", "{no-pairs}", "--json"}, 1,
            {"\"raw_nT\": null", "\"reason\": \"no pairs of samples a 1 degree turn apart\""},
            {"\"raw_nT\": 0"});
        row("8: a handful of pairs: no ratio, and the count", {},
            {"shake", "{few-pairs}", "--profile", "{profile}"}, 0,
            {"only 8 pairs (fewer than 20): too few for a figure, no ratio"}, {"smaller"});
        row("8: a handful of pairs in JSON: the ratio null, and why", {},
            {"shake", "{few-pairs}", "--profile", "{profile}", "--json"}, 0,
            {"\"ratio\": null", "\"reason\": \"only 8 pairs (fewer than 20)"});
        row("9: apply with units a million times too large", {},
            {"apply", "{profile}", "{good}", "--units", "gauss", "--out", "{dir}/gauss.csv"}, 1,
            {"the units are wrong"}, {"corrected"});
        row("9: shake with units a million times too large", {},
            {"shake", "{good}", "--input-units", "gauss"}, 1, {"the units are wrong"});
        row("10: HMC5883L counts guessed as µT do not pass", {},
            {"calibrate", "{hmc}", "--field", "50000", "--no-history"}, 3,
            {"units guessed as uT", "[FAIL] matrix condition", "outside 1/3 to 3",
             "the input units are wrong"},
            {"Verdict: PASS"});
        row("11: a bidirectional override in --sensor-id", {},
            {"calibrate", "{good}", "--no-history", "--sensor-id", QString("SN-1\u202e"), "--out",
             "{dir}/bidi.json"},
            2, {"control character"});
        for (const char* key : {"reference_source", "recording", "software", "input_units.name"}) {
            const QByteArray name = QByteArray("11: a line end in ") + key;
            row(name.constData(), profileWith(key, QStringLiteral("x\nFAKE LINE: PASS")),
                {"report", "{in}", "--text"}, 1,
                {QString("\"%1\" holds control characters").arg(key)}, {"FAKE LINE"});
        }
        row("11: a NUL in software", profileWith("software", QStringLiteral("a") + QChar(0) + "b"),
            {"report", "{in}", "--text"}, 1, {"\"software\" holds control characters"});
        row("11: an isolate in operator", profileWith("operator", QString("op\u2066")),
            {"export", "{in}", "--format", "c-header", "--out", "{dir}/op.h"}, 1,
            {"\"operator\" holds control characters"});
        row("14: a reference field of 1e-300 nT", profileWith("reference_field_nT", 1e-300),
            {"export", "{in}", "--format", "c-header", "--out", "{dir}/tiny.h"}, 1,
            {"reference_field_nT must be a number from 1 to"});
    }

    // ---- Points 6 and 7 in the window's own command line ----

    void theWindowNeitherWaitsOnAPipeNorOpensHuge()
    {
        QProcessEnvironment env = m_env;
        env.insert("QT_QPA_PLATFORM", "offscreen");
        env.insert("XDG_CONFIG_HOME", path("config"));
        const QString gui = QStringLiteral(MAGBENCH_GUI);
        // A FIFO nobody writes: refused at once, and the window quits when told to.
        auto r =
            testsupport::run(gui, {"--recording", path("fifo"), "--quit-after", "2"}, env, 30000);
        QVERIFY2(!r.crashed, "hung on a FIFO");
        QCOMPARE(r.code, 0);
        // A size no screen has is refused, and a size given once is not remembered.
        r = testsupport::run(gui, {"--size", "99999x99999", "--quit-after", "1"}, env, 30000);
        QVERIFY2(r.code == 2 && r.err.contains("from 320x240 to 8192x8192"), r.err.constData());
        r = testsupport::run(gui, {"--size", "1500x1000", "--quit-after", "1"}, env, 30000);
        QCOMPARE(r.code, 0);
        const QString shot = path("after.png");
        r = testsupport::run(gui, {"--screenshot", shot, "--quit-after", "1"}, env, 30000);
        QCOMPARE(r.code, 0);
        const QByteArray head = readAll(shot).left(24);
        QVERIFY(head.startsWith("\x89PNG"));
        const quint32 width = (quint32(quint8(head[16])) << 24) |
                              (quint32(quint8(head[17])) << 16) | (quint32(quint8(head[18])) << 8) |
                              quint32(quint8(head[19]));
        QVERIFY2(width != 1500 && width <= 1280, qPrintable(QString::number(width)));
    }

    void hostile()
    {
        QFETCH(QByteArray, profile);
        QFETCH(QStringList, args);
        QFETCH(int, code);
        QFETCH(QStringList, words);
        QFETCH(QStringList, absent);
        if (!profile.isEmpty())
            testsupport::writeFile(path("in.json"), profile);
        const auto r = cli(expand(args), 30000);
        require(r, code, words, absent);
    }
};

QTEST_GUILESS_MAIN(TestHardening)
#include "tst_hardening.moc"
