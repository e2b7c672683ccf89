#include "device/Hmr2300Commands.h"
#include "device/Hmr2300Decoder.h"
#include "device/Protocol.h"

#include "DecoderTestSupport.h"

#include <QTest>

#include <random>

using namespace magbench;

namespace {

using namespace decodertest;

Decoded decode(Protocol p, QByteArrayView bytes, const std::vector<qsizetype>& cuts = {})
{
    Hmr2300Decoder decoder(p);
    return feedInPieces(decoder, bytes, cuts);
}

QByteArray frame(int x, int y, int z)
{
    return encodeSample(Protocol::Hmr2300Binary, Eigen::Vector3d(x, y, z));
}

/// Readings of a slowly turning sensor whose x axis sits at 0x0Dxx counts (about 0.23 G), so
/// that x's high byte fakes a frame end in every frame, and whose y often has 0x0D low bytes.
std::vector<Eigen::Vector3d> awkwardReadings(int n, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> noise(-3, 3);
    std::vector<Eigen::Vector3d> r;
    for (int i = 0; i < n; ++i)
        r.emplace_back(3400 + noise(rng), (i % 3 == 0) ? 13 : 0x0D0D + noise(rng),
                       -7000 + 5 * i + noise(rng));
    return r;
}

QByteArray noise(int n, unsigned seed, bool withLineEnds)
{
    return randomBytes(static_cast<std::size_t>(n), seed, withLineEnds);
}

using Kind = Hmr2300Commands::Kind;

} // namespace

