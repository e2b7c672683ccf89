#include "TestSupport.h"

#include "device/CalibrationPacket.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

/// magbench-cli export through its real executable.
class TestCliExport : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_profile;

    using Run = testsupport::Run;

    static Run cli(const QStringList& args)
    {
        return testsupport::run(QStringLiteral(MAGBENCH_CLI), args);
    }

    static QByteArray contents(const QString& path)
    {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }

private Q_SLOTS:
    void initTestCase()
    {
        m_profile = m_dir.filePath("hmc.json");
        const Run r = cli({"calibrate",
                           MAGBENCH_SOURCE_DIR "/tests/data/sunsided_set2_full_sphere_hmc5883l_"
                                               "gauss.csv",
                           "--units", "gauss", "--field", "auto", "--sensor-id", "HMC-1", "--out",
                           m_profile});
        QVERIFY2(r.code == 0 || r.code == 3, r.err.constData()); // 3: a gate failed, still saved
        QVERIFY(QFile::exists(m_profile));
    }

    void everyFormatIsWritten_data()
    {
        QTest::addColumn<QString>("format");
        QTest::addColumn<QStringList>("extra");
        QTest::newRow("motioncal") << "motioncal" << QStringList();
        QTest::newRow("ardupilot") << "ardupilot" << QStringList{"--instance", "2"};
        QTest::newRow("px4") << "px4" << QStringList{"--instance", "1", "--device-id", "0x10"};
        QTest::newRow("c-header") << "c-header" << QStringList();
        QTest::newRow("json") << "json" << QStringList();
    }

    void everyFormatIsWritten()
    {
        QFETCH(QString, format);
        QFETCH(QStringList, extra);
        const QString path = m_dir.filePath("out." + format);
        const Run r =
            cli(QStringList{"export", m_profile, "--format", format, "--out", path} + extra);
        QVERIFY2(r.code == 0, r.err.constData());
        const QByteArray bytes = contents(path);
        QVERIFY(!bytes.isEmpty());
        QVERIFY2(r.out.contains(
                     QStringLiteral("Written %1 (%2 bytes)").arg(path).arg(bytes.size()).toUtf8()),
                 r.out.constData());
        if (format == "motioncal") {
            QVERIFY(magbench::CalibrationPacket::fromBytes(bytes));
            // The HMC5883L's fit is paper9: a non-symmetric matrix.
            QVERIFY(r.out.contains("the output frame is the symmetric one"));
        } else if (format == "ardupilot") {
            QVERIFY(bytes.contains("\nCOMPASS_OFS2_X,"));
            QVERIFY(bytes.contains("\nCOMPASS_SCALE2,"));
        } else if (format == "px4") {
            QVERIFY(bytes.contains("1\t1\tCAL_MAG1_ID\t16\t6\n"));
            QVERIFY(bytes.contains("1\t1\tCAL_MAG1_XOFF\t"));
        } else if (format == "c-header") {
            QVERIFY(bytes.contains("MAGBENCH_TEST_OUT[3]"));
            QVERIFY(bytes.contains("HMC-1"));
        } else {
            QCOMPARE(QJsonDocument::fromJson(bytes).object().value("format").toString(),
                     QString("magbench-profile"));
        }
    }

    void badInputFailsWithOneLine_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("message");
        const QString bad = testsupport::writeFile(m_dir.filePath("bad.json"),
                                                   R"({"format": "magbench-profile",
            "version": 2, "correction": {"offset_nT": [1, 2], "matrix": []}})");
        const QString flat = testsupport::writeFile(m_dir.filePath("flat.json"),
                                                    R"({"format": "magbench-profile", "version": 2,
            "sensor": {"id": "FLAT"}, "created": "2026-12-12T10:00:00Z", "model": "affine12",
            "reference_field_nT": 50000, "parameters": {},
            "correction": {"offset_nT": [1, 2, 3], "matrix": [[1, 0, 0], [0, 1, 0], [0, 0, 1e-9]]}})");
        const QString out = m_dir.filePath("never.txt");
        QTest::newRow("bad profile")
            << QStringList{"export", bad, "--format", "px4", "--out", out} << 1 << "offset_nT";
        QTest::newRow("flat profile")
            << QStringList{"export", flat, "--format", "c-header", "--out", out} << 1
            << "correction.matrix scales by";
        QTest::newRow("missing profile")
            << QStringList{"export", m_dir.filePath("nope.json"), "--format", "json", "--out", out}
            << 1 << "cannot be read";
        QTest::newRow("bad format")
            << QStringList{"export", bad, "--format", "hex", "--out", out} << 2 << "--format";
        QTest::newRow("no out") << QStringList{"export", bad, "--format", "json"} << 2 << "--out";
        QTest::newRow("bad instance")
            << QStringList{"export", bad, "--format", "ardupilot", "--out", out, "--instance", "4"}
            << 2 << "instance 4";
    }

    void badInputFailsWithOneLine()
    {
        QFETCH(QStringList, args);
        QFETCH(int, code);
        QFETCH(QString, message);
        const Run r = cli(args);
        QVERIFY(!r.crashed);
        QCOMPARE(r.code, code);
        const QString err = QString::fromUtf8(r.err);
        QVERIFY2(err.startsWith("magbench-cli: ") && err.contains(message), qPrintable(err));
        QCOMPARE(err.trimmed().count('\n'), 0);
        QVERIFY(!QFile::exists(m_dir.filePath("never.txt")));
    }
};

QTEST_GUILESS_MAIN(TestCliExport)
#include "tst_cli_export.moc"
