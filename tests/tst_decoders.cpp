#include "device/LineSplitter.h"
#include "device/MotionCalDecoder.h"
#include "device/Protocol.h"
#include "device/TextDecoder.h"

#include "DecoderTestSupport.h"

#include <QTest>

#include <random>

using namespace magbench;

namespace {

using namespace decodertest;

Decoded decode(Protocol p, const QByteArray& bytes, const std::vector<qsizetype>& cuts = {},
               const TextFormat& format = {})
{
    const auto decoder = makeDecoder(p, format);
    return feedInPieces(*decoder, bytes, cuts);
}

/// The only reason counted, or "" when nothing was rejected.
QString onlyReason(const RejectCounts& r)
{
    if (r.byReason.empty())
        return {};
    if (r.byReason.size() > 1 || r.total() != 1)
        return r.summary();
    return r.byReason.begin()->first;
}

} // namespace

class TestDecoders : public QObject
{
    Q_OBJECT

    /// A stream with good lines, every kind of bad one, noise and events, for cutting.
    static QByteArray messyStream(Protocol p)
    {
        QByteArray s;
        if (p == Protocol::Csv) {
            s = "partial,line\nt,mx,my,mz\r\n0.1,12.5,-3.25,40\r\n0.2,1e3,2E-1,+3\n"
                "0.3,nan,1,2\r\n0.4,1,2\n" +
                randomBytes(40, 7) +
                "\n0.5,1,1e999,2\n"
                "Calibrating...\r0.6, 7 ,\t8 ,9\r\n0.8,1,2,3\n0.9,4,5,6\n# comment\n0.7,4,5,6";
        } else {
            const char* good = p == Protocol::Uni
                                   ? "Uni:0.00,0.00,9.80,0.0000,0.0000,0.0000,12.34,-5.67,40.10\r\n"
                                   : "Raw:0,0,8192,0,0,0,123,-456,789\r\n";
            s = QByteArray("w:1,2,3\r\n") + good + "Raw:0,0,8192,0,0,0,1,2,32768\r\n" + good +
                "Raw: 1,2,3,4,5,6,7,8,9\n" + "Uni:1,2,3,4,5,6,7,8,nan\n" + good +
                randomBytes(40, 3) + good + "Wrote calibration\n" +
                "Cal1:0.000,0.000,0.000,0.000,0.000,0.000,10.000,-20.000,30.000,45.000\r\n" +
                "Cal2:1.0000,0.0200,-0.0100,0.0200,0.9800,0.0050,-0.0100,0.0050,1.0300\r\n" +
                "Raw:1,2,3,4,5,6,7,8\r" + good + "Uni:1,2,3\n" + good;
        }
        return s;
    }

private Q_SLOTS:
    void lineEnds_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QStringList>("lines");
        QTest::newRow("cr lf crlf") << QByteArray("a\rb\nc\r\nd") << QStringList{"a", "b", "c"};
        QTest::newRow("crlf is one end") << QByteArray("\r\n\r\n") << QStringList{"", ""};
        QTest::newRow("lf cr is two") << QByteArray("x\n\ry\r") << QStringList{"x", "", "y"};
        QTest::newRow("cr cr") << QByteArray("x\r\r") << QStringList{"x", ""};
    }

    void lineEnds()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QStringList, lines);
        for (qsizetype cut = 0; cut <= bytes.size(); ++cut) {
            LineSplitter s;
            QStringList got;
            QByteArrayView line;
            for (const QByteArrayView part :
                 {QByteArrayView(bytes).first(cut), QByteArrayView(bytes).sliced(cut)}) {
                s.setInput(part);
                while (s.next(line) == LineSplitter::Result::Line)
                    got << QString::fromLatin1(line);
            }
            QCOMPARE(got, lines);
        }
    }

    void tooLongLineIsSkippedOnce()
    {
        const QByteArray bytes = "0123456789abcdefX\nok\n0123456789abcdef\n";
        for (qsizetype step : {qsizetype(1), qsizetype(5), bytes.size()}) {
            LineSplitter s(16);
            int tooLong = 0;
            qsizetype skipped = 0;
            QStringList got;
            for (qsizetype at = 0; at < bytes.size(); at += step) {
                s.setInput(QByteArrayView(bytes).sliced(at, std::min(step, bytes.size() - at)));
                QByteArrayView line;
                for (auto r = s.next(line); r != LineSplitter::Result::End; r = s.next(line)) {
                    if (r == LineSplitter::Result::TooLong)
                        ++tooLong;
                    else
                        got << QString::fromLatin1(line);
                }
                skipped += s.takeSkippedBytes();
                QVERIFY(s.pendingBytes() <= 16);
            }
            QCOMPARE(tooLong, 1);
            QCOMPARE(skipped, 17);
            QCOMPARE(got, QStringList({"ok", "0123456789abcdef"}));
        }
    }

    void printable()
    {
        QVERIFY(LineSplitter::isPrintable("Wrote calibration\t1.0"));
        QVERIFY(LineSplitter::isPrintable("B = 48.2 \xc2\xb5T")); // UTF-8 µ
        QVERIFY(!LineSplitter::isPrintable("ab\x01"));
        QVERIFY(!LineSplitter::isPrintable("\xb5T")); // a lone continuation byte
        QVERIFY(!LineSplitter::isPrintable("x\xc2")); // cut short
        QVERIFY(!LineSplitter::isPrintable("del\x7f"));
    }

    void rawLines_data()
    {
        QTest::addColumn<QByteArray>("line");
        QTest::addColumn<int>("mz"); // -1: no sample
        QTest::addColumn<QString>("reason");
        const QByteArray head = "Raw:0,0,8192,0,0,0,";
        QTest::newRow("crlf") << head + "123,-456,789\r\n" << 789 << "";
        QTest::newRow("lf only") << head + "123,-456,789\n" << 789 << "";
        QTest::newRow("cr only") << head + "123,-456,789\r" << 789 << "";
        QTest::newRow("int16 limits") << head + "-32768,32767,-32768\r\n" << -32768 << "";
        QTest::newRow("32768") << head + "0,0,32768\r\n" << -1 << "out of range";
        QTest::newRow("-32769") << head + "-32769,0,0\r\n" << -1 << "out of range";
        QTest::newRow("huge") << head + "0,0,99999999999999999999\r\n" << -1 << "out of range";
        QTest::newRow("space after colon")
            << QByteArray("Raw: 1,2,3,4,5,6,7,8,9\r\n") << -1 << "bad character";
        QTest::newRow("space inside") << head + "1, 2,3\r\n" << -1 << "bad character";
        QTest::newRow("decimal point") << head + "1.5,2,3\r\n" << -1 << "bad character";
        QTest::newRow("plus") << head + "+1,2,3\r\n" << -1 << "bad character";
        QTest::newRow("trailing space") << head + "1,2,3 \r\n" << -1 << "bad character";
        QTest::newRow("7 commas") << QByteArray("Raw:0,0,8192,0,0,0,1,2\r\n") << -1
                                  << "wrong value count";
        QTest::newRow("9 commas") << head + "1,2,3,4\r\n" << -1 << "wrong value count";
        QTest::newRow("empty field") << head + "1,,3\r\n" << -1 << "not a number";
        QTest::newRow("inner minus") << head + "1-2,2,3\r\n" << -1 << "not a number";
        QTest::newRow("double minus") << head + "--1,2,3\r\n" << -1 << "not a number";
        QTest::newRow("uni is not mine")
            << QByteArray("Uni:0.00,0.00,9.80,0.0000,0.0000,0.0000,1.00,2.00,3.00\r\n") << -1 << "";
        QTest::newRow("message") << QByteArray("Wrote calibration\r\n") << -1 << "";
        QTest::newRow("noise line") << QByteArray("\x01\x02\xfe\xff\r\n") << -1 << "not text";
        QTest::newRow("text before keyword") << "xx" + head + "1,2,3\r\n" << 3 << "";
        QTest::newRow("noise before keyword") << "\xfe\x01" + head + "1,2,3\r\n" << 3 << "not text";
    }

    void rawLines()
    {
        QFETCH(QByteArray, line);
        QFETCH(int, mz);
        QFETCH(QString, reason);
        const Decoded d = decode(Protocol::MotionCal, line);
        QCOMPARE(onlyReason(d.rejects), reason);
        QCOMPARE(d.samples.size(), std::size_t(mz == -1 ? 0 : 1));
        if (mz != -1) {
            QCOMPARE(d.samples[0].raw.z(), double(mz));
            QCOMPARE(d.samples[0].nt, d.samples[0].raw * 100.0);
        }
        if (!reason.isEmpty())
            QVERIFY(d.rejects.bytes > 0);
    }

    void uniLines_data()
    {
        QTest::addColumn<QByteArray>("line");
        QTest::addColumn<double>("mx"); // NaN: no sample
        QTest::addColumn<QString>("reason");
        const QByteArray head = "Uni:0.00,0.00,9.80,0.0000,0.0000,0.0000,";
        const double none = qQNaN();
        QTest::newRow("adafruit") << head + "12.34,-5.67,40.10\r\n" << 12.34 << "";
        QTest::newRow("lf only, spaces") << head + " 12.34 , -5.67,40.10\n" << 12.34 << "";
        QTest::newRow("exponent") << head + "1.5e1,0,0\r\n" << 15.0 << "";
        QTest::newRow("nan") << head + "nan,1,2\r\n" << none << "not finite";
        QTest::newRow("inf") << head + "1,-inf,2\r\n" << none << "not finite";
        QTest::newRow("overflow") << head + "1,2,1e999\r\n" << none << "out of range";
        QTest::newRow("arduino ovf") << head + "ovf,2,3\r\n" << none << "not a number";
        QTest::newRow("8 values") << head + "1,2\r\n" << none << "wrong value count";
        QTest::newRow("10 values") << head + "1,2,3,4\r\n" << none << "wrong value count";
        QTest::newRow("raw is not mine")
            << QByteArray("Raw:0,0,8192,0,0,0,1,2,3\r\n") << none << "";
    }

    void uniLines()
    {
        QFETCH(QByteArray, line);
        QFETCH(double, mx);
        QFETCH(QString, reason);
        const Decoded d = decode(Protocol::Uni, line);
        QCOMPARE(onlyReason(d.rejects), reason);
        QCOMPARE(d.samples.size(), std::size_t(qIsNaN(mx) ? 0 : 1));
        if (!qIsNaN(mx)) {
            QCOMPARE(d.samples[0].raw.x(), mx);
            QCOMPARE(d.samples[0].nt.x(), mx * 1000.0);
        }
    }

    void calLinesAreEvents()
    {
        const QByteArray text =
            "Cal1:0.000,0.000,0.000,0.000,0.000,0.000,10.000,-20.000,30.000,45.000\r\n"
            "Cal2:1.0000,0.0200,-0.0100,0.0200,0.9800,0.0050,-0.0100,0.0050,1.0300\r\n"
            "Cal1:1,2,3\r\nCal2:1,2,3,4,5,6,7,8,9,10\r\n";
        for (const Protocol p : {Protocol::MotionCal, Protocol::Uni}) {
            const Decoded d = decode(p, text);
            QCOMPARE(d.samples.size(), std::size_t(0));
            QCOMPARE(d.events.size(), std::size_t(2));
            QCOMPARE(d.events[0].kind, DeviceEvent::Kind::Cal1);
            QCOMPARE(d.events[0].values.size(), std::size_t(10));
            QCOMPARE(d.events[0].values[7], -20.0);
            QCOMPARE(d.events[0].text, QString::fromLatin1(text.left(text.indexOf('\r'))));
            QCOMPARE(d.events[1].kind, DeviceEvent::Kind::Cal2);
            QCOMPARE(d.events[1].values.size(), std::size_t(9));
            QCOMPARE(d.events[1].values[8], 1.03);
            QCOMPARE(d.rejects.byReason.at("wrong value count"), 2);
        }
    }

    void csvLines_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<int>("count");
        QTest::addColumn<double>("lastY");
        QTest::addColumn<QString>("rejects");
        QTest::newRow("comma") << QByteArray("1,2,3\n4,5,6\n") << 2 << 5.0 << "nothing rejected";
        QTest::newRow("spaces tabs crlf")
            << QByteArray("1 2\t3\r\n4   5 \t 6\r\n") << 2 << 5.0 << "nothing rejected";
        QTest::newRow("header picks columns")
            << QByteArray("t,mx,my,mz\n9,1,2,3\n9,4,5,6\n") << 2 << 5.0 << "nothing rejected";
        QTest::newRow("unit suffixes") << QByteArray("Timestamp_ms,B1x_nT,B1y_nT,B1z_nT,B2x_nT\n"
                                                     "1,10,20,30,99\n")
                                       << 1 << 20.0 << "nothing rejected";
        QTest::newRow("imu header") << QByteArray("ax ay az gx gy gz mx my mz\n"
                                                  "0 0 1 0 0 0 7 8 9\n")
                                    << 1 << 8.0 << "nothing rejected";
        QTest::newRow("plotter labels") << QByteArray("mx:12.34,my:-5.67,mz:40.10\r\n"
                                                      "mz:3,my:2,mx:1\r\n")
                                        << 2 << 2.0 << "nothing rejected";
        QTest::newRow("label space value")
            << QByteArray("temp: 21 mx: 1 my: 2 mz: 3\n") << 1 << 2.0 << "nothing rejected";
        QTest::newRow("first numeric fields")
            << QByteArray("Mag 1 2 3\n") << 1 << 2.0 << "nothing rejected";
        QTest::newRow("message kept out")
            << QByteArray("t,x,y,z\nCalibrating...\n0,1,2,3\n") << 1 << 2.0 << "nothing rejected";
        QTest::newRow("plus, exponent, underflow")
            << QByteArray("+1,2e-1,1e-400\n") << 1 << 0.2 << "nothing rejected";
        QTest::newRow("nan inf overflow")
            << QByteArray("1,2,3\nnan,2,3\n1,inf,3\n1,2,-1e999\n1,-infinity,2\n") << 1 << 2.0
            << "4 rejected: 3 not finite, 1 out of range";
        QTest::newRow("not a number") << QByteArray("1,2,3\n1,abc,3\n1,2.3.4,5\n1,0x10,2\n") << 1
                                      << 2.0 << "3 rejected: 3 not a number";
        QTest::newRow("too few") << QByteArray("1,2\n1,2,3\n4,5\n") << 1 << 2.0
                                 << "2 rejected: 2 wrong value count";
        QTest::newRow("noise") << QByteArray("1,2,3\n\x01\x02\x03\n") << 1 << 2.0
                               << "1 rejected: 1 not text";
    }

    void csvLines()
    {
        QFETCH(QByteArray, text);
        QFETCH(int, count);
        QFETCH(double, lastY);
        QFETCH(QString, rejects);
        const Decoded d = decode(Protocol::Csv, text);
        QCOMPARE(d.rejects.summary(), rejects);
        QCOMPARE(int(d.samples.size()), count);
        QCOMPARE(d.samples.back().raw.y(), lastY);
        QCOMPARE(d.samples.back().nt, d.samples.back().raw);
    }

    void csvColumnsAndScale()
    {
        TextFormat f;
        f.columns = std::array<int, 3>{3, 1, 2};
        f.ntPerUnit = 1000.0;
        const Decoded d = decode(Protocol::Csv, "t,x,y,z\n0,1.5,2.5,3.5\n0,1\n", {}, f);
        QCOMPARE(d.samples.size(), std::size_t(1));
        QCOMPARE(d.samples[0].raw, Eigen::Vector3d(3.5, 1.5, 2.5));
        QCOMPARE(d.samples[0].nt, Eigen::Vector3d(3500, 1500, 2500));
        QCOMPARE(d.rejects.summary(), QStringLiteral("1 rejected: 1 wrong value count"));
        // A scale that overflows a finite number is refused, not passed on as infinity.
        f.ntPerUnit = 1e300;
        QCOMPARE(onlyReason(decode(Protocol::Csv, "0,1e10,1,1\n", {}, f).rejects),
                 QStringLiteral("out of range"));
    }

    void everyCutGivesTheSameResult_data()
    {
        QTest::addColumn<int>("protocol");
        QTest::newRow("csv") << int(Protocol::Csv);
        QTest::newRow("motioncal") << int(Protocol::MotionCal);
        QTest::newRow("uni") << int(Protocol::Uni);
    }

    void everyCutGivesTheSameResult()
    {
        QFETCH(int, protocol);
        const auto p = static_cast<Protocol>(protocol);
        const QByteArray s = messyStream(p);
        const Decoded whole = decode(p, s);
        QVERIFY(whole.samples.size() >= 5);
        QVERIFY(whole.rejects.total() >= 3);
        for (qsizetype cut = 0; cut <= s.size(); ++cut)
            QVERIFY2(same(decode(p, s, {cut}), whole), qPrintable(QString::number(cut)));
        std::vector<qsizetype> everyByte;
        for (qsizetype i = 1; i < s.size(); ++i)
            everyByte.push_back(i);
        QVERIFY(same(decode(p, s, everyByte), whole));
    }

    void messyStreamCounts()
    {
        const Decoded raw = decode(Protocol::MotionCal, messyStream(Protocol::MotionCal));
        QCOMPARE(raw.samples.size(), std::size_t(6));
        QCOMPARE(raw.events.size(), std::size_t(2));
        QCOMPARE(raw.rejects.byReason.at("out of range"), 1);
        QCOMPARE(raw.rejects.byReason.at("bad character"), 1);
        QCOMPARE(raw.rejects.byReason.at("wrong value count"), 1);
        const Decoded uni = decode(Protocol::Uni, messyStream(Protocol::Uni));
        QCOMPARE(uni.samples.size(), std::size_t(6));
        QCOMPARE(uni.rejects.byReason.at("not finite"), 1);
        QCOMPARE(uni.rejects.byReason.at("wrong value count"), 1);
        const Decoded csv = decode(Protocol::Csv, messyStream(Protocol::Csv));
        QCOMPARE(csv.samples.size(), std::size_t(5));
        QCOMPARE(csv.samples[1].raw, Eigen::Vector3d(1000, 0.2, 3));
        QCOMPARE(csv.samples[2].raw, Eigen::Vector3d(7, 8, 9));
        QCOMPARE(csv.rejects.summary(), QStringLiteral("4 rejected: 1 not finite, 1 not text, "
                                                       "1 out of range, 1 wrong value count"));
    }

    void randomBytesThenGoodData_data()
    {
        QTest::addColumn<int>("protocol");
        QTest::newRow("csv") << int(Protocol::Csv);
        QTest::newRow("motioncal") << int(Protocol::MotionCal);
        QTest::newRow("uni") << int(Protocol::Uni);
    }

    void randomBytesThenGoodData()
    {
        QFETCH(int, protocol);
        const auto p = static_cast<Protocol>(protocol);
        QByteArray good;
        std::vector<Eigen::Vector3d> sent;
        for (int i = 0; i < 100; ++i) {
            sent.emplace_back(100 + i, -200 - i, 300 + 2 * i);
            good += encodeSample(p, sent.back());
        }
        const Decoded d = decode(p, randomBytes(1 << 16, 12345) + good, {1000, 40000});
        QVERIFY(d.rejects.total() > 0);
        QVERIFY(d.samples.size() >= 99);
        for (int i = 1; i <= 99; ++i)
            QCOMPARE(d.samples[d.samples.size() - i].raw, sent[sent.size() - i]);
    }

    void hugeLineIsCountedOnce_data() { randomBytesThenGoodData_data(); }

    void hugeLineIsCountedOnce()
    {
        QFETCH(int, protocol);
        const auto p = static_cast<Protocol>(protocol);
        const QByteArray huge(5 << 20, '7');
        const QByteArray good = encodeSample(p, {1, 2, 3});
        std::vector<qsizetype> cuts;
        for (qsizetype at = 65536; at < huge.size(); at += 65536)
            cuts.push_back(at);
        const Decoded d = decode(p, good + huge + "\n" + good, cuts);
        QCOMPARE(d.rejects.summary(), QStringLiteral("1 rejected: 1 line too long"));
        QCOMPARE(d.rejects.bytes, huge.size());
        QCOMPARE(d.samples.size(), std::size_t(2));
    }
};

QTEST_GUILESS_MAIN(TestDecoders)
#include "tst_decoders.moc"