class TestHmr2300 : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void asciiCaptures_data()
    {
        QTest::addColumn<QByteArray>("line");
        QTest::addColumn<Eigen::Vector3d>("counts");
        QTest::newRow("flyboy") << QByteArray("  2,139  - 2,899    5,944  ")
                                << Eigen::Vector3d(2139, -2899, 5944);
        QTest::newRow("below 1000")
            << QByteArray("  4,630  -   548  - 4,937  ") << Eigen::Vector3d(4630, -548, -4937);
        QTest::newRow("flight unit")
            << QByteArray("-32,000  -32,000  -32,000  ") << Eigen::Vector3d(-32000, -32000, -32000);
        QTest::newRow("small") << QByteArray("      0  -     5   12,345  ")
                               << Eigen::Vector3d(0, -5, 12345);
    }

    void asciiCaptures()
    {
        QFETCH(QByteArray, line);
        QFETCH(Eigen::Vector3d, counts);
        QCOMPARE(line.size(), 27);
        const Decoded d = decode(Protocol::Hmr2300Ascii, line + '\r');
        QCOMPARE(d.rejects.total(), 0);
        QCOMPARE(d.samples.size(), std::size_t(1));
        QCOMPARE(d.samples[0].raw, counts);
        QVERIFY((d.samples[0].nt - counts * 1000.0 / 150.0).norm() < 1e-9);
        // The encoder writes exactly the device's layout.
        QCOMPARE(encodeSample(Protocol::Hmr2300Ascii, counts), line + '\r');
    }

    void asciiBadLines_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<int>("samples");
        QTest::addColumn<QString>("rejects");
        const QByteArray good = "  2,139  - 2,899    5,944  ";
        QTest::newRow("short") << QByteArray("  2,139  - 2,899    5,944 \r") << 0
                               << "1 rejected: 1 wrong line length";
        QTest::newRow("started mid-line")
            << QByteArray("139  - 2,899    5,944  \r") << 0 << "1 rejected: 1 wrong line length";
        QTest::newRow("decimal point")
            << QByteArray("  2,139  - 2,899    5,9.4  \r") << 0 << "1 rejected: 1 bad field";
        QTest::newRow("comma misplaced")
            << QByteArray("  21,39  - 2,899    5,944  \r") << 0 << "1 rejected: 1 bad field";
        QTest::newRow("no gap") << QByteArray("  2,1391 - 2,899    5,944  \r") << 0
                                << "1 rejected: 1 bad field";
        QTest::newRow("beyond int16")
            << QByteArray("  2,139  - 2,899   99,999  \r") << 0 << "1 rejected: 1 out of range";
        QTest::newRow("noise") << QByteArray("\x01\x02\x80\r") << 0 << "1 rejected: 1 not text";
        QTest::newRow("noise before a reading")
            << "\xfe\x01" + good + "\r" << 1 << "1 rejected: 1 not text";
        QTest::newRow("space before a reading")
            << " " + good + "\r" << 1 << "1 rejected: 1 wrong line length";
        QTest::newRow("lf after cr") << good + "\r\n" + good + "\r\n" << 2 << "nothing rejected";
    }

    void asciiBadLines()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(int, samples);
        QFETCH(QString, rejects);
        const Decoded d = decode(Protocol::Hmr2300Ascii, bytes);
        QCOMPARE(int(d.samples.size()), samples);
        QCOMPARE(d.rejects.summary(), rejects);
        QCOMPARE(d.events.size(), std::size_t(0));
    }

    void repliesInBothModes()
    {
        const QByteArray setup = Hmr2300Commands::setupLine(false, false, 0, 20);
        QCOMPARE(setup,
                 QByteArray("ASCII, POLLED, S/R ON, ZERO OFF, AVG OFF, R ON, ID=00, 20 sps\r"));
        const QByteArray replies = "OK\rASCII_ON\rBINARY_ON\rRe-Enter\rWE_OFF\r" + setup;
        const QStringList texts = {"OK",       "ASCII_ON", "BINARY_ON",
                                   "Re-Enter", "WE_OFF",   QString::fromLatin1(setup.chopped(1))};
        const QByteArray reading = "  4,630  -   548  - 4,937  \r";
        const Decoded a = decode(Protocol::Hmr2300Ascii, reading + replies + reading);
        QCOMPARE(a.samples.size(), std::size_t(2));
        QCOMPARE(a.rejects.total(), 0);
        QStringList got;
        for (const auto& e : a.events) {
            QCOMPARE(e.kind, DeviceEvent::Kind::Response);
            got << e.text;
        }
        QCOMPARE(got, texts);

        // Binary: frames, the replies of a switch back to ASCII, then ASCII readings.
        QByteArray b;
        for (int i = 0; i < 10; ++i)
            b += frame(100 * i, 13, 0x0D0D);
        const Decoded d = decode(Protocol::Hmr2300Binary, b + replies);
        QCOMPARE(d.samples.size(), std::size_t(10));
        got.clear();
        for (const auto& e : d.events)
            got << e.text;
        QCOMPARE(got, texts);
        QCOMPARE(d.rejects.total(), 0);
    }

    void binaryTable_data()
    {
        QTest::addColumn<int>("counts");
        QTest::addColumn<QByteArray>("bytes");
        QTest::newRow("+2.0 G") << 30000 << QByteArray::fromHex("7530");
        QTest::newRow("+1.5 G") << 22500 << QByteArray::fromHex("57E4");
        QTest::newRow("+1.0 G") << 15000 << QByteArray::fromHex("3A98");
        QTest::newRow("+0.5 G") << 7500 << QByteArray::fromHex("1D4C");
        QTest::newRow("0") << 0 << QByteArray::fromHex("0000");
        QTest::newRow("-0.5 G") << -7500 << QByteArray::fromHex("E2B4");
        QTest::newRow("-1.0 G (datasheet typo C3 74)") << -15000 << QByteArray::fromHex("C568");
        QTest::newRow("-1.5 G") << -22500 << QByteArray::fromHex("A81C");
        QTest::newRow("-2.0 G") << -30000 << QByteArray::fromHex("8AD0");
    }

    void binaryTable()
    {
        QFETCH(int, counts);
        QFETCH(QByteArray, bytes);
        const QByteArray f = frame(counts, 0, -counts);
        QCOMPARE(f, bytes + QByteArray::fromHex("0000") + frame(-counts, 0, 0).left(2) + '\r');
        const Decoded d = decode(Protocol::Hmr2300Binary, "OK\r" + f);
        QCOMPARE(d.samples.size(), std::size_t(1));
        QCOMPARE(d.samples[0].raw, Eigen::Vector3d(counts, 0, -counts));
        QCOMPARE(d.samples[0].nt.x(), counts / 150.0 * 1000.0);
        // The datasheet's "C3 74" for -1.0 G is -15500 counts: a typo.
        const QByteArray typo = QByteArray::fromHex("C37400000000") + '\r';
        QCOMPARE(decode(Protocol::Hmr2300Binary, "OK\r" + typo).samples.at(0).raw.x(), -15500.0);
    }

    void binaryLocksOnTheTruePhase()
    {
        const auto readings = awkwardReadings(120, 1);
        QByteArray stream;
        for (const auto& r : readings)
            stream += encodeSample(Protocol::Hmr2300Binary, r);
        // Started anywhere in a frame, it finds the real frame starts, not x's 0x0D high byte.
        for (int start = 0; start < 7; ++start) {
            const Decoded d = decode(Protocol::Hmr2300Binary, QByteArrayView(stream).sliced(start));
            const std::size_t first = start == 0 ? 0 : 1;
            QCOMPARE(d.samples.size(), readings.size() - first);
            for (std::size_t i = 0; i < d.samples.size(); ++i)
                QCOMPARE(d.samples[i].raw, readings[first + i]);
            QCOMPARE(d.rejects.bytes, start == 0 ? 0 : 7 - start);
        }
    }

    void garbageBurstsBetweenFrames()
    {
        const auto readings = awkwardReadings(200, 2);
        QByteArray stream;
        qsizetype noiseBytes = 0;
        int bursts = 0;
        for (std::size_t i = 0; i < readings.size(); ++i) {
            stream += encodeSample(Protocol::Hmr2300Binary, readings[i]);
            if (i % 25 == 24 && i + 1 < readings.size()) {
                const QByteArray junk = noise(int(10 + i % 31), unsigned(i), false);
                stream += junk;
                noiseBytes += junk.size();
                ++bursts;
            }
        }
        const Decoded d = decode(Protocol::Hmr2300Binary, stream);
        QCOMPARE(d.samples.size(), readings.size());
        for (std::size_t i = 0; i < readings.size(); ++i)
            QCOMPARE(d.samples[i].raw, readings[i]);
        QCOMPARE(d.rejects.byReason.at("bad frame"), bursts);
        QCOMPARE(d.rejects.bytes, noiseBytes);
    }

    void fakePhaseIsLeftSoon()
    {
        // Six bytes of noise put the next frame's 0x0D high byte where the frame end is
        // expected: a locked decoder takes the noise as a frame and the phase looks fine.
        const auto readings = awkwardReadings(100, 5);
        QByteArray stream;
        for (std::size_t i = 0; i < readings.size(); ++i) {
            stream += encodeSample(Protocol::Hmr2300Binary, readings[i]);
            if (i == 49)
                stream += QByteArray::fromHex("1f5b03a546e9");
        }
        const Decoded d = decode(Protocol::Hmr2300Binary, stream);
        QCOMPARE(d.rejects.byReason.at("bad frame"), 1);
        std::size_t wrong = 0;
        for (std::size_t i = 0; i < 50; ++i)
            QCOMPARE(d.samples[i].raw, readings[i]);
        for (std::size_t i = 50; i < d.samples.size(); ++i)
            wrong += d.samples[i].raw != readings[readings.size() - (d.samples.size() - i)];
        QVERIFY2(wrong <= 10, qPrintable(QString::number(wrong))); // about 8 frames of evidence
        for (std::size_t k = 1; k <= 40; ++k)
            QCOMPARE(d.samples[d.samples.size() - k].raw, readings[readings.size() - k]);
    }

    void pollAfterReplyDecodesAtOnce()
    {
        const QByteArray f = frame(1, 2, 3);
        const Decoded d = decode(Protocol::Hmr2300Binary, "BINARY_ON\r" + f);
        QCOMPARE(d.events.size(), std::size_t(1));
        QCOMPARE(d.samples.size(), std::size_t(1));
        QByteArray frames;
        for (int i = 0; i < 8; ++i)
            frames += frame(i, 2 * i, 3 * i);
        const Decoded ok = decode(Protocol::Hmr2300Binary, frames + "OK\r");
        QCOMPARE(ok.samples.size(), std::size_t(8));
        QCOMPARE(ok.events.size(), std::size_t(1));
    }

    void everyCutGivesTheSameResult_data()
    {
        QTest::addColumn<int>("protocol");
        QTest::newRow("ascii") << int(Protocol::Hmr2300Ascii);
        QTest::newRow("binary") << int(Protocol::Hmr2300Binary);
    }

    void everyCutGivesTheSameResult()
    {
        QFETCH(int, protocol);
        const auto p = static_cast<Protocol>(protocol);
        QByteArray s = p == Protocol::Hmr2300Ascii ? "4,937  \r" : "\x0d\x00";
        int i = 0;
        for (const auto& r : awkwardReadings(40, 3)) {
            s += encodeSample(p, r);
            if (++i % 9 == 0)
                s += noise(20, unsigned(i), true) + "\r";
            if (i % 13 == 0)
                s += "OK\r";
        }
        // Enough clean frames at the end for a relock to be decided.
        for (int k = 0; k < 6; ++k)
            s += encodeSample(p, {double(k), 1000.0 + k, -1000.0 - k});
        const Decoded whole = decode(p, s);
        QVERIFY(whole.samples.size() >= 30);
        QVERIFY(whole.rejects.total() >= 3);
        QCOMPARE(whole.events.size(), std::size_t(3));
        for (qsizetype cut = 0; cut <= s.size(); ++cut)
            QVERIFY2(same(decode(p, s, {cut}), whole), qPrintable(QString::number(cut)));
        std::vector<qsizetype> everyByte;
        for (qsizetype k = 1; k < s.size(); ++k)
            everyByte.push_back(k);
        QVERIFY(same(decode(p, s, everyByte), whole));
    }

    void survivesRandomBytesAndHugeLines_data() { everyCutGivesTheSameResult_data(); }

    void survivesRandomBytesAndHugeLines()
    {
        QFETCH(int, protocol);
        const auto p = static_cast<Protocol>(protocol);
        QByteArray good;
        const auto readings = awkwardReadings(50, 4);
        for (const auto& r : readings)
            good += encodeSample(p, r);
        const Decoded d = decode(p, noise(1 << 16, 99, true) + "\r" + good, {777, 30000});
        QVERIFY(d.rejects.total() > 0);
        QVERIFY(d.samples.size() >= readings.size());
        for (std::size_t k = 1; k <= readings.size(); ++k)
            QCOMPARE(d.samples[d.samples.size() - k].raw, readings[readings.size() - k]);
        if (p == Protocol::Hmr2300Ascii) {
            const Decoded h = decode(p, QByteArray(3 << 20, '5') + "\r" + good, {1 << 20, 2 << 20});
            QCOMPARE(h.rejects.summary(), QStringLiteral("1 rejected: 1 line too long"));
            QCOMPARE(h.samples.size(), readings.size());
        }
    }

    void hostCommands()
    {
        QCOMPARE(Hmr2300Commands::writeEnable(0), QByteArray("*00WE\r"));
        QCOMPARE(Hmr2300Commands::ascii(5), QByteArray("*05A\r"));
        QCOMPARE(Hmr2300Commands::binary(99), QByteArray("*99B\r"));
        QCOMPARE(Hmr2300Commands::continuous(42), QByteArray("*42C\r"));
        QCOMPARE(Hmr2300Commands::stop(), QByteArray("\x1b"));
        QCOMPARE(Hmr2300Commands::rate(0, 154), QByteArray("*00R=154\r"));
        QCOMPARE(Hmr2300Commands::rate(7, 10), QByteArray("*07R=10\r"));
        QCOMPARE(Hmr2300Commands::poll(0), QByteArray("*00P\r"));
        QCOMPARE(Hmr2300Commands::query(98), QByteArray("*98Q\r"));
        QVERIFY(Hmr2300Commands::rate(0, 15).isEmpty());
        QVERIFY(Hmr2300Commands::rate(0, 0).isEmpty());
        QVERIFY(Hmr2300Commands::poll(100).isEmpty());
        QVERIFY(Hmr2300Commands::writeEnable(-1).isEmpty());
    }

    void deviceParsesCommands()
    {
        const QByteArray host = "*00WE\r*00R=50\r*00R=50\r*00WE\r*00B\r*00A\r*01WE\r*99P\r\x1b"
                                "*00XYZ\r*00R=55\r*0123456789012345678\r\r\n*00q\r*00c\n\r"
                                "*00WE\r*01A\r*00A\r";
        // kind, id as sent, accepted (+/-), reply
        const QStringList want = {
            "WE 0 + OK",      "R50 0 + OK",      "R50 0 - WE_OFF", "WE 0 + OK", "B 0 + BINARY_ON",
            "A 0 - WE_OFF",   "WE 1 - ",         "P 99 + ",        "ESC -1 + ", "? 0 - Re-Enter",
            "? 0 - Re-Enter", "? -1 - Re-Enter", "Q 0 + ",         "C 0 + ",    "WE 0 + OK",
            "A 1 - ",         "A 0 + ASCII_ON"};
        const auto describe = [](const Hmr2300Commands::Command& c) {
            static const char* kinds[] = {"WE", "A", "B", "C", "ESC", "R", "P", "Q", "?"};
            QString k = QString::fromLatin1(kinds[int(c.kind)]);
            if (c.kind == Kind::Rate)
                k += QString::number(c.rate);
            return QStringLiteral("%1 %2 %3 %4")
                .arg(k)
                .arg(c.deviceId)
                .arg(c.accepted ? '+' : '-')
                .arg(QString::fromLatin1(c.reply.chopped(c.reply.isEmpty() ? 0 : 1)));
        };
        for (qsizetype cut = 0; cut <= host.size(); ++cut) {
            Hmr2300Commands device(0);
            std::vector<Hmr2300Commands::Command> got;
            device.feed(QByteArrayView(host).first(cut), got);
            device.feed(QByteArrayView(host).sliced(cut), got);
            QStringList seen;
            for (const auto& c : got)
                seen << describe(c);
            QCOMPARE(seen, want);
            QVERIFY(got[6].addressed == false && got[7].addressed);
        }
    }

    void hostAndDeviceAgree()
    {
        Hmr2300Commands device(7);
        std::vector<Hmr2300Commands::Command> got;
        for (const int r : Hmr2300Commands::allowedRates) {
            device.feed(Hmr2300Commands::writeEnable(7) + Hmr2300Commands::rate(7, r), got);
            QCOMPARE(got.back().kind, Kind::Rate);
            QCOMPARE(got.back().rate, r);
            QVERIFY(got.back().accepted);
        }
        // The replies are what the decoder reads as replies, in either mode.
        QByteArray replies;
        for (const auto& c : got)
            replies += c.reply;
        QCOMPARE(decode(Protocol::Hmr2300Binary, replies).events.size(), got.size());
        QCOMPARE(decode(Protocol::Hmr2300Ascii, replies).events.size(), got.size());
    }
};

QTEST_GUILESS_MAIN(TestHmr2300)
#include "tst_hmr2300.moc"
