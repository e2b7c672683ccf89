#include "MavlinkTestSupport.h"

#include <QFile>
#include <QTest>

#include <cmath>
#include <random>

using namespace mavlinktest;

/// The decoder: rejects by reason, other traffic, cuts, units, the hold, events, detection.
class TestMavlinkDecoder : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void wrongCrc()
    {
        QByteArray bad = wire(imu(7, 8, 9));
        bad[12] = char(bad[12] ^ 0x40);
        const Decoded d = decode(wire(imu(1, 2, 3)) + bad + wire(imu(4, 5, 6)));
        QCOMPARE(d.samples.size(), std::size_t(2));
        QCOMPARE(d.samples[1].raw, Eigen::Vector3d(4, 5, 6));
        QCOMPARE(d.rejects.summary(), QStringLiteral("1 rejected: 1 bad CRC"));
        QCOMPARE(d.rejects.bytes, static_cast<long long>(bad.size()));
    }

    void truncatedFrameThenGoodFrames()
    {
        const QByteArray cut = wire(imu(11, 12, 13)).first(20);
        QByteArray good;
        for (int i = 0; i < 10; ++i)
            good += wire(imu(std::int16_t(100 + i), 2, 3));
        const Decoded d = decode(cut + good);
        QCOMPARE(d.samples.size(), std::size_t(10)); // the one it swallowed is read again
        QCOMPARE(d.samples[0].raw, Eigen::Vector3d(100, 2, 3));
        QCOMPARE(d.rejects.summary(), QStringLiteral("1 rejected: 1 bad CRC"));
        QCOMPARE(d.rejects.bytes, 20LL);
    }

    void unknownMessageId()
    {
        // A v2 frame of id 0xABCDE (no dialect here has it), with a made-up CRC.
        const QByteArray unknown = QByteArray::fromHex("fd0400000001 01deBC0A"
                                                       "01020304"
                                                       "5555");
        Parser p;
        parseAll(unknown, &p);
        QCOMPARE(p.unknownIds(), 1LL);
        const Decoded d = decode(wire(imu(1, 2, 3)) + unknown + wire(imu(4, 5, 6)));
        QCOMPARE(d.samples.size(), std::size_t(2));
        QCOMPARE(d.rejects.summary(), QStringLiteral("1 rejected: 1 unknown message id"));
        QCOMPARE(d.rejects.bytes, static_cast<long long>(unknown.size()));
    }

    void garbageBetweenFrames()
    {
        QByteArray s;
        std::vector<Eigen::Vector3d> sent;
        qsizetype junk = 0;
        for (int i = 0; i < 100; ++i) {
            sent.emplace_back(i, -i, 2 * i);
            s += wire(imu(std::int16_t(i), std::int16_t(-i), std::int16_t(2 * i)));
            if (i % 5 == 4) {
                QByteArray g = decodertest::randomBytes(40, unsigned(i));
                g[0] = 'x'; // a run that begins as noise
                s += g;
                junk += g.size();
            }
        }
        MavlinkDecoder decoder;
        const Decoded d = feedInPieces(decoder, s);
        QCOMPARE(d.samples.size(), sent.size());
        for (std::size_t i = 0; i < sent.size(); ++i)
            QCOMPARE(d.samples[i].raw, sent[i]);
        QCOMPARE(d.rejects.bytes, static_cast<long long>(junk));
        QCOMPARE(d.rejects.byReason.at(QStringLiteral("bytes between frames")), 20LL);
    }

    void floodIsPassedOver()
    {
        QByteArray s;
        for (int i = 0; i < 50; ++i) {
            s += wire(imu(std::int16_t(i), 1, 2));
            for (int k = 0; k < 5; ++k) {
                Frame att;
                att.messageId = kAttitude;
                att.payload = QByteArray(28, char(k + 1));
                att.sequence = std::uint8_t(k);
                att.systemId = 1;
                att.componentId = 1;
                s += bytesOf(att);
            }
            for (int k = 0; k < 3; ++k) {
                Frame gps;
                gps.messageId = kGpsRawInt;
                gps.payload = QByteArray(52, char(0x20 + k));
                gps.systemId = 1;
                gps.componentId = 1;
                s += bytesOf(gps);
            }
        }
        MavlinkDecoder decoder;
        const Decoded d = feedInPieces(decoder, s, {1000, 1001, 5000});
        QCOMPARE(d.samples.size(), std::size_t(50));
        QCOMPARE(d.samples[49].nt, Eigen::Vector3d(4900, 100, 200));
        QCOMPARE(decoder.ignoredFrames(), 50LL * 8);
        QCOMPARE(d.rejects.total(), 0LL);
        QVERIFY(d.events.empty());
        QCOMPARE(decoder.imuSeen().size(), std::size_t(1));
        QCOMPARE(decoder.imuSeen()[0].count, 50LL);
    }

    void cutAnywhereIsTheSame()
    {
        QByteArray s = decodertest::randomBytes(50, 1);
        std::mt19937 rng(7);
        for (int i = 0; i < 60; ++i) {
            s += wire(imu(std::int16_t(i * 3), std::int16_t(-i), 7), 1, 1, i % 3 == 0 ? 1 : 2);
            if (i % 7 == 0)
                s += wire(heartbeat(kTypeQuadrotor, kAutopilotPx4));
            if (i % 9 == 0)
                s += wire(ParamValue{"COMPASS_OFS_X", float(i) / 3, kParamTypeReal32, 900,
                                     std::uint16_t(i)});
            if (i % 11 == 0)
                s += wire(StatusText{4, "Compass calibration %1 %s", 0, 0});
            if (i % 13 == 0)
                s += wire(CommandAck{kCmdRequestMessage, kResultAccepted, 0, 0, 255, 190});
            if (i % 8 == 0)
                s += signedFrame(wire(imu(1, 1, 1)));
            if (i % 10 == 5) {
                QByteArray bad = wire(imu(1, 2, 3));
                bad[bad.size() - 1] = char(bad.back() ^ 1);
                s += bad + decodertest::randomBytes(30, unsigned(i));
            }
        }
        const Decoded whole = decode(s);
        QVERIFY(whole.samples.size() >= 60);
        QVERIFY(whole.events.size() >= 20);
        QVERIFY(whole.rejects.total() > 0);
        std::vector<qsizetype> each;
        for (qsizetype i = 1; i < s.size(); ++i)
            each.push_back(i);
        QVERIFY(decodertest::same(whole, decode(s, {}, each)));
        for (int round = 0; round < 20; ++round) {
            std::vector<qsizetype> cuts;
            for (qsizetype at = 0; at < s.size();) {
                at += std::uniform_int_distribution<qsizetype>(1, 90)(rng);
                if (at < s.size())
                    cuts.push_back(at);
            }
            const Decoded d = decode(s, {}, cuts);
            QVERIFY(decodertest::same(whole, d));
            for (std::size_t i = 0; i < d.events.size(); ++i) {
                QCOMPARE(d.events[i].payload, whole.events[i].payload);
                QCOMPARE(d.events[i].messageId, whole.events[i].messageId);
            }
        }
    }

    void units()
    {
        const Decoded scaled = decode(wire(imu(123, -456, 789)));
        QCOMPARE(scaled.samples.at(0).raw, Eigen::Vector3d(123, -456, 789));
        QCOMPARE(scaled.samples.at(0).nt, Eigen::Vector3d(12300, -45600, 78900)); // mgauss

        HighresImu h;
        h.mag = {0.5f, -0.25f, 0.125f};
        MavlinkSource highres;
        highres.messageId = kHighresImu;
        const Decoded hd = decode(wire(h), highres);
        QCOMPARE(hd.samples.at(0).nt, Eigen::Vector3d(50000, -25000, 12500)); // gauss
        h.fieldsUpdated = 0x3f; // acc and gyro new, the magnetometer not: no sample
        QVERIFY(decode(wire(h), highres).samples.empty());
        h.fieldsUpdated = 0x1ff;
        h.mag[1] = floatOfBits(0x7f800000); // +inf
        const Decoded inf = decode(wire(h), highres);
        QVERIFY(inf.samples.empty());
        QCOMPARE(inf.rejects.summary(), QStringLiteral("1 rejected: 1 not finite"));

        RawImu r;
        r.mag = {300, -150, 15};
        MavlinkSource raw;
        raw.messageId = kRawImu;
        raw.rawImuNtPerUnit = 1000.0 / 1.5;
        const Decoded rd = decode(wire(r), raw);
        QCOMPARE(rd.samples.at(0).raw, Eigen::Vector3d(300, -150, 15));
        QVERIFY((rd.samples.at(0).nt - Eigen::Vector3d(200000, -100000, 10000)).norm() < 1e-6);

        // The second compass: SCALED_IMU frames are seen and passed over.
        MavlinkSource second;
        second.messageId = kScaledImu2;
        MavlinkDecoder d(second);
        const Decoded two = feedInPieces(d, wire(imu(1, 2, 3)) + wire(imu(4, 5, 6, kScaledImu2)) +
                                                wire(imu(7, 8, 9, kScaledImu2), 2, 1));
        QCOMPARE(two.samples.size(), std::size_t(1)); // system 1 was heard first
        QCOMPARE(two.samples[0].raw, Eigen::Vector3d(4, 5, 6));
        QCOMPARE(d.sampleSystemId(), std::uint8_t(1));
        QCOMPARE(d.imuSeen().size(), std::size_t(3));
        QCOMPARE(d.imuSeen()[0].messageId, std::uint32_t(kScaledImu));
        QCOMPARE(d.imuSeen()[0].lastNt, Eigen::Vector3d(100, 200, 300));
        QCOMPARE(d.imuSeen()[2].systemId, std::uint8_t(2));
        QCOMPARE(d.ignoredFrames(), 2LL);
    }

    void holdUntilCorrected()
    {
        MavlinkSource source;
        source.holdUntilCorrected = true;
        MavlinkDecoder d(source);
        std::vector<DecodedSample> samples;
        std::vector<DeviceEvent> events;
        QVERIFY(!d.released());
        d.feed(wire(imu(10, 20, 30)) + wire(imu(10, 20, 30)), samples, events);
        QVERIFY(samples.empty());
        QCOMPARE(d.held(), 2LL);
        Eigen::Matrix3d m = Eigen::Matrix3d::Identity() * 2;
        d.setCorrection(m, Eigen::Vector3d(1, 2, 3));
        QVERIFY(d.released());
        d.feed(wire(imu(10, 20, 30)), samples, events);
        QCOMPARE(samples.size(), std::size_t(1));
        QCOMPARE(samples[0].raw, Eigen::Vector3d(10, 20, 30));
        QCOMPARE(samples[0].nt, Eigen::Vector3d(2001, 4002, 6003));
        d.release();
        d.feed(wire(imu(10, 20, 30)), samples, events);
        QCOMPARE(samples[1].nt, Eigen::Vector3d(1000, 2000, 3000));
        QCOMPARE(d.held(), 2LL);
        QVERIFY(MavlinkDecoder().released()); // no hold asked: samples flow at once
        // released at once by release(), nothing to undo
        MavlinkDecoder e(source);
        e.release();
        e.feed(wire(imu(1, 1, 1)), samples, events);
        QCOMPARE(samples.size(), std::size_t(3));
    }

    void events()
    {
        QByteArray s = wire(heartbeat(kTypeGcs, kAutopilotInvalid), 255, 190);
        s += wire(heartbeat(26, kAutopilotInvalid), 1, 154); // a gimbal
        s += wire(heartbeat(kTypeQuadrotor, kAutopilotArdupilotmega), 1, 1);
        s += wire(heartbeat(kTypeGcs, kAutopilotInvalid), 255, 190);
        s += wire(ParamValue{"COMPASS_DIA_X", 1.25f, kParamTypeReal32, 1200, 17});
        s += wire(CommandAck{kCmdSetMessageInterval, kResultAccepted, 0, 0, 255, 190});
        s += wire(StatusText{6, "Ready\tto\nFLY", 0, 0});
        MavlinkDecoder d;
        const Decoded out = feedInPieces(d, s);
        QCOMPARE(out.events.size(), std::size_t(7));
        for (const auto& e : out.events) {
            QCOMPARE(e.kind, DeviceEvent::Kind::Mavlink);
            QCOMPARE(int(e.payload.size()), messageInfo(e.messageId)->length);
        }
        QCOMPARE(out.events[0].systemId, std::uint8_t(255));
        QCOMPARE(out.events[0].componentId, std::uint8_t(190));
        QCOMPARE(out.events[2].text, QStringLiteral("HEARTBEAT 1/1: type 2, autopilot 3, base "
                                                    "mode 81, custom mode 0, status 4, version 3"));
        QVERIFY(d.vehicleHeartbeat());
        QCOMPARE(d.vehicleHeartbeat()->autopilot, kAutopilotArdupilotmega);
        QCOMPARE(d.vehicleSystemId(), std::uint8_t(1));
        QCOMPARE(d.vehicleComponentId(), std::uint8_t(1));
        QCOMPARE(out.events[4].messageId, std::uint32_t(kParamValue));
        QCOMPARE(out.events[4].text,
                 QStringLiteral("PARAM_VALUE 1/1: COMPASS_DIA_X = 1.25 (type 9, "
                                "index 17 of 1200)"));
        QCOMPARE(out.events[4].values, (std::vector<double>{1.25, 9, 17, 1200}));
        QCOMPARE(ParamValue::parse(out.events[4].payload).paramId, QByteArray("COMPASS_DIA_X"));
        QCOMPARE(out.events[5].values, (std::vector<double>{511, 0, 0, 0}));
        QCOMPARE(out.events[6].text, QStringLiteral("STATUSTEXT 1/1: [6] Ready to FLY"));
        QCOMPARE(d.ignoredFrames(), 0LL);
    }

    void detection()
    {
        QByteArray s = wire(heartbeat(kTypeQuadrotor, kAutopilotArdupilotmega));
        for (int i = 0; i < 10; ++i)
            s += wire(imu(std::int16_t(200 + i), -100, 400));
        const Detection d = detectProtocol(QByteArrayView(s).sliced(5));
        QCOMPARE(d.protocol, Protocol::Mavlink);
        QVERIFY2(d.confidence >= 0.8, qPrintable(d.reason));
        QCOMPARE(d.reason, QStringLiteral("10 MAVLink frames pass their CRC (v2: SCALED_IMU)"));
        const Detection h = detectProtocol(wire(heartbeat(kTypeQuadrotor, kAutopilotPx4)));
        QVERIFY2(h.protocol != Protocol::Mavlink || h.confidence < 0.5, qPrintable(h.reason));
        const Detection both = detectProtocol(wire(imu(1, 2, 3), 1, 1, 1) + s);
        QCOMPARE(
            both.reason,
            QStringLiteral("12 MAVLink frames pass their CRC (v1, v2: SCALED_IMU, HEARTBEAT)"));
    }

    void fuzzSeedsAreMavlink()
    {
        // The fuzz seeds (tests/fuzz/corpus/decoders/mavlink-*.bin, 7 choice bytes first) are
        // real-looking streams: they must decode, or the fuzzer starts from noise.
        const QString dir = QStringLiteral(MAGBENCH_SOURCE_DIR "/tests/fuzz/corpus/decoders/");
        const std::vector<std::tuple<const char*, std::uint32_t, std::size_t, std::size_t>> seeds =
            {{"mavlink-ardupilot.bin", kScaledImu, 8, 6},
             {"mavlink-px4-highres.bin", kHighresImu, 6, 1},
             {"mavlink-noisy.bin", kScaledImu, 2, 0}};
        for (const auto& [name, id, samples, events] : seeds) {
            QFile f(dir + QLatin1String(name));
            QVERIFY2(f.open(QIODevice::ReadOnly), name);
            const QByteArray bytes = f.readAll().mid(7);
            MavlinkSource source;
            source.messageId = id;
            const Decoded d = decode(bytes, source);
            QCOMPARE(d.samples.size(), samples);
            QCOMPARE(d.events.size(), events);
            QCOMPARE(detectProtocol(bytes).protocol, Protocol::Mavlink);
        }
    }

    void throughTheProtocolLayer()
    {
        MavlinkSource source;
        source.messageId = kRawImu;
        const auto decoder = makeDecoder(Protocol::Mavlink, {}, source);
        QCOMPARE(decoder->protocol(), Protocol::Mavlink);
        const auto* m = dynamic_cast<const MavlinkDecoder*>(decoder.get());
        QVERIFY(m);
        QCOMPARE(m->source().messageId, std::uint32_t(kRawImu));
        QCOMPARE(protocol::name(Protocol::Mavlink), QStringLiteral("mavlink"));
        QCOMPARE(ntPerUnit(Protocol::Mavlink), 100.0);
        // encodeSample: rounded, saturating at int16, NaN as 0.
        const QByteArray f = encodeSample(Protocol::Mavlink, {123.6, -40000, std::nan("")});
        const auto frames = parseAll(f);
        QCOMPARE(frames.size(), std::size_t(1));
        QCOMPARE(frames[0].systemId, std::uint8_t(1));
        const ScaledImu back = ScaledImu::parse(kScaledImu, frames[0].payload);
        QCOMPARE(back.mag, (std::array<std::int16_t, 3>{124, -32768, 0}));
    }
};

QTEST_GUILESS_MAIN(TestMavlinkDecoder)
#include "tst_mavlink_decoder.moc"
