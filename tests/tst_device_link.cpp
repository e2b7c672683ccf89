#include "DeviceTestSupport.h"

#include "device/CalibrationPacket.h"
#include "device/CalibrationWriter.h"
#include "device/DeviceSession.h"
#include "device/Hmr2300Commands.h"
#include "device/MotionCalDecoder.h"
#include "io/RecordingCsv.h"
#include "sim/PseudoTerminal.h"
#include "sim/VirtualDevice.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <thread>

using namespace magbench;

/// The simulated magnetometer on a pty → SerialLink → decoder → recorder, through the real
/// serial stack.
class TestDeviceLink : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

    /// A device streaming in a thread of its own for the length of a test.
    using Running = testsupport::RunningDevice;

    static std::vector<DecodedSample> decodeAll(Protocol p, const QByteArray& bytes)
    {
        std::vector<DecodedSample> s;
        std::vector<DeviceEvent> e;
        makeDecoder(p)->feed(bytes, s, e);
        return s;
    }

private Q_SLOTS:
    void everyProtocolEndToEnd_data()
    {
        QTest::addColumn<int>("protocol");
        QTest::addColumn<bool>("detect");
        for (Protocol p : protocol::all()) {
            QTest::newRow(qPrintable(protocol::name(p) + " given")) << static_cast<int>(p) << false;
            QTest::newRow(qPrintable(protocol::name(p) + " detected"))
                << static_cast<int>(p) << true;
        }
    }

    void everyProtocolEndToEnd()
    {
        QFETCH(int, protocol);
        QFETCH(bool, detect);
        const auto p = static_cast<Protocol>(protocol);
        VirtualDeviceConfig c;
        c.protocol = p;
        c.rateHz = 400;
        c.maxSamples = 300;
        c.keepSent = true;
        c.sensor.noiseNt = 30;
        Running dev(c);
        QVERIFY2(dev.device.isOpen(), qPrintable(dev.device.errorString()));

        DeviceSession session;
        SessionOptions o;
        o.serial.port = dev.device.path();
        if (!detect)
            o.protocol = p;
        o.recordPath = m_dir.filePath(protocol::name(p) + (detect ? "-d" : "-g") + ".csv");
        QString error;
        QVERIFY2(session.start(o, &error), qPrintable(error));
        QTRY_COMPARE_WITH_TIMEOUT(static_cast<long long>(session.samples().size()), 300LL, 15000);
        QCOMPARE(dev.device.samplesSent(), 300LL);
        QCOMPARE(session.protocol().value(), p);
        QCOMPARE(session.rejects().total(), 0LL);

        // The values that arrive are the values that were sent.
        const auto sent = decodeAll(p, dev.device.sentSampleBytes());
        QCOMPARE(static_cast<int>(sent.size()), 300);
        for (int i = 0; i < 300; ++i) {
            QCOMPARE(session.samples()[i].sample.raw, sent[i].raw);
            QVERIFY((session.samples()[i].sample.nt - sent[i].nt).norm() < 1e-9);
        }
        // And they are on disk, readable by calibrate.
        session.stop();
        QTRY_VERIFY(session.link().state() == LinkState::Closed);
        const auto rec =
            recordingcsv::read(o.recordPath, recordingcsv::Reference::Optional, &error);
        QVERIFY2(rec, qPrintable(error));
        QCOMPARE(rec->size(), 300);
        QVERIFY((rec->output[299] - sent[299].nt).norm() < 1e-6 * sent[299].nt.norm());
    }

    void replayStreamsARecording()
    {
        // A recording played back as a device: what arrives is the recording, to the LSB.
        std::vector<Eigen::Vector3d> recording;
        for (int i = 0; i < 60; ++i)
            recording.emplace_back(20000.0 + 100.0 * i, -15000.0 + 37.0 * i, 41000.0 - 11.0 * i);
        VirtualDeviceConfig c;
        c.protocol = Protocol::Uni;
        c.rateHz = 300;
        c.maxSamples = 60;
        c.replay = recording;
        Running dev(c);
        DeviceSession session;
        SessionOptions o;
        o.serial.port = dev.device.path();
        QString error;
        QVERIFY(session.start(o, &error));
        QTRY_COMPARE_WITH_TIMEOUT(static_cast<int>(session.samples().size()), 60, 10000);
        QCOMPARE(session.protocol().value(), Protocol::Uni);
        for (int i = 0; i < 60; ++i) // Uni: prints µT with 2 decimals, 10 nT steps
            QVERIFY((session.samples()[i].sample.nt - recording[i]).cwiseAbs().maxCoeff() <=
                    5.0 + 1e-6);
    }

    void hmr2300AnswersItsCommands()
    {
        VirtualDeviceConfig c;
        c.protocol = Protocol::Hmr2300Ascii;
        c.rateHz = 100;
        Running dev(c);
        DeviceSession session;
        SessionOptions o;
        o.serial.port = dev.device.path();
        o.serial.baud = 9600;
        o.protocol = Protocol::Hmr2300Ascii;
        QString error;
        QVERIFY(session.start(o, &error));
        QTRY_VERIFY_WITH_TIMEOUT(session.samples().size() > 10, 5000);

        // ESC stops the stream.
        QVERIFY(session.link().write(Hmr2300Commands::stop()));
        QTest::qWait(300);
        const auto stopped = session.samples().size();
        QTest::qWait(300);
        QCOMPARE(session.samples().size(), stopped);
        // A poll gives exactly one reading.
        QVERIFY(session.link().write(Hmr2300Commands::poll(0)));
        QTRY_COMPARE_WITH_TIMEOUT(session.samples().size(), stopped + 1, 3000);
        // A setting without *ddWE is refused; with it, accepted.
        QVERIFY(session.link().write(Hmr2300Commands::rate(0, 50)));
        QTRY_VERIFY_WITH_TIMEOUT(!session.events().empty(), 3000);
        QCOMPARE(session.events().back().text, QString("WE_OFF"));
        QVERIFY(
            session.link().write(Hmr2300Commands::writeEnable(0) + Hmr2300Commands::rate(0, 50)));
        QTRY_VERIFY_WITH_TIMEOUT(session.events().size() >= 3, 3000);
        QCOMPARE(session.events().back().text, QString("OK"));
        // Continuous again, now at 50 samples/s.
        QVERIFY(session.link().write(Hmr2300Commands::continuous(0)));
        const auto restarted = session.samples().size();
        QTest::qWait(2000);
        // 50/s, not the 100/s of before; generous bounds for a busy machine.
        const auto inTwoSeconds = session.samples().size() - restarted;
        QVERIFY2(inTwoSeconds >= 60 && inTwoSeconds <= 140,
                 qPrintable(QString::number(inTwoSeconds)));
    }

    void motionCalDeviceEchoesTheCalibrationPacket()
    {
        VirtualDeviceConfig c;
        c.protocol = Protocol::MotionCal;
        c.rateHz = 100;
        Running dev(c);
        DeviceSession session;
        SessionOptions o;
        o.serial.port = dev.device.path();
        o.protocol = Protocol::MotionCal;
        QString error;
        QVERIFY(session.start(o, &error));
        QTRY_VERIFY_WITH_TIMEOUT(session.samples().size() > 5, 5000);
        Eigen::Matrix3d invW;
        invW << 1.0, 0.02, -0.01, 0.02, 0.98, 0.005, -0.01, 0.005, 1.03;
        const auto packet = CalibrationPacket::fromCalibration({10, -20, 30}, invW, 45.0);
        QVERIFY(session.link().write(packet.toBytes()));
        QTRY_VERIFY_WITH_TIMEOUT(session.events().size() >= 2, 5000);
        const DeviceEvent& cal1 = session.events()[0];
        const DeviceEvent& cal2 = session.events()[1];
        QCOMPARE(cal1.kind, DeviceEvent::Kind::Cal1);
        QCOMPARE(cal2.kind, DeviceEvent::Kind::Cal2);
        QCOMPARE(static_cast<int>(cal1.values.size()), 10);
        QCOMPARE(cal1.values[6], 10.0);
        QCOMPARE(cal1.values[9], 45.0);
        QVERIFY(std::abs(cal2.values[1] - 0.02) < 1e-4);
        // Samples go on arriving around the echo.
        const auto before = session.samples().size();
        QTRY_VERIFY_WITH_TIMEOUT(session.samples().size() > before + 5, 3000);
    }

    void aFirmwareEchoingAllDayIsKeptBounded()
    {
        // NXPMotionSense on a fast board echoes many times a second: the session keeps the last
        // events, not all of them.
        PseudoTerminal device;
        DeviceSession session;
        SessionOptions o;
        o.serial.port = device.slavePath();
        o.protocol = Protocol::MotionCal;
        QString error;
        QVERIFY(session.start(o, &error));
        QByteArray lines;
        for (int i = 0; i < 3 * int(DeviceSession::kKeptEvents); ++i) {
            CalibrationPacket p;
            p.field = float(i);
            lines += p.cal1Line();
        }
        QVERIFY(device.writeAll(lines));
        QTRY_VERIFY_WITH_TIMEOUT(!session.events().empty() &&
                                     session.events().back().values[9] ==
                                         3.0 * DeviceSession::kKeptEvents - 1,
                                 5000);
        QVERIFY(session.events().size() <= DeviceSession::kKeptEvents);
        QVERIFY(session.events().size() > DeviceSession::kKeptEvents / 2);
    }

    void theEchoConfirmsToItsPrintedDecimals()
    {
        Eigen::Matrix3d invW;
        invW << 1.01234, 0.0213, -0.0107, 0.0213, 0.98765, 0.00512, -0.0107, 0.00512, 1.0333;
        const auto sent =
            CalibrationPacket::fromCalibration({12.3456, -20.0004, 31.9995}, invW, 47.1234);
        // Parse the firmware's own lines, as they arrive from the wire.
        MotionCalDecoder decoder;
        std::vector<DecodedSample> samples;
        std::vector<DeviceEvent> events;
        decoder.feed(sent.echoLines(), samples, events);
        QCOMPARE(static_cast<int>(events.size()), 2);
        double worst = 1.0;
        QVERIFY(echoConfirms(sent, events[0], events[1], &worst));
        QVERIFY(worst > 0.0 && worst <= 0.0005 * 1.001); // rounding to 3 and 4 decimals
        // One number off by more than its last printed digit is refused, and named.
        DeviceEvent wrong = events[0];
        wrong.values[7] += 0.002;
        QString why;
        QVERIFY(!echoConfirms(sent, wrong, events[1], nullptr, &why));
        QVERIFY2(why.contains("Cal1 number 8"), qPrintable(why));
        DeviceEvent wrong2 = events[1];
        wrong2.values[4] += 0.0002;
        QVERIFY(!echoConfirms(sent, events[0], wrong2, nullptr, &why));
        QVERIFY(why.contains("Cal2 number 5"));
        DeviceEvent shortLine = events[1];
        shortLine.values.pop_back();
        QVERIFY(!echoConfirms(sent, events[0], shortLine, nullptr, &why));
        DeviceEvent nan = events[0];
        nan.values[0] = std::nan("");
        QVERIFY(!echoConfirms(sent, nan, events[1]));
    }

    void writeBackIsConfirmedAndRetried_data()
    {
        QTest::addColumn<int>("lost");
        QTest::addColumn<int>("attempts");
        QTest::addColumn<bool>("confirmed");
        QTest::addColumn<int>("used");
        QTest::newRow("first time") << 0 << 3 << true << 1;
        QTest::newRow("one lost on the line") << 1 << 3 << true << 2;
        QTest::newRow("never echoed") << 5 << 2 << false << 2;
    }

    void writeBackIsConfirmedAndRetried()
    {
        QFETCH(int, lost);
        QFETCH(int, attempts);
        QFETCH(bool, confirmed);
        QFETCH(int, used);
        VirtualDeviceConfig c;
        c.protocol = Protocol::MotionCal;
        c.rateHz = 100;
        c.lostCalibrationPackets = lost;
        Running dev(c);
        DeviceSession session;
        SessionOptions o;
        o.serial.port = dev.device.path();
        o.protocol = Protocol::MotionCal;
        QString error;
        QVERIFY(session.start(o, &error));
        QTRY_VERIFY_WITH_TIMEOUT(session.samples().size() > 5, 5000);
        Eigen::Matrix3d invW;
        invW << 1.0, 0.02, -0.01, 0.02, 0.98, 0.005, -0.01, 0.005, 1.03;
        CalibrationWriter writer(session);
        QSignalSpy done(&writer, &CalibrationWriter::finished);
        writer.write(CalibrationPacket::fromCalibration({10, -20, 30}, invW, 45.0), attempts, 500);
        QVERIFY(writer.running());
        QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 10000);
        const auto r = done.at(0).at(0).value<WriteBackResult>();
        QCOMPARE(r.confirmed, confirmed);
        QCOMPARE(r.attempts, used);
        QVERIFY2(r.message.startsWith(confirmed ? "Confirmed" : "Not confirmed"),
                 qPrintable(r.message));
        QVERIFY(!writer.running());
    }

    void writeBackToAClosedPortSaysSo()
    {
        DeviceSession session; // never started
        CalibrationWriter writer(session);
        QSignalSpy done(&writer, &CalibrationWriter::finished);
        writer.write(CalibrationPacket{}, 3, 100);
        QCOMPARE(done.count(), 1);
        const auto r = done.at(0).at(0).value<WriteBackResult>();
        QVERIFY(!r.confirmed);
        QVERIFY(r.message.contains("not open"));
    }

    void devicePulledMidStreamKeepsTheRecording()
    {
        VirtualDeviceConfig c;
        c.rateHz = 500;
        Running dev(c);
        DeviceSession session;
        QSignalSpy states(&session, &DeviceSession::stateChanged);
        SessionOptions o;
        o.serial.port = dev.device.path();
        o.protocol = Protocol::MotionCal;
        o.recordPath = m_dir.filePath("pulled.csv");
        QString error;
        QVERIFY(session.start(o, &error));
        QTRY_VERIFY_WITH_TIMEOUT(session.samples().size() >= 100, 10000);
        dev.device.disconnect();
        QTRY_COMPARE_WITH_TIMEOUT(session.link().state(), LinkState::Failed, 10000);
        QVERIFY2(session.link().message().contains("vanished"),
                 qPrintable(session.link().message()));
        const auto received = session.samples().size();
        const auto rec =
            recordingcsv::read(o.recordPath, recordingcsv::Reference::Optional, &error);
        QVERIFY2(rec, qPrintable(error));
        QCOMPARE(static_cast<std::size_t>(rec->size()), received);
    }

    void garbageBetweenGoodFramesLosesNothing_data()
    {
        QTest::addColumn<int>("protocol");
        for (Protocol p : protocol::all())
            QTest::newRow(qPrintable(protocol::name(p))) << static_cast<int>(p);
    }

    void garbageBetweenGoodFramesLosesNothing()
    {
        QFETCH(int, protocol);
        const auto p = static_cast<Protocol>(protocol);
        VirtualDeviceConfig c;
        c.protocol = p;
        c.rateHz = 400;
        c.maxSamples = 200;
        c.garbageEvery = 20;
        c.keepSent = true;
        Running dev(c);
        DeviceSession session;
        SessionOptions o;
        o.serial.port = dev.device.path();
        o.protocol = p;
        QString error;
        QVERIFY(session.start(o, &error));
        // Binary frames have no delimiter to resynchronise on at once: allow the resync to cost
        // the frame the burst lands next to, never more.
        const long long least = p == Protocol::Hmr2300Binary ? 190 : 200;
        QTRY_VERIFY_WITH_TIMEOUT(static_cast<long long>(session.samples().size()) >= least, 15000);
        QTest::qWait(200);
        QVERIFY(static_cast<long long>(session.samples().size()) <= 200);
        QVERIFY(session.rejects().total() > 0);
        const auto sent = decodeAll(p, dev.device.sentSampleBytes());
        QCOMPARE(session.samples().back().sample.raw, sent.back().raw);
    }

    void wrongBaudSaysSo()
    {
        VirtualDeviceConfig c;
        c.rateHz = 500;
        c.deviceBaud = 9600;
        Running dev(c);
        DeviceSession session;
        QSignalSpy warned(&session, &DeviceSession::undecodable);
        SessionOptions o;
        o.serial.port = dev.device.path();
        o.serial.baud = 115200;
        QString error;
        QVERIFY(session.start(o, &error));
        // Within seconds, with the byte rate and what to check, and said again while it lasts.
        QTRY_VERIFY_WITH_TIMEOUT(warned.count() >= 1, 15000);
        const QString said = warned.at(0).at(0).toString();
        QVERIFY2(said.contains("B/s") && said.contains("baud") && said.contains("format"),
                 qPrintable(said));
        QTRY_VERIFY_WITH_TIMEOUT(warned.count() >= 2, 15000);
        QVERIFY(session.samples().empty());
        QCOMPARE(session.undecodableMessage(), warned.last().at(0).toString());
    }

    void silenceIsReportedAndCountsUp()
    {
        VirtualDeviceConfig c;
        c.rateHz = 200;
        c.maxSamples = 20; // then the device falls silent, the port stays open
        Running dev(c);
        DeviceSession session;
        QSignalSpy states(&session, &DeviceSession::stateChanged);
        SessionOptions o;
        o.serial.port = dev.device.path();
        o.serial.noDataTimeoutMs = 400;
        o.protocol = Protocol::MotionCal;
        QString error;
        QVERIFY(session.start(o, &error));
        QTRY_COMPARE_WITH_TIMEOUT(session.link().state(), LinkState::NoData, 5000);
        QVERIFY(session.link().message().contains("no data"));
        QVERIFY(session.link().message().contains("baud"));
        const QString first = session.link().message();
        QTest::qWait(2200);
        // One change of state, then the same state said again each second, counting up.
        int entered = 0;
        for (qsizetype i = 0; i < states.size(); ++i)
            entered += states.at(i).at(0).value<LinkState>() == LinkState::NoData &&
                       (i == 0 || states.at(i - 1).at(0).value<LinkState>() != LinkState::NoData);
        QCOMPARE(entered, 1);
        QVERIFY(states.size() >= 3);
        const QString later = session.link().message();
        QVERIFY2(later != first, qPrintable(later));
        const double seconds = later.section("no data for ", 1).section(' ', 0, 0).toDouble();
        QVERIFY2(seconds >= 2.0, qPrintable(later));
        QCOMPARE(static_cast<int>(session.samples().size()), 20);
    }

    void csvJoinedMidLineDropsTheFragment()
    {
        PseudoTerminal pty;
        // The port opened in the middle of "12000,-3400,41000": the first line is a tail.
        QVERIFY(pty.writeAll("00,41000\n12001,-3400,41000\n12002,-3401,41001\n"));
        DeviceSession session;
        SessionOptions o;
        o.serial.port = pty.slavePath();
        o.protocol = Protocol::Csv;
        QString error;
        QVERIFY(session.start(o, &error));
        QTRY_COMPARE_WITH_TIMEOUT(static_cast<int>(session.samples().size()), 2, 5000);
        QCOMPARE(session.samples()[0].sample.raw, Eigen::Vector3d(12001, -3400, 41000));
        QCOMPARE(session.rejects().byReason.at("partial first line"), 1LL);
    }

    void aStalledStreamIsOnDiskWithinAFlush()
    {
        PseudoTerminal pty;
        QByteArray lines = "\n";
        for (int i = 0; i < 40; ++i)
            lines += QByteArray::number(12000 + i) + ",-3400,41000\n";
        QVERIFY(pty.writeAll(lines));
        DeviceSession session;
        SessionOptions o;
        o.serial.port = pty.slavePath();
        o.protocol = Protocol::Csv;
        o.recordPath = m_dir.filePath("stalled.csv");
        QString error;
        QVERIFY2(session.start(o, &error), qPrintable(error));
        QTRY_COMPARE_WITH_TIMEOUT(static_cast<int>(session.samples().size()), 40, 5000);
        // Nothing more arrives: what came is on disk all the same (within Recorder::kFlushMs;
        // the wait allowed here is only generous for a busy machine), while the session is open.
        auto onDisk = [&] {
            QFile f(o.recordPath);
            return f.open(QIODevice::ReadOnly) ? f.readAll().count('\n') - 1 : -1;
        };
        QTRY_COMPARE_WITH_TIMEOUT(onDisk(), 40LL, 3000);
        QVERIFY(session.recordingError().isEmpty());
    }

    void aFailedWriteIsSaidAtOnceAndCollectionGoesOn()
    {
        // The raw bytes' file on a full disk: the header is written, the first flush fails.
        const QString path = m_dir.filePath("full.csv");
        QFile::remove(path + ".bytes");
        QVERIFY(QFile::link("/dev/full", path + ".bytes"));
        PseudoTerminal pty;
        DeviceSession session;
        QSignalSpy failed(&session, &DeviceSession::recordingFailed);
        SessionOptions o;
        o.serial.port = pty.slavePath();
        o.protocol = Protocol::Csv;
        o.recordPath = path;
        QString error;
        QVERIFY2(session.start(o, &error), qPrintable(error));
        QVERIFY(pty.writeAll("\n12000,-3400,41000\n12001,-3400,41000\n"));
        QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 3000);
        const QString message = failed.first().first().toString();
        QVERIFY2(message.contains("full.csv.bytes") && message.contains("writing failed") &&
                     message.contains("No space left"),
                 qPrintable(message));
        QCOMPARE(session.recordingError(), message);
        // The samples keep coming into memory, and the failure is said once.
        QVERIFY(pty.writeAll("12002,-3400,41000\n12003,-3400,41000\n"));
        QTRY_COMPARE_WITH_TIMEOUT(static_cast<int>(session.samples().size()), 4, 5000);
        QTest::qWait(300);
        QCOMPARE(failed.count(), 1);
        QFile::remove(path + ".bytes");
    }

    void closeAndReopenCarriesOn()
    {
        VirtualDeviceConfig c;
        c.rateHz = 300;
        Running dev(c);
        SerialLink link;
        long long bytes = 0;
        connect(&link, &SerialLink::bytesReceived, this,
                [&](const QByteArray& b, qint64) { bytes += b.size(); });
        SerialSettings s;
        s.port = dev.device.path();
        link.open(s);
        QTRY_VERIFY_WITH_TIMEOUT(bytes > 500, 5000);
        link.close();
        QTRY_COMPARE(link.state(), LinkState::Closed);
        const long long before = bytes;
        link.open(s);
        QTRY_COMPARE(link.state(), LinkState::Open);
        QTRY_VERIFY_WITH_TIMEOUT(bytes > before + 500, 5000);
    }

    void missingPortFailsWithAMessage()
    {
        SerialLink link;
        QSignalSpy spy(&link, &SerialLink::stateChanged);
        SerialSettings s;
        s.port = "/dev/magbench-no-such-port";
        link.open(s);
        QTRY_COMPARE(link.state(), LinkState::Failed);
        QVERIFY2(link.message().contains("no such port"), qPrintable(link.message()));
        QCOMPARE(spy.count(), 1); // once, not over and over
        QVERIFY(!link.write(QByteArray(SerialLink::kMaxPendingBytes + 1, 'x')));
    }
};

QTEST_GUILESS_MAIN(TestDeviceLink)
#include "tst_device_link.moc"
