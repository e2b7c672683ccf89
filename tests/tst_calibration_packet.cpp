#include "device/CalibrationPacket.h"
#include "device/Protocol.h"

#include <QTest>

#include <random>

using namespace magbench;

namespace {

/// The [computed] test vector of protocols.md §1.4.
CalibrationPacket testVector()
{
    Eigen::Matrix3d invW;
    invW << 1, 0.02, -0.01, //
        0.02, 0.98, 0.005,  //
        -0.01, 0.005, 1.03;
    return CalibrationPacket::fromCalibration({10, -20, 30}, invW, 45);
}

const QByteArray kTestVectorHex = "7554"
                                  "000000000000000000000000"
                                  "000000000000000000000000"
                                  "000020410000A0C10000F041"
                                  "00003442"
                                  "0000803F48E17A3F0AD7833F0AD7A33C0AD723BC0AD7A33B"
                                  "22E6";

std::vector<CalibrationPacket> receive(QByteArrayView bytes, const std::vector<qsizetype>& cuts,
                                       int* crcFailures = nullptr)
{
    CalibrationPacket::Receiver r;
    std::vector<CalibrationPacket> got;
    qsizetype from = 0;
    for (const qsizetype cut : cuts) {
        r.feed(bytes.sliced(from, cut - from), got);
        from = cut;
    }
    r.feed(bytes.sliced(from), got);
    if (crcFailures)
        *crcFailures = r.crcFailures();
    return got;
}

} // namespace

