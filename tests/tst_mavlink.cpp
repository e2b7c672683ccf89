#include "MavlinkTestSupport.h"

#include <QTest>

#include <cstring>
#include <random>

using namespace mavlinktest;

namespace {

/// Any value of an integer type, every bit random.
template <class T> T randomInt(std::mt19937& rng)
{
    const std::uint64_t bits = std::uint64_t(rng()) << 32 | rng();
    T v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
}

float randomFloat(std::mt19937& rng)
{
    return std::uniform_real_distribution<float>(-1e6f, 1e6f)(rng);
}

QByteArray randomText(std::mt19937& rng, int most)
{
    QByteArray s;
    const int n = std::uniform_int_distribution<int>(0, most)(rng);
    for (int i = 0; i < n; ++i)
        s.append(char(std::uniform_int_distribution<int>(1, 126)(rng)));
    return s;
}

template <class M> void checkRoundTrip(const M& m, std::uint32_t id)
{
    const QByteArray p = m.payload();
    QCOMPARE(int(p.size()), messageInfo(id)->length);
    M back;
    if constexpr (std::is_same_v<M, ScaledImu>)
        back = M::parse(id, p);
    else
        back = M::parse(p);
    QVERIFY(back == m);
    const auto frames = parseAll(wire(m, 7, 9));
    QCOMPARE(frames.size(), std::size_t(1));
    QCOMPARE(frames[0].messageId, id);
    QCOMPARE(frames[0].payload, p); // truncated on the wire, zero-filled again
}

} // namespace

