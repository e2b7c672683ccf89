#include "TestSupport.h"
#include "sim/PseudoTerminal.h"

#include <QDate>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace magbench;

/// magbench-cli's device commands (write, record) and magbench's command line, through the
/// real executables, over ptys: what is refused, what is said, what is left on disk.
class TestCliDevice : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

    using Run = testsupport::Run;

    static Run run(const QString& program, const QStringList& args,
                   const QProcessEnvironment& env = {})
    {
        return testsupport::run(program, args, env);
    }
    static Run cli(const QStringList& args) { return run(QStringLiteral(MAGBENCH_CLI), args); }

    /// The simulated magnetometer as its own process; its pty's path.
    static QString serve(QProcess& device, const QStringList& args)
    {
        device.start(QStringLiteral(MAGBENCH_CLI), QStringList{"serve-sim"} + args);
        if (!device.waitForReadyRead(10000))
            return {};
        return QString::fromUtf8(device.readLine()).trimmed();
    }

private Q_SLOTS:
    void writeRefusesAFailUnlessForced()
    {
        const QString profile = m_dir.filePath("phone.json");
        const Run cal =
            cli({"calibrate", MAGBENCH_SOURCE_DIR "/tests/data/phone_simorxb_mag_uncal_uT.csv",
                 "--sensor-id", "PHONE-1", "--out", profile, "--no-history"});
        QCOMPARE(cal.code, 3); // a FAIL
        PseudoTerminal pty;    // a device that hears everything
        const Run refused = cli({"write", profile, "--port", pty.slavePath()});
        QCOMPARE(refused.code, 5);
        QVERIFY2(refused.err.contains("orientation coverage") &&
                     refused.err.contains("Nothing was sent") && refused.err.contains("--force"),
                 refused.err.constData());
        QCOMPARE(refused.err.count('\n'), 1);
        QVERIFY(pty.read(300000).isEmpty()); // not a byte

        QProcess device;
        const QString port =
            serve(device, {"--protocol", "motioncal", "--rate", "50", "--seconds", "30"});
        QVERIFY(!port.isEmpty());
        const Run forced =
            cli({"write", profile, "--port", port, "--force", "--timeout-ms", "1500"});
        device.terminate();
        device.waitForFinished(5000);
        QCOMPARE(forced.code, 0);
        QVERIFY2(forced.out.contains("Confirmed"), forced.out.constData());
        QVERIFY2(forced.err.contains("did not pass (--force)"), forced.err.constData());
    }

    void recordFromAMissingPortLeavesNothing()
    {
        const QString out = m_dir.filePath("missing.csv");
        const Run r =
            cli({"record", "--port", "/dev/magbench-none", "--seconds", "1", "--out", out});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("no such port") && r.err.contains("magbench-cli ports"),
                 r.err.constData());
        QVERIFY(!r.err.contains("the list"));
        QVERIFY(!QFile::exists(out));
        QVERIFY(!QFile::exists(out + ".bytes"));
    }

    void recordingNothingIsAFailureWithItsReason()
    {
        {
            PseudoTerminal quiet;
            const Run r = cli({"record", "--port", quiet.slavePath(), "--seconds", "2", "--out",
                               m_dir.filePath("quiet.csv")});
            QCOMPARE(r.code, 1);
            QVERIFY2(r.err.contains("no sample: nothing arrived"), r.err.constData());
        }
        QProcess device; // at 9 600 baud, read at 115 200: bytes, but garbage
        const QString port =
            serve(device, {"--protocol", "hmr2300-ascii", "--rate", "50", "--baud", "9600"});
        QVERIFY(!port.isEmpty());
        const Run r = cli(
            {"record", "--port", port, "--seconds", "4", "--out", m_dir.filePath("garbage.csv")});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("no sample: Bytes arrive (") &&
                     r.err.contains("B/s at 115 200 baud") && r.err.contains("check the baud rate"),
                 r.err.constData());
        QCOMPARE(r.out.count("rejected"), 1);
        // baud auto finds the device's rate.
        const Run found = cli({"record", "--port", port, "--baud", "auto", "--seconds", "8",
                               "--out", m_dir.filePath("found.csv")});
        device.terminate();
        device.waitForFinished(5000);
        QCOMPARE(found.code, 0);
        QVERIFY2(found.err.contains("receiving HMR2300 ASCII at 9 600 baud"),
                 found.err.constData());
        QVERIFY(found.out.contains("(hmr2300-ascii)"));
    }

    void recordToAFullDiskFailsAtOnce()
    {
        // The first failed write stops the recording and is said; never "recorded N samples".
        QProcess device;
        const QString port =
            serve(device, {"--protocol", "motioncal", "--rate", "50", "--seconds", "60"});
        QVERIFY(!port.isEmpty());
        const QString out = m_dir.filePath("full.csv");
        QVERIFY(QFile::link("/dev/full", out));
        const Run r = cli({"record", "--port", port, "--seconds", "50", "--out", out});
        device.terminate();
        device.waitForFinished(5000);
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("No space left on device"), r.err.constData());
        QVERIFY2(r.out.contains("could not be written") && !r.out.contains("recorded"),
                 r.out.constData());
        // Stopped at the failure, not at the end of the 50 s asked for.
        const int received = QString::fromUtf8(r.out)
                                 .section("received ", 1)
                                 .section(QLatin1Char(' '), 0, 0)
                                 .toInt();
        QVERIFY2(received < 50 * 50 / 2, r.out.constData());
    }

    void theWindowAnswersHelpAndVersionWithoutADisplay()
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        for (const char* v : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
            env.remove(v);
        const Run help = run(QStringLiteral(MAGBENCH_GUI), {"--help"}, env);
        QVERIFY(!help.crashed);
        QCOMPARE(help.code, 0);
        QVERIFY2(help.out.contains("--simulate") && help.out.contains("--size"),
                 help.out.constData());
        const Run version = run(QStringLiteral(MAGBENCH_GUI), {"--version"}, env);
        QCOMPARE(version.code, 0);
        QVERIFY2(version.out.contains("magbench " MAGBENCH_VERSION), version.out.constData());
    }

    void theWindowTakesItsSize()
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        env.insert("XDG_CONFIG_HOME", m_dir.filePath("config"));
        const QString shot = m_dir.filePath("size.png");
        const Run r = run(QStringLiteral(MAGBENCH_GUI),
                          {"--size", "1024x640", "--screenshot", shot, "--quit-after", "1"}, env);
        QCOMPARE(r.code, 0);
        QFile png(shot); // the size from the PNG header (IHDR: width, height, big-endian)
        QVERIFY(png.open(QIODevice::ReadOnly));
        const QByteArray head = png.read(24);
        QVERIFY(head.startsWith("\x89PNG"));
        auto be32 = [&](int at) {
            return (quint32(quint8(head[at])) << 24) | (quint32(quint8(head[at + 1])) << 16) |
                   (quint32(quint8(head[at + 2])) << 8) | quint32(quint8(head[at + 3]));
        };
        QCOMPARE(be32(16), 1024u);
        QCOMPARE(be32(20), 640u);
        QCOMPARE(run(QStringLiteral(MAGBENCH_GUI), {"--size", "big"}, env).code, 2);
    }
};

QTEST_GUILESS_MAIN(TestCliDevice)
#include "tst_cli_device.moc"
