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

    /// A calibration that passes, of a simulated sensor (its errors from `seed`).
    QString passingProfile(const QString& name, const QString& seed)
    {
        const QString csv = m_dir.filePath(name + ".csv");
        const QString json = m_dir.filePath(name + ".json");
        if (QFile::exists(json))
            return json;
        if (cli({"simulate", "--trajectory", "tumble", "--samples", "3000", "--noise", "20",
                 "--params", "random", "--seed", seed, "--out", csv})
                    .code != 0 ||
            cli({"calibrate", csv, "--sensor-id", name, "--out", json, "--no-history"}).code != 0)
            return {};
        return json;
    }

    /// A firmware model served for one trial: the stored packets it reported when stopped.
    struct Served
    {
        QProcess process;
        QString port;
        int stored() // stops it
        {
            process.terminate();
            process.waitForFinished(5000);
            const QString said = QString::fromUtf8(process.readAllStandardError());
            return said.section("calibration packets stored: ", 1).section('\n', 0, 0).toInt();
        }
    };
    static void serveFirmware(Served& s, const QString& model, int loopMs, int phase)
    {
        s.port =
            serve(s.process, {"--echo", model, "--loop-ms", QString::number(loopMs), "--echo-phase",
                              QString::number(phase), "--rate", "50", "--seconds", "120"});
    }