/// The codec: CRC, the message table, the wire layout, framing v1/v2, truncation, signing.
class TestMavlink : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void crcCheckValue()
    {
        QCOMPARE(crcX25("123456789"), std::uint16_t(0x6F91));
        QCOMPARE(crcX25({}), std::uint16_t(0xFFFF));
    }

    void table()
    {
        const std::vector<std::pair<const char*, int>> known = {{"HEARTBEAT", 50},
                                                                {"PARAM_VALUE", 220},
                                                                {"PARAM_SET", 168},
                                                                {"SCALED_IMU", 170},
                                                                {"RAW_IMU", 144},
                                                                {"HIGHRES_IMU", 93},
                                                                {"SCALED_IMU2", 76},
                                                                {"SCALED_IMU3", 46},
                                                                {"STATUSTEXT", 83},
                                                                {"COMMAND_LONG", 152},
                                                                {"COMMAND_ACK", 143},
                                                                {"PARAM_REQUEST_READ", 214},
                                                                {"PARAM_REQUEST_LIST", 159},
                                                                {"REQUEST_DATA_STREAM", 148},
                                                                {"ATTITUDE", 39},
                                                                {"GPS_RAW_INT", 24}};
        const std::vector<std::uint32_t> ids = {0,   22, 23, 26, 27, 105, 116, 129,
                                                253, 76, 77, 20, 21, 66,  30,  24};
        for (std::size_t i = 0; i < ids.size(); ++i) {
            const MessageInfo* m = messageInfo(ids[i]);
            QVERIFY(m);
            QCOMPARE(QByteArray(m->name), QByteArray(known[i].first));
            QCOMPARE(int(m->crcExtra), known[i].second);
        }
        QCOMPARE(messageInfo(kScaledImu)->baseLength, 22);
        QCOMPARE(messageInfo(kScaledImu)->length, 24);
        QCOMPARE(messageInfo(kCommandAck)->baseLength, 3);
        // ardupilotmega.xml and its includes: SENSOR_OFFSETS, MAG_CAL_PROGRESS, uAvionix, icarous.
        for (const std::uint32_t id : {150u, 191u, 10001u, 42000u, 11000u})
            QVERIFY2(messageInfo(id), qPrintable(QString::number(id)));
        QVERIFY(!messageInfo(0xABCDE));
        QVERIFY(!messageInfo(3));
    }

    void heartbeatByHand()
    {
        // HEARTBEAT of a quadrotor (type 2) running ArduPilot (autopilot 3), base mode 0x51,
        // custom mode 0, status ACTIVE (4), MAVLink 3, from system 1, component 1, sequence 0.
        // Wire order (largest type first): custom_mode u32 = 00 00 00 00, then type 02,
        // autopilot 03, base_mode 51, system_status 04, mavlink_version 03: 9 bytes, the last
        // not zero, so nothing is truncated.
        // v2 header: FD, len 09, incompat 00, compat 00, seq 00, sys 01, comp 01, id 00 00 00.
        // CRC X.25 over the 18 bytes after FD gives 0x16CC; going on with CRC_EXTRA 50 (0x32)
        // gives 0x1EE7, sent low byte first: E7 1E.
        const auto v2 = QByteArray::fromHex("fd0900000001010000000000000002035104"
                                            "03e71e");
        QCOMPARE(wire(heartbeat(kTypeQuadrotor, kAutopilotArdupilotmega)), v2);
        // v1: FE, len 09, seq 00, sys 01, comp 01, id 00; the CRC over those 14 bytes and 0x32.
        const auto v1 = QByteArray::fromHex("fe09000101000000000002035104037ddd");
        QCOMPARE(wire(heartbeat(kTypeQuadrotor, kAutopilotArdupilotmega), 1, 1, 1), v1);
        const auto frames = parseAll(v1 + v2);
        QCOMPARE(frames.size(), std::size_t(2));
        QCOMPARE(frames[0].version, 1);
        QCOMPARE(frames[1].version, 2);
        QVERIFY(Heartbeat::parse(frames[0].payload) == Heartbeat::parse(frames[1].payload));
        QCOMPARE(Heartbeat::parse(frames[1].payload).baseMode, std::uint8_t(0x51));
    }

    void everyStructRoundTrips()
    {
        std::mt19937 rng(25);
        for (int round = 0; round < 200; ++round) {
            Heartbeat h;
            h.type = randomInt<std::uint8_t>(rng);
            h.autopilot = randomInt<std::uint8_t>(rng);
            h.baseMode = randomInt<std::uint8_t>(rng);
            h.customMode = randomInt<std::uint32_t>(rng);
            h.systemStatus = randomInt<std::uint8_t>(rng);
            h.mavlinkVersion = randomInt<std::uint8_t>(rng);
            checkRoundTrip(h, kHeartbeat);
            ParamRequestRead rr{randomInt<std::uint8_t>(rng), randomInt<std::uint8_t>(rng),
                                randomText(rng, 16), randomInt<std::int16_t>(rng)};
            checkRoundTrip(rr, kParamRequestRead);
            checkRoundTrip(
                ParamRequestList{randomInt<std::uint8_t>(rng), randomInt<std::uint8_t>(rng)},
                kParamRequestList);
            ParamValue pv{randomText(rng, 16), randomFloat(rng), randomInt<std::uint8_t>(rng),
                          randomInt<std::uint16_t>(rng), randomInt<std::uint16_t>(rng)};
            if (round == 0)
                pv.paramValue = floatOfBits(0x7fc00000); // a NaN, compared to its bits
            checkRoundTrip(pv, kParamValue);
            ParamSet ps{randomInt<std::uint8_t>(rng), randomInt<std::uint8_t>(rng),
                        randomText(rng, 16), randomFloat(rng), randomInt<std::uint8_t>(rng)};
            checkRoundTrip(ps, kParamSet);
            for (const std::uint32_t id : {kScaledImu, kScaledImu2, kScaledImu3}) {
                ScaledImu s;
                s.messageId = id;
                s.timeBootMs = randomInt<std::uint32_t>(rng);
                for (int i = 0; i < 3; ++i) {
                    s.acc[i] = randomInt<std::int16_t>(rng);
                    s.gyro[i] = randomInt<std::int16_t>(rng);
                    s.mag[i] = randomInt<std::int16_t>(rng);
                }
                s.temperature = randomInt<std::int16_t>(rng);
                checkRoundTrip(s, id);
            }
            RawImu r;
            r.timeUsec = randomInt<std::uint64_t>(rng);
            for (int i = 0; i < 3; ++i) {
                r.acc[i] = randomInt<std::int16_t>(rng);
                r.gyro[i] = randomInt<std::int16_t>(rng);
                r.mag[i] = randomInt<std::int16_t>(rng);
            }
            r.imuId = randomInt<std::uint8_t>(rng);
            r.temperature = randomInt<std::int16_t>(rng);
            checkRoundTrip(r, kRawImu);
            HighresImu hi;
            hi.timeUsec = randomInt<std::uint64_t>(rng);
            for (int i = 0; i < 3; ++i) {
                hi.acc[i] = randomFloat(rng);
                hi.gyro[i] = randomFloat(rng);
                hi.mag[i] = randomFloat(rng);
            }
            hi.absPressure = randomFloat(rng);
            hi.diffPressure = randomFloat(rng);
            hi.pressureAlt = randomFloat(rng);
            hi.temperature = randomFloat(rng);
            hi.fieldsUpdated = randomInt<std::uint16_t>(rng);
            hi.imuId = randomInt<std::uint8_t>(rng);
            checkRoundTrip(hi, kHighresImu);
            checkRoundTrip(
                RequestDataStream{randomInt<std::uint8_t>(rng), randomInt<std::uint8_t>(rng),
                                  randomInt<std::uint8_t>(rng), randomInt<std::uint16_t>(rng),
                                  randomInt<std::uint8_t>(rng)},
                kRequestDataStream);
            CommandLong cl{randomInt<std::uint8_t>(rng),
                           randomInt<std::uint8_t>(rng),
                           randomInt<std::uint16_t>(rng),
                           randomInt<std::uint8_t>(rng),
                           {}};
            for (float& p : cl.params)
                p = randomFloat(rng);
            checkRoundTrip(cl, kCommandLong);
            checkRoundTrip(CommandAck{randomInt<std::uint16_t>(rng), randomInt<std::uint8_t>(rng),
                                      randomInt<std::uint8_t>(rng), randomInt<std::int32_t>(rng),
                                      randomInt<std::uint8_t>(rng), randomInt<std::uint8_t>(rng)},
                           kCommandAck);
            checkRoundTrip(StatusText{randomInt<std::uint8_t>(rng), randomText(rng, 50),
                                      randomInt<std::uint16_t>(rng), randomInt<std::uint8_t>(rng)},
                           kStatusText);
        }
        // Full-width texts go without a NUL and come back whole.
        ParamValue full;
        full.paramId = "COMPASS_OFS2_XYZ";
        QCOMPARE(ParamValue::parse(full.payload()).paramId, full.paramId);
        StatusText longText;
        longText.text = QByteArray(60, 'x');
        QCOMPARE(StatusText::parse(longText.payload()).text, QByteArray(50, 'x'));
    }

    void wireLayout()
    {
        // Expected bytes from Python's struct.pack over the XML's fields in wire order (by type
        // size, then extensions), not from this codec.
        const auto hex = [](const char* h) { return QByteArray::fromHex(h); };
        QCOMPARE((Heartbeat{2, 12, 0x81, 0x01020304, 3, 3}.payload()), hex("04030201020c810303"));
        QCOMPARE((ParamRequestRead{1, 2, "MAG_CAL", -1}.payload()),
                 hex("ffff01024d41475f43414c000000000000000000"));
        QCOMPARE((ParamRequestList{1, 190}.payload()), hex("01be"));
        QCOMPARE((ParamValue{"CAL_MAG0_XOFF", 0.5f, 9, 700, 42}.payload()),
                 hex("0000003fbc022a0043414c5f4d4147305f584f464600000009"));
        QCOMPARE((ParamSet{1, 1, "COMPASS_OFS_X", -12.25f, 9}.payload()),
                 hex("000044c10101434f4d504153535f4f46535f5800000009"));
        ScaledImu s{kScaledImu, 0x11223344, {1, 2, 3}, {4, 5, 6}, {-7, 8, 9}, 2500};
        QCOMPARE(s.payload(), hex("44332211010002000300040005000600f9ff08000900c409"));
        RawImu r{0x0102030405060708, {1, 2, 3}, {4, 5, 6}, {-7, 8, 9}, 2, -100};
        QCOMPARE(r.payload(), hex("0807060504030201010002000300040005000600f9ff08000900029cff"));
        HighresImu h{5,
                     {1.5f, 2.5f, 3.5f},
                     {4.5f, 5.5f, 6.5f},
                     {0.25f, -0.5f, 0.75f},
                     1013.25f,
                     0.5f,
                     12.0f,
                     21.5f,
                     0x1ff,
                     1};
        QCOMPARE(h.payload(), hex("05000000000000000000c03f0000204000006040000090400000b0400000d0"
                                  "400000803e000000bf0000403f00507d440000003f000040410000ac41ff"
                                  "0101"));
        QCOMPARE((RequestDataStream{1, 1, 1, 50, 1}.payload()), hex("320001010101"));
        CommandLong c{1, 1, 512, 3, {26, 1, 0, 0, 0, 0, -2}};
        QCOMPARE(c.payload(), hex("0000d0410000803f00000000000000000000000000000000000000c000020101"
                                  "03"));
        QCOMPARE((CommandAck{511, 4, 50, -3, 255, 190}.payload()), hex("ff010432fdffffffffbe"));
        QCOMPARE((StatusText{2, "PreArm: Compass not calibrated", 7, 1}.payload()),
                 hex("0250726541726d3a20436f6d70617373206e6f742063616c696272617465640000000000"
                     "000000000000000000000000000000070001"));
    }

    void v1AndV2()
    {
        ScaledImu m = imu(100, -200, 300);
        m.temperature = 2500; // an extension: not in a v1 frame
        const QByteArray v1 = wire(m, 1, 1, 1), v2 = wire(m);
        QCOMPARE(int(v1.size()), 6 + 22 + 2);
        QCOMPARE(int(v2.size()), 10 + 24 + 2);
        QCOMPARE(std::uint8_t(v1[0]), kMagicV1);
        QCOMPARE(std::uint8_t(v2[0]), kMagicV2);
        const auto frames = parseAll(v1 + v2);
        QCOMPARE(frames.size(), std::size_t(2));
        QCOMPARE(int(frames[0].payload.size()), 24); // zero-filled to the full length
        QCOMPARE(ScaledImu::parse(kScaledImu, frames[0].payload).temperature, std::int16_t(0));
        QVERIFY(ScaledImu::parse(kScaledImu, frames[1].payload) == m);
        // A v1 HEARTBEAT header claiming 255 bytes is noise, not a frame to wait for.
        Parser p;
        const auto after = parseAll(QByteArray::fromHex("feff00010100") + v2, &p);
        QCOMPARE(after.size(), std::size_t(1));
        QCOMPARE(p.pending(), 0);
        QCOMPARE(p.skippedBytes(), 6LL);
        Frame big = frameOf(m, 1, 1, 0, 1);
        big.messageId = 300; // v1 ids are one byte
        QVERIFY(encodeFrame(big).isEmpty());
        big.messageId = 0xABCDE;
        big.version = 2;
        QVERIFY(encodeFrame(big).isEmpty());
    }

    void v2Truncation()
    {
        // zmag and the temperature are zero, ymag's high byte is not: 20 payload bytes sent.
        const ScaledImu m = imu(5, 0x0100, 0);
        const QByteArray f = wire(m);
        QCOMPARE(int(std::uint8_t(f[1])), 20);
        QCOMPARE(int(f.size()), 10 + 20 + 2);
        const auto frames = parseAll(f);
        QCOMPARE(frames.size(), std::size_t(1));
        QCOMPARE(frames[0].payload, m.payload());
        QVERIFY(ScaledImu::parse(kScaledImu, frames[0].payload) == m);
        // All zero: one byte is kept.
        const QByteArray zero = wire(ParamRequestList{});
        QCOMPARE(int(std::uint8_t(zero[1])), 1);
        QCOMPARE(parseAll(zero).at(0).payload, QByteArray(2, '\0'));
    }

    void signedFrameIsAccepted()
    {
        const QByteArray s = signedFrame(wire(imu(1, 2, 3)));
        Parser p;
        const auto frames = parseAll(s + wire(imu(4, 5, 6)), &p);
        QCOMPARE(frames.size(), std::size_t(2));
        QCOMPARE(frames[0].incompatFlags, kIncompatSigned);
        QCOMPARE(ScaledImu::parse(kScaledImu, frames[0].payload).mag[2], std::int16_t(3));
        QCOMPARE(p.skippedBytes(), 0LL);
        QCOMPARE(p.lastFrameSizes().front(), int(s.size()));
        const Decoded d = decode(s + s);
        QCOMPARE(d.samples.size(), std::size_t(2));
        QCOMPARE(d.rejects.total(), 0LL);
    }
};

QTEST_GUILESS_MAIN(TestMavlink)
#include "tst_mavlink.moc"