class TestCalibrationPacket : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void crcCheckValue()
    {
        QCOMPARE(CalibrationPacket::crc16("123456789"), std::uint16_t(0x4B37));
        QCOMPARE(CalibrationPacket::crc16(""), std::uint16_t(0xFFFF));
        // Continuing a CRC over a second part gives the CRC of the whole.
        QCOMPARE(CalibrationPacket::crc16("6789", CalibrationPacket::crc16("12345")),
                 std::uint16_t(0x4B37));
    }

    void testVectorBytes()
    {
        const QByteArray bytes = testVector().toBytes();
        QCOMPARE(bytes.size(), 68);
        QCOMPARE(bytes.toHex().toUpper(), kTestVectorHex.toUpper());
        QCOMPARE(CalibrationPacket::crc16(bytes.first(66)), std::uint16_t(0xE622));
        QCOMPARE(CalibrationPacket::crc16(bytes), std::uint16_t(0));
    }

    void identityPacket()
    {
        CalibrationPacket p; // zero offsets, invW = I, B = 50
        const QByteArray bytes = p.toBytes();
        const QByteArray expected = QByteArray::fromHex("7554") + QByteArray(36, '\0') +
                                    QByteArray::fromHex("000048420000803F0000803F0000803F") +
                                    QByteArray(12, '\0') + QByteArray::fromHex("6AA4");
        QCOMPARE(bytes, expected);
        const auto back = CalibrationPacket::fromBytes(bytes);
        QVERIFY(back);
        QCOMPARE(back->softIron(), Eigen::Matrix3d::Identity());
        QCOMPARE(back->field, 50.0f);
    }

    void parseBack()
    {
        const auto p = CalibrationPacket::fromBytes(QByteArray::fromHex(kTestVectorHex));
        QVERIFY(p);
        QCOMPARE(*p, testVector());
        QCOMPARE(p->hardIron, (std::array<float, 3>{10.0f, -20.0f, 30.0f}));
        QCOMPARE(p->field, 45.0f);
        QCOMPARE(float(p->softIron()(2, 0)), -0.01f);
        QCOMPARE(float(p->softIron()(0, 2)), -0.01f);
        QCOMPARE(float(p->softIron()(1, 2)), 0.005f);
        QCOMPARE(float(p->softIron()(1, 1)), 0.98f);
    }

    void badPacketsSayWhy_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("error");
        const QByteArray good = QByteArray::fromHex(kTestVectorHex);
        QByteArray flipped = good;
        flipped[30] = char(flipped[30] ^ 0x01);
        QByteArray magic = good;
        magic[1] = 0x55;
        QTest::newRow("short") << good.first(67) << "68 bytes, not 67";
        QTest::newRow("long") << good + '\0' << "68 bytes, not 69";
        QTest::newRow("one bit") << flipped << "CRC mismatch";
        QTest::newRow("signature") << magic << "signature";
    }

    void badPacketsSayWhy()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QString, error);
        QString why;
        QVERIFY(!CalibrationPacket::fromBytes(bytes, &why));
        QVERIFY2(why.contains(error), qPrintable(why));
    }

    void receiverTakesAnySplit()
    {
        const QByteArray packet = testVector().toBytes();
        const QByteArray stream = "Raw:\x75," + packet + "\x75\x54junk" + packet;
        for (qsizetype cut = 0; cut <= stream.size(); ++cut) {
            const auto got = receive(stream, {cut});
            QCOMPARE(got.size(), std::size_t(2));
            QCOMPARE(got[0], testVector());
            QCOMPARE(got[1], testVector());
        }
        std::vector<qsizetype> everyByte;
        for (qsizetype i = 1; i < stream.size(); ++i)
            everyByte.push_back(i);
        QCOMPARE(receive(stream, everyByte).size(), std::size_t(2));
    }

    void receiverKeepsTheFirmwaresSignatureRule()
    {
        // After 117 only 84 goes on; any other byte starts over and is dropped, a second 117
        // too: "117, then a whole packet" loses the packet, in NXPMotionSense and the Adafruit
        // sketches alike. The next packet is taken.
        const QByteArray packet = testVector().toBytes();
        for (const QByteArray& before :
             {QByteArray("\x75"), QByteArray("Raw:\x75"), QByteArray("\x75\x75\x75")}) {
            QCOMPARE(receive(before + packet, {}).size(), std::size_t(0));
            QCOMPARE(receive(before + packet + packet, {}).size(), std::size_t(1));
        }
        // Two: the second starts over, the packet's own 117 begins anew.
        QCOMPARE(receive("\x75\x75" + packet, {}).size(), std::size_t(1));
        QCOMPARE(receive("\x75x" + packet, {}).size(), std::size_t(1));
    }

    void receiverResynchronises()
    {
        const QByteArray packet = testVector().toBytes();
        int failures = 0;
        // A packet cut short: the next one starts inside the 68 bytes taken for the first.
        auto got = receive(packet.first(30) + packet, {}, &failures);
        QCOMPARE(got.size(), std::size_t(1));
        QCOMPARE(failures, 1);
        // Corrupted, then good: the good one is found after the CRC failure.
        QByteArray bad = packet;
        bad[40] = char(bad[40] ^ 0x10);
        got = receive(bad + packet, {}, &failures);
        QCOMPARE(got.size(), std::size_t(1));
        QCOMPARE(failures, 1);
        // A 0x75 as the 68th byte of a failed candidate is kept as a possible start.
        QByteArray tail = QByteArray::fromHex("7554") + QByteArray(65, '\x11') + '\x75';
        got = receive(tail + packet.sliced(1), {}, &failures);
        QCOMPARE(got.size(), std::size_t(1));
        QCOMPARE(failures, 1);
        // Random bytes with a fixed seed never fake a packet.
        std::mt19937 rng(2024);
        std::uniform_int_distribution<int> byte(0, 255);
        QByteArray noise;
        for (int i = 0; i < 100000; ++i)
            noise.append(char(i % 97 == 0 ? 0x75 : byte(rng)));
        got = receive(noise + packet, {}, &failures);
        QCOMPARE(got.size(), std::size_t(1));
        QCOMPARE(got[0], testVector());
    }

    void echoLines()
    {
        const QByteArray echo = testVector().echoLines();
        QCOMPARE(echo, QByteArray("Cal1:0.000,0.000,0.000,0.000,0.000,0.000,10.000,-20.000,"
                                  "30.000,45.000\r\n"
                                  "Cal2:1.0000,0.0200,-0.0100,0.0200,0.9800,0.0050,-0.0100,"
                                  "0.0050,1.0300\r\n"));
        // MotionCal's confirmation reads these lines back: they are events on either decoder.
        for (const Protocol p : {Protocol::MotionCal, Protocol::Uni}) {
            const auto decoder = makeDecoder(p);
            std::vector<DecodedSample> samples;
            std::vector<DeviceEvent> events;
            decoder->feed(echo, samples, events);
            QCOMPARE(events.size(), std::size_t(2));
            QCOMPARE(events[0].kind, DeviceEvent::Kind::Cal1);
            QCOMPARE(events[1].kind, DeviceEvent::Kind::Cal2);
            const Eigen::Matrix3d w = testVector().softIron();
            for (int i = 0; i < 9; ++i)
                QVERIFY(std::abs(events[1].values[i] - w(i / 3, i % 3)) <= 5e-5);
            QCOMPARE(events[0].values[9], 45.0);
        }
    }

    void arduinoFloat_data()
    {
        QTest::addColumn<double>("value");
        QTest::addColumn<int>("digits");
        QTest::addColumn<QByteArray>("text");
        QTest::newRow("round half up") << 0.0005 << 3 << QByteArray("0.001");
        QTest::newRow("negative rounds to zero") << -0.0001 << 3 << QByteArray("-0.000");
        QTest::newRow("minus zero") << -0.0 << 2 << QByteArray("0.00");
        QTest::newRow("float 0.98") << double(0.98f) << 4 << QByteArray("0.9800");
        QTest::newRow("integer") << 12.0 << 0 << QByteArray("12");
        QTest::newRow("nan") << qQNaN() << 2 << QByteArray("nan");
        QTest::newRow("inf") << -qInf() << 2 << QByteArray("inf");
        QTest::newRow("ovf") << 5e9 << 2 << QByteArray("ovf");
    }

    void arduinoFloat()
    {
        QFETCH(double, value);
        QFETCH(int, digits);
        QFETCH(QByteArray, text);
        QCOMPARE(CalibrationPacket::arduinoFloat(value, digits), text);
    }

    void roundTripRandomCalibrations()
    {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int i = 0; i < 200; ++i) {
            Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
            for (int r = 0; r < 3; ++r)
                for (int c = r; c < 3; ++c)
                    a(r, c) = a(c, r) = a(r, c) + 0.1 * u(rng);
            const Eigen::Vector3d v(50 * u(rng), 50 * u(rng), 50 * u(rng));
            const CalibrationPacket p = CalibrationPacket::fromCalibration(v, a, 45 + 5 * u(rng));
            const auto back = CalibrationPacket::fromBytes(p.toBytes());
            QVERIFY(back);
            QCOMPARE(*back, p);
            QVERIFY((back->softIron() - a).cwiseAbs().maxCoeff() < 1e-6);
        }
    }
};

QTEST_GUILESS_MAIN(TestCalibrationPacket)
#include "tst_calibration_packet.moc"