private Q_SLOTS:
    void serveSimWaitsForWhoeverOpensItsPort()
    {
        // Nothing opens its pty for longer than its buffer lasts (at 1 000 samples/s, a couple
        // of seconds): it streams on into nothing, as a device does, and whoever opens the port
        // later gets the live stream. It exited by itself after about 6 s.
        QProcess device;
        const QString port = serve(device, {"--rate", "1000"});
        QVERIFY(!port.isEmpty());
        QTest::qWait(8000);
        QCOMPARE(device.state(), QProcess::Running);
        QFile pty(port);
        QVERIFY(pty.open(QIODevice::ReadOnly | QIODevice::Unbuffered));
        QByteArray got;
        for (int i = 0; i < 100 && got.count('\n') < 20; ++i) {
            QTest::qWait(20);
            got += pty.read(4096);
        }
        QVERIFY2(got.count("Raw:") >= 10, got.left(200).constData());
        device.terminate();
        QVERIFY(device.waitForFinished(5000));
    }

    void writeIsConfirmedAtAnyPhaseOfTheEchoCycle_data()
    {
        QTest::addColumn<QString>("model");
        QTest::addColumn<int>("phase");
        QTest::addColumn<QString>("listen");
        for (const char* model : {"nxp", "adafruit"}) {
            for (int phase : {0, 25, 49, 50, 51, 75, 82, 99, 100})
                QTest::addRow("%s, pass %d", model, phase) << model << phase << "0";
            for (int phase : {0, 50, 82}) // listening first sets its own phase
                QTest::addRow("%s, pass %d, listening", model, phase) << model << phase << "2500";
        }
    }

    void writeIsConfirmedAtAnyPhaseOfTheEchoCycle()
    {
        // One byte per 5 ms loop pass, the echo cycle where the row puts it: confirmed on the
        // one attempt allowed, stored once, with the default timeout.
        QFETCH(QString, model);
        QFETCH(int, phase);
        QFETCH(QString, listen);
        const QString profile = passingProfile("SIM-A", "5");
        QVERIFY(!profile.isEmpty());
        Served device;
        serveFirmware(device, model, 5, phase);
        QVERIFY(!device.port.isEmpty());
        const Run r = cli(
            {"write", profile, "--port", device.port, "--attempts", "1", "--listen-ms", listen});
        QCOMPARE(device.stored(), 1);
        QVERIFY2(r.code == 0 && r.out.contains("Confirmed: the device echoed the calibration") &&
                     r.out.contains("attempt 1 of 1"),
                 r.out.constData());
        QCOMPARE(r.out.count("Writing the calibration"), 1);
        // What it replaced is said when it was read first.
        QCOMPARE(r.out.contains("It replaced: hard iron (0.000, 0.000, 0.000) µT, field 50.000 µT"),
                 listen != "0");
    }

    void writeCoversTheAdafruitCycleAtA20MsPass()
    {
        // The slowest phase: the packet's last byte read just after Cal1:, so that a whole new
        // echo takes another cycle (68 + 99 passes, 3.3 s). The default timeout covers it; the
        // old 2 s per attempt did not.
        const QString profile = passingProfile("SIM-A", "5");
        QVERIFY(!profile.isEmpty());
        Served device;
        serveFirmware(device, "adafruit", 20, 82);
        QVERIFY(!device.port.isEmpty());
        const Run r =
            cli({"write", profile, "--port", device.port, "--attempts", "1", "--listen-ms", "0"});
        QCOMPARE(device.stored(), 1);
        QVERIFY2(r.code == 0, r.out.constData());
        const double seconds = QString::fromUtf8(r.out)
                                   .section("calibration ", 2)
                                   .section(" s after", 0, 0)
                                   .toDouble();
        QVERIFY2(seconds > 2.0 && seconds < 6.0, r.out.constData());
        Served slow;
        serveFirmware(slow, "adafruit", 20, 82);
        const Run old = cli({"write", profile, "--port", slow.port, "--attempts", "1",
                             "--listen-ms", "0", "--timeout-ms", "2000"});
        QCOMPARE(slow.stored(), 1); // stored, but not confirmed in time
        QCOMPARE(old.code, 4);
    }

    void writeTellsWhatWasHeldAndNeverRewritesTheSame()
    {
        // Default options against the Adafruit sketch at 20 ms: A, A again, then B.
        const QString a = passingProfile("SIM-A", "5");
        const QString b = passingProfile("SIM-B", "9");
        QVERIFY(!a.isEmpty() && !b.isEmpty());
        Served device;
        serveFirmware(device, "adafruit", 20, 0);
        QVERIFY(!device.port.isEmpty());
        const Run first = cli({"write", a, "--port", device.port});
        QVERIFY2(first.code == 0 && first.out.contains("It replaced: hard iron (0.000, 0.000"),
                 first.out.constData());
        const Run again = cli({"write", a, "--port", device.port});
        QVERIFY2(again.code == 0 && again.out.contains("Already held: nothing changed") &&
                     !again.out.contains("Writing the calibration"),
                 again.out.constData());
        const Run other = cli({"write", b, "--port", device.port});
        QVERIFY2(other.code == 0 && other.out.contains("Confirmed"), other.out.constData());
        // B replaced A, not the fresh device's zeros.
        const QString replaced = QString::fromUtf8(other.out).section("It replaced: ", 1);
        QVERIFY2(replaced.startsWith("hard iron (") &&
                     !replaced.startsWith("hard iron (0.000, 0.000, 0.000)"),
                 other.out.constData());
        QCOMPARE(device.stored(), 2); // once per write that changed something
    }

    void aDeviceThatStoresButNeverEchoesIsNotConfirmed()
    {
        const QString profile = passingProfile("SIM-A", "5");
        QVERIFY(!profile.isEmpty());
        Served device;
        serveFirmware(device, "silent", 5, 0);
        QVERIFY(!device.port.isEmpty());
        const Run r = cli({"write", profile, "--port", device.port, "--attempts", "2",
                           "--timeout-ms", "1500", "--listen-ms", "500"});
        QCOMPARE(device.stored(), 2); // it took both: sent again only after the timeout
        QCOMPARE(r.code, 4);
        QVERIFY2(r.out.contains("Not confirmed: the calibration was sent (sends: 2)") &&
                     r.out.contains("Heard since the first send:") && r.out.contains("samples: ") &&
                     r.out.contains("no Cal1:/Cal2: line"),
                 r.out.constData());
    }

    void aSilentDeviceIsNotAClosedPort()
    {
        // Not a byte back: after 3 s the link says "no data", and the second send still goes.
        const QString profile = passingProfile("SIM-A", "5");
        QVERIFY(!profile.isEmpty());
        PseudoTerminal pty;
        const Run r = cli({"write", profile, "--port", pty.slavePath(), "--attempts", "2",
                           "--timeout-ms", "3500", "--listen-ms", "0"});
        QCOMPARE(r.code, 4);
        QVERIFY2(r.out.contains("sends: 2") && r.out.contains("nothing at all (not a byte)") &&
                     !r.out.contains("not open"),
                 r.out.constData());
        QByteArray heard;
        for (QByteArray b; !(b = pty.read(100000)).isEmpty();)
            heard += b;
        QCOMPARE(heard.size(), 2 * 68);
        QCOMPARE(heard.first(68), heard.sliced(68));
    }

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
        const Run forced = cli({"write", profile, "--port", port, "--force", "--timeout-ms", "1500",
                                "--listen-ms", "0"});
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
