#include "TestSupport.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

/// magbench-cli through its real executable.
class TestCli : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

    struct Run
    {
        int code = -1;
        bool crashed = false;
        QByteArray out, err;
    };

    static Run cli(const QStringList& args)
    {
        QProcess p;
        p.start(QStringLiteral(MAGBENCH_CLI), args);
        Run r;
        if (!p.waitForFinished(60000)) {
            p.kill();
            p.waitForFinished();
            r.crashed = true;
            return r;
        }
        r.code = p.exitCode();
        r.crashed = p.exitStatus() != QProcess::NormalExit;
        r.out = p.readAllStandardOutput();
        r.err = p.readAllStandardError();
        return r;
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
