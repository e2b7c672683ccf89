#include "device/DeviceSession.h"
#include "io/RecordingCsv.h"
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
    struct Running
    {
        explicit Running(const VirtualDeviceConfig& c) : device(c)
        {
            thread = std::thread([this] { device.run(stop); });
        }
        ~Running()
        {
            stop.store(true);
            thread.join();
        }
        VirtualDevice device;
        std::atomic<bool> stop{false};
        std::thread thread;
    };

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
        QTRY_VERIFY_WITH_TIMEOUT(warned.count() == 1, 20000);
        QVERIFY(warned.at(0).at(0).toString().contains("baud"));
        QVERIFY(session.samples().empty());
    }

    void silenceIsReportedOnceThenRecovers()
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
        QTest::qWait(1000);
        int noData = 0;
        for (const auto& args : states)
            noData += args.at(0).value<LinkState>() == LinkState::NoData;
        QCOMPARE(noData, 1);
        QCOMPARE(static_cast<int>(session.samples().size()), 20);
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
