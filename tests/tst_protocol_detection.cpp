#include "device/Protocol.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace magbench;

namespace {

/// A 50 µT field seen by a sensor turning slowly, with a little noise.
std::vector<Eigen::Vector3d> turningField(int n, unsigned seed)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 20.0);
    std::vector<Eigen::Vector3d> f;
    for (int i = 0; i < n; ++i) {
        const double a = 0.05 * i + seed, b = 0.031 * i;
        f.emplace_back(50000.0 * std::cos(a) * std::cos(b) + noise(rng),
                       50000.0 * std::sin(a) * std::cos(b) + noise(rng),
                       50000.0 * std::sin(b) + noise(rng));
    }
    return f;
}

QByteArray stream(Protocol p, const std::vector<Eigen::Vector3d>& nt)
{
    QByteArray s;
    for (const auto& b : nt)
        s += encodeSample(p, rawFromNt(p, b));
    return s;
}

std::vector<DecodedSample> decodeAll(Protocol p, const QByteArray& bytes)
{
    const auto d = makeDecoder(p);
    std::vector<DecodedSample> samples;
    std::vector<DeviceEvent> events;
    d->feed(bytes, samples, events);
    return samples;
}

} // namespace

class TestProtocolDetection : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void names()
    {
        QCOMPARE(protocol::all().size(), std::size_t(6));
        for (const Protocol p : protocol::all())
            QCOMPARE(protocol::fromName(protocol::name(p)), std::optional<Protocol>(p));
        QCOMPARE(protocol::name(Protocol::Hmr2300Binary), QStringLiteral("hmr2300-binary"));
        QCOMPARE(protocol::name(Protocol::Mavlink), QStringLiteral("mavlink"));
        QCOMPARE(protocol::fromName(" MotionCal "), std::optional<Protocol>(Protocol::MotionCal));
        QVERIFY(!protocol::fromName("nmea"));
    }

    void units()
    {
        QCOMPARE(ntPerUnit(Protocol::MotionCal), 100.0);
        QCOMPARE(ntPerUnit(Protocol::Uni), 1000.0);
        QCOMPARE(ntPerUnit(Protocol::Hmr2300Ascii), 1000.0 / 150.0);
        QCOMPARE(ntPerUnit(Protocol::Hmr2300Binary), 1000.0 / 150.0);
        QCOMPARE(ntPerUnit(Protocol::Csv), 1.0);
        QCOMPARE(ntPerUnit(Protocol::Mavlink), 100.0); // SCALED_IMU: mgauss
        // ±2 G = ±200000 nT is ±30000 HMR2300 counts.
        QCOMPARE(rawFromNt(Protocol::Hmr2300Binary, {200000, -200000, 0}),
                 Eigen::Vector3d(30000, -30000, 0));
        QCOMPARE(rawFromNt(Protocol::MotionCal, {12345, 0, -50}), Eigen::Vector3d(123.45, 0, -0.5));
    }

    void firmwareOutput_data()
    {
        QTest::addColumn<int>("protocol");
        QTest::addColumn<Eigen::Vector3d>("raw");
        QTest::addColumn<QByteArray>("bytes");
        QTest::newRow("raw truncates toward zero")
            << int(Protocol::MotionCal) << Eigen::Vector3d(123.9, -456.9, 0.5)
            << QByteArray("Raw:0,0,8192,0,0,0,123,-456,0\r\n");
        QTest::newRow("uni two decimals")
            << int(Protocol::Uni) << Eigen::Vector3d(12.344, -5.676, 40.1)
            << QByteArray("Uni:0.00,0.00,9.80,0.0000,0.0000,0.0000,12.34,-5.68,40.10\r\n");
        QTest::newRow("hmr ascii")
            << int(Protocol::Hmr2300Ascii) << Eigen::Vector3d(2139, -2899, 5944)
            << QByteArray("  2,139  - 2,899    5,944  \r");
        QTest::newRow("hmr ascii rounds half away")
            << int(Protocol::Hmr2300Ascii) << Eigen::Vector3d(2139.4, -2139.5, -0.4)
            << QByteArray("  2,139  - 2,140        0  \r");
        QTest::newRow("hmr ascii 999, 1000, clamps")
            << int(Protocol::Hmr2300Ascii) << Eigen::Vector3d(999, 1000, 40000)
            << QByteArray("    999    1,000   32,767  \r");
        QTest::newRow("hmr ascii clamps low")
            << int(Protocol::Hmr2300Ascii) << Eigen::Vector3d(-1e9, -5, -12345)
            << QByteArray("-32,767  -     5  -12,345  \r");
        QTest::newRow("hmr binary rounds and clamps")
            << int(Protocol::Hmr2300Binary) << Eigen::Vector3d(7499.6, -40000, 13.2)
            << QByteArray::fromHex("1D4C8001000D0D");
        // A v2 SCALED_IMU from 1/1: acc z 1000 mG, mag rounded and saturated, NaN as 0; the
        // temperature and zmag are zero and truncated, leaving 20 payload bytes (CRC_EXTRA 170).
        QTest::newRow("mavlink scaled_imu")
            << int(Protocol::Mavlink) << Eigen::Vector3d(123.4, -40000, std::nan(""))
            << QByteArray::fromHex("fd1400000001011a0000"
                                   "00000000"
                                   "00000000e803"
                                   "000000000000"
                                   "7b000080"
                                   "6879");
        QTest::newRow("csv shortest exact")
            << int(Protocol::Csv) << Eigen::Vector3d(1.5, -2.25, 1e-7)
            << QByteArray("1.5,-2.25,1e-07\n");
    }

    void firmwareOutput()
    {
        QFETCH(int, protocol);
        QFETCH(Eigen::Vector3d, raw);
        QFETCH(QByteArray, bytes);
        QCOMPARE(encodeSample(static_cast<Protocol>(protocol), raw), bytes);
    }

    void encodeDecodeRoundTrip_data()
    {
        QTest::addColumn<int>("protocol");
        QTest::addColumn<double>("toleranceNt");
        QTest::newRow("csv") << int(Protocol::Csv) << 0.0;
        QTest::newRow("motioncal") << int(Protocol::MotionCal) << 100.0;
        QTest::newRow("uni") << int(Protocol::Uni) << 5.0 + 1e-6;
        QTest::newRow("hmr2300-ascii") << int(Protocol::Hmr2300Ascii) << 1000.0 / 300.0 + 1e-9;
        QTest::newRow("hmr2300-binary") << int(Protocol::Hmr2300Binary) << 1000.0 / 300.0 + 1e-9;
        QTest::newRow("mavlink") << int(Protocol::Mavlink) << 50.0 + 1e-9; // 100 nT per mgauss
    }

    void encodeDecodeRoundTrip()
    {
        QFETCH(int, protocol);
        QFETCH(double, toleranceNt);
        const auto p = static_cast<Protocol>(protocol);
        const auto field = turningField(500, 1);
        const auto samples = decodeAll(p, stream(p, field));
        QCOMPARE(samples.size(), field.size());
        for (std::size_t i = 0; i < field.size(); ++i) {
            const Eigen::Vector3d err = samples[i].nt - field[i];
            QVERIFY2(err.cwiseAbs().maxCoeff() <= toleranceNt, qPrintable(QString::number(i)));
            QVERIFY((samples[i].nt - samples[i].raw * ntPerUnit(p)).norm() < 1e-6);
            if (p == Protocol::MotionCal) // the firmware's int(): toward zero, never away
                QVERIFY((samples[i].nt.cwiseAbs().array() <= field[i].cwiseAbs().array()).all());
        }
    }

    void detectsEachFormatFromAnywhere_data()
    {
        QTest::addColumn<int>("protocol");
        QTest::addColumn<int>("recordLength");
        for (const Protocol p : protocol::all())
            QTest::newRow(qPrintable(protocol::name(p)))
                << int(p) << int(encodeSample(p, rawFromNt(p, {12345, -23456, 34567})).size());
    }

    void detectsEachFormatFromAnywhere()
    {
        QFETCH(int, protocol);
        QFETCH(int, recordLength);
        const auto p = static_cast<Protocol>(protocol);
        const QByteArray s = stream(p, turningField(200, 2));
        // Every start inside a record: mid-line, mid-number, mid-frame.
        for (int start = 0; start <= recordLength; ++start) {
            const Detection d = detectProtocol(QByteArrayView(s).sliced(start, 300));
            QVERIFY2(d.protocol == p && d.confidence >= 0.5,
                     qPrintable(QStringLiteral("start %1: %2 %3 (%4)")
                                    .arg(start)
                                    .arg(protocol::name(d.protocol))
                                    .arg(d.confidence)
                                    .arg(d.reason)));
        }
    }

    void detectsThroughLineNoise()
    {
        std::mt19937 rng(3);
        std::uniform_int_distribution<int> byte(0, 255);
        for (const Protocol p : protocol::all()) {
            QByteArray s;
            int i = 0;
            for (const auto& b : turningField(60, 4)) {
                s += encodeSample(p, rawFromNt(p, b));
                if (++i % 4 == 0) {
                    for (int k = 0; k < 12; ++k)
                        s += char(byte(rng));
                    if (p != Protocol::Hmr2300Binary && p != Protocol::Mavlink)
                        s += "\r\n";
                }
            }
            const Detection d = detectProtocol(QByteArrayView(s).first(600));
            QCOMPARE(protocol::name(d.protocol), protocol::name(p));
            QVERIFY2(d.confidence >= 0.5, qPrintable(d.reason));
        }
    }

    void adafruitStreamIsUni()
    {
        QByteArray s;
        for (const auto& b : turningField(10, 5))
            s += encodeSample(Protocol::MotionCal, rawFromNt(Protocol::MotionCal, b)) +
                 encodeSample(Protocol::Uni, rawFromNt(Protocol::Uni, b));
        const Detection d = detectProtocol(s);
        QCOMPARE(d.protocol, Protocol::Uni);
        QVERIFY(d.confidence > 0.9);
        QVERIFY2(d.reason.contains("Raw:"), qPrintable(d.reason));
    }

    void textVariantsAreCsv_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::newRow("header") << QByteArray("t_s,bx_uT,by_uT,bz_uT\n0.00,12.1,-3.2,40.0\n"
                                              "0.01,12.2,-3.1,40.1\n0.02,12.3,-3.0,40.2\n"
                                              "0.03,12.4,-2.9,40.3\n");
        QTest::newRow("plotter") << QByteArray("mx:12.34,my:-5.67,mz:40.10\r\nmx:12.35,my:-5.66,"
                                               "mz:40.11\r\nmx:12.36,my:-5.65,mz:40.12\r\n");
        QTest::newRow("hmr3300") << QByteArray("1256, -234, -1894\r\n1257, -233, -1893\r\n"
                                               "1258, -232, -1892\r\n");
    }

    void textVariantsAreCsv()
    {
        QFETCH(QByteArray, bytes);
        const Detection d = detectProtocol(bytes);
        QCOMPARE(d.protocol, Protocol::Csv);
        QVERIFY2(d.confidence >= 0.5, qPrintable(d.reason));
    }

    void nothingKnown()
    {
        const Detection empty = detectProtocol({});
        QCOMPARE(empty.confidence, 0.0);
        QVERIFY(!empty.reason.isEmpty());
        std::mt19937 rng(11);
        std::uniform_int_distribution<int> byte(0, 255);
        QByteArray noise;
        for (int i = 0; i < 400; ++i)
            noise += char(byte(rng));
        QVERIFY(detectProtocol(noise).confidence < 0.5);
        QVERIFY(detectProtocol("Hello from the sketch\r\nStarting...\r\n").confidence < 0.5);
    }
};

QTEST_GUILESS_MAIN(TestProtocolDetection)
#include "tst_protocol_detection.moc"
