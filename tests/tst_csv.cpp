#include "TestSupport.h"
#include "io/CsvTable.h"
#include "io/RecordingCsv.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <random>

using namespace magbench;

class TestCsv : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

    QString write(const QString& name, const QByteArray& text)
    {
        return testsupport::writeFile(m_dir.filePath(name), text);
    }

private Q_SLOTS:
    void headerAndSeparators_data()
    {
        QTest::addColumn<QString>("text");
        QTest::newRow("comma") << "t,x,y,z\n0,1,2,3\n1,4,5,6\n";
        QTest::newRow("semicolon crlf") << "T;X;Y;Z\r\n0;1;2;3\r\n1;4;5;6\r\n";
        QTest::newRow("tab") << "t\tx\ty\tz\n0\t1\t2\t3\n1\t4\t5\t6\n";
        QTest::newRow("spaces, comment") << "# made by hand\nt x y z\n0  1 2 3\n\n1 4 5 6\n";
    }

    void headerAndSeparators()
    {
        QFETCH(QString, text);
        QString error;
        const auto t = csv::parse(text, "test", &error);
        QVERIFY2(t, qPrintable(error));
        QCOMPARE(t->header, QStringList({"t", "x", "y", "z"}));
        QCOMPARE(static_cast<int>(t->rowCount()), 2);
        QCOMPARE(t->at(1, 3), 6.0);
        QCOMPARE(t->column("Y"), 2);
    }

    void badContentNamesTheLine_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("message");
        QTest::newRow("word") << "x,y,z\n1,2,3\n1,abc,3\n"
                              << "line 3, column 2: \"abc\"";
        QTest::newRow("nan") << "x,y,z\n1,2,3\n1,2,nan\n"
                             << "line 3, column 3: nan is not a usable";
        QTest::newRow("inf") << "1,2,3\n1,2,inf\n"
                             << "line 2, column 3";
        QTest::newRow("ragged") << "x,y,z\n1,2,3\n1,2\n"
                                << "line 3: 2 values where 3";
        QTest::newRow("empty") << "x,y,z\n"
                               << "no data rows";
        QTest::newRow("binary") << QString::fromLatin1("\x01\x02\xff,\x7f\n\x03\n")
                                << "line 1: not text (the byte \\x01 at column 1)";
        // A control byte is shown, never sent to the terminal as it is.
        QTest::newRow("escape") << QString::fromLatin1("x,y,z\n1,\x1b[2J,3\n")
                                << "column 2: \"\\x1b[2J\" is not a number";
        QTest::newRow("empty field") << "x,y,z\n1,,3\n"
                                     << "line 2, column 2: \"\" is not a number";
        QTest::newRow("overflow") << "x,y,z\n1,1e400,3\n"
                                  << "column 2: 1e400 is not a usable";
        QTest::newRow("half a number") << "x,y,z\n1,2e,3\n"
                                       << "\"2e\" is not a number";
    }

    void badContentNamesTheLine()
    {
        QFETCH(QString, text);
        QFETCH(QString, message);
        QString error;
        QVERIFY(!csv::parse(text, "test", &error));
        QVERIFY2(error.contains(message), qPrintable(error));
    }

    void numbersReadAsStrtodReadsThem()
    {
        QString error;
        const auto t = csv::parse(QString("+5 -2.5e3 .25\n1e-3 0 -0\n"), "test", &error);
        QVERIFY2(t, qPrintable(error));
        QCOMPARE(t->at(0, 0), 5.0);
        QCOMPARE(t->at(0, 1), -2500.0);
        QCOMPARE(t->at(0, 2), 0.25);
        QCOMPARE(t->at(1, 0), 1e-3);
    }

    void aLongFileReadsTheSameInHalves()
    {
        // Past a megabyte the file is parsed in two halves at once: the same table, and an error
        // in the second half names its own line.
        QByteArray text = "# a comment\nt,x,y,z\n";
        int lines = 2;
        std::vector<double> expect;
        for (int i = 0; lines < 60000; ++i, ++lines) {
            const double v[4] = {0.01 * i, 1e4 + i, -2e4 + 0.5 * i, 3.25e4 - i};
            for (int c = 0; c < 4; ++c) {
                csv::appendNumber(text, v[c]);
                text += c < 3 ? ',' : '\n';
                expect.push_back(v[c]);
            }
        }
        QVERIFY(text.size() > (1 << 20));
        QString error;
        const auto t = csv::parse(QByteArrayView(text), "big", &error);
        QVERIFY2(t, qPrintable(error));
        QCOMPARE(t->header, QStringList({"t", "x", "y", "z"}));
        QCOMPARE(t->values, expect);
        QCOMPARE(t->lineOfRow.back(), lines);
        QByteArray broken = text;
        broken.append("1,2,three,4\n");
        QVERIFY(!csv::parse(QByteArrayView(broken), "big", &error));
        QVERIFY2(error.contains(QString("line %1, column 3").arg(lines + 1)), qPrintable(error));
        QByteArray ragged = text;
        ragged.insert(ragged.indexOf('\n', ragged.size() / 2) + 1, "1,2\n"); // the cut's line
        QVERIFY(!csv::parse(QByteArrayView(ragged), "big", &error));
        QVERIFY2(error.contains("2 values where 4 columns are expected"), qPrintable(error));
    }

    void encodingsAndLineEndsReadTheSame_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        const QByteArray plain = "t,x,y,z\n0,1,2,3\n1,4,5,6\n";
        auto utf16 = [](const QByteArray& utf8, bool bigEndian, bool mark) {
            QByteArray out;
            if (mark)
                out += bigEndian ? QByteArray("\xfe\xff", 2) : QByteArray("\xff\xfe", 2);
            for (const QChar c : QString::fromUtf8(utf8)) {
                const char hi = static_cast<char>(c.unicode() >> 8);
                const char lo = static_cast<char>(c.unicode() & 0xff);
                out += bigEndian ? hi : lo;
                out += bigEndian ? lo : hi;
            }
            return out;
        };
        QTest::newRow("lf") << plain;
        QTest::newRow("cr only") << QByteArray("t,x,y,z\r0,1,2,3\r1,4,5,6\r");
        QTest::newRow("cr lf") << QByteArray("t,x,y,z\r\n0,1,2,3\r\n1,4,5,6\r\n");
        QTest::newRow("utf-8 mark") << QByteArray("\xef\xbb\xbf") + plain;
        QTest::newRow("utf-16 le mark") << utf16(plain, false, true);
        QTest::newRow("utf-16 be mark") << utf16(plain, true, true);
        QTest::newRow("utf-16 le bare") << utf16(plain, false, false);
        QTest::newRow("quoted") << QByteArray("\"t\",\"x\",\"y\",\"z\"\n\"0\",\"1\",\"2\",\"3\"\n"
                                              "1,4,5,6\n");
    }

    void encodingsAndLineEndsReadTheSame()
    {
        // Each read as the plain file is, fed whole, byte by byte and cut at every point.
        QFETCH(QByteArray, bytes);
        QString error;
        const auto t = csv::parse(QByteArrayView(bytes), "test", &error);
        QVERIFY2(t, qPrintable(error));
        QCOMPARE(t->header, QStringList({"t", "x", "y", "z"}));
        QCOMPARE(t->values, std::vector<double>({0, 1, 2, 3, 1, 4, 5, 6}));
        QCOMPARE(t->lineOfRow, std::vector<int>({2, 3}));
        for (qsizetype step : {qsizetype(1), qsizetype(2), qsizetype(3), qsizetype(7)}) {
            csv::Reader reader("test");
            for (qsizetype i = 0; i < bytes.size(); i += step)
                reader.feed(QByteArrayView(bytes).sliced(i, std::min(step, bytes.size() - i)));
            const auto cut = reader.finish(&error);
            QVERIFY2(cut, qPrintable(error));
            QCOMPARE(cut->values, t->values);
            QCOMPARE(cut->lineOfRow, t->lineOfRow);
        }
    }

    void aSurrogatePairCutBetweenPiecesIsOneCharacter()
    {
        // UTF-16 with a character beyond the BMP in the header (a fuzzer's finding: fed byte by
        // byte, each half of the pair became a '?').
        const QString header = QString::fromUtf8("t,x\xf0\x9f\xa7\xb2,y,z"); // notr
        QByteArray bytes("\xff\xfe", 2);
        const QString text = header + QStringLiteral("\n0,1,2,3\n");
        bytes.append(reinterpret_cast<const char*>(text.utf16()), text.size() * 2);
        QString error;
        const auto whole = csv::parse(QByteArrayView(bytes), "test", &error);
        QVERIFY2(whole, qPrintable(error));
        QCOMPARE(whole->header, header.split(','));
        csv::Reader reader("test");
        for (qsizetype i = 0; i < bytes.size(); ++i)
            QVERIFY(reader.feed(QByteArrayView(bytes).sliced(i, 1)));
        const auto fed = reader.finish(&error);
        QVERIFY2(fed, qPrintable(error));
        QCOMPARE(fed->header, whole->header);
        QCOMPARE(fed->values, whole->values);
    }

    void notTextIsSaidAtOnce()
    {
        QString error;
        // A file of zeros (a disk image, a sparse file): the first chunk says it, the rest is
        // never read.
        const QString zeros = m_dir.filePath("zeros.csv");
        {
            QFile f(zeros);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QVERIFY(f.resize(qint64(256) << 20)); // sparse: no disk used
        }
        QVERIFY(!csv::read(zeros, &error));
        QVERIFY2(error.contains("line 1: a NUL byte: this is not a text file"), qPrintable(error));
        // The lines before a NUL are read first, and their errors come first.
        QVERIFY(!csv::parse(QByteArrayView("x,y,z\n1,2,3\n4,5,6\n7,8\0,9\n", 24), "t", &error));
        QVERIFY2(error.contains("line 4: a NUL byte"), qPrintable(error));
        // A line without an end in sight.
        QByteArray endless(3 << 20, '7');
        endless.prepend("x,y,z\n");
        QVERIFY(!csv::parse(QByteArrayView(endless), "t", &error));
        QVERIFY2(error.contains("line 2: longer than 1 MiB without a line end"), qPrintable(error));
        // A folder is a folder, not "no such file".
        QVERIFY(!csv::read(m_dir.path(), &error));
        QVERIFY2(error.contains("is a folder, not a recording"), qPrintable(error));
        // A header and nothing else.
        QVERIFY(!csv::parse(QString("x,y,z\n# only a comment\n"), "t", &error));
        QVERIFY2(error.contains("no data rows (only the header x,y,z)"), qPrintable(error));
    }

    void aRecordingsAxesByTheOneRule_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<double>("x");
        QTest::newRow("x,y,z") << QByteArray("t,x,y,z\n0,1,2,3\n") << 1.0;
        QTest::newRow("mx before x") << QByteArray("x,y,z,mx,my,mz\n9,9,9,1,2,3\n") << 1.0;
        QTest::newRow("imu") << QByteArray("time,ax,ay,az,gx,gy,gz,Mag_X,Mag_Y,Mag_Z\n"
                                           "0,9,9,9,9,9,9,1,2,3\n")
                             << 1.0;
        QTest::newRow("units, quoted")
            << QByteArray("\"B1x_nT\";\"B1y_nT\";\"B1z_nT\"\n1;2;3\n") << 1.0;
    }

    void aRecordingsAxesByTheOneRule()
    {
        QFETCH(QByteArray, text);
        QFETCH(double, x);
        QString error;
        const auto r =
            recordingcsv::read(write("axes.csv", text), recordingcsv::Reference::Optional, &error);
        QVERIFY2(r, qPrintable(error));
        QCOMPARE(r->output[0], Eigen::Vector3d(x, 2, 3));
        QCOMPARE(r->line, std::vector<int>({2}));
    }

    void valuesNoMagnetometerGivesAreNamed()
    {
        QString error;
        QByteArray text = "t,x,y,z\n";
        for (int i = 0; i < 50; ++i)
            text += QByteArray::number(i) + ",20000,-3000,41000\n";
        text += "50,20000,1e300,41000\n";
        QVERIFY(!recordingcsv::read(write("huge.csv", text), recordingcsv::Reference::Optional,
                                    &error));
        QVERIFY2(error.contains("line 52, column 3: 1e+300 is outside any magnetometer's range"),
                 qPrintable(error));
        // The time column is no field: a large time is a time.
        QVERIFY2(recordingcsv::read(write("late.csv", "t,x,y,z\n1e12,1,2,3\n"),
                                    recordingcsv::Reference::Optional, &error),
                 qPrintable(error));
        // A column named for the fit is read in the same pass, or named as missing.
        std::vector<double> field;
        const auto r = recordingcsv::read(write("f.csv", "x,y,z,f\n1,2,3,50000\n4,5,6,50001\n"),
                                          recordingcsv::Reference::Optional, &error, "F", &field);
        QVERIFY2(r, qPrintable(error));
        QCOMPARE(field, std::vector<double>({50000, 50001}));
        QVERIFY(!recordingcsv::read(write("g.csv", "x,y,z\n1,2,3\n"),
                                    recordingcsv::Reference::Optional, &error, "f", &field));
        QVERIFY2(error.contains("has no column \"f\" (columns: x, y, z)"), qPrintable(error));
        QVERIFY(!recordingcsv::read(write("h.csv", "a,b,c\n1,2,3\n"),
                                    recordingcsv::Reference::Optional, &error));
        QVERIFY2(error.contains("names taken: x,y,z, mx,my,mz"), qPrintable(error));
    }

    void writtenNumbersReadBackExactly()
    {
        // Each number written as the shortest text that reads back to the same double.
        Recording r;
        std::mt19937_64 rng(11);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int i = 0; i < 2000; ++i) {
            r.time.push_back(i * 0.013);
            r.output.emplace_back(60000.0 * u(rng), 1e-7 * u(rng), std::ldexp(u(rng), 33));
            r.reference.emplace_back(u(rng), 3.0 * u(rng), 1e10 * u(rng)); // the largest allowed
        }
        QString error;
        const QString path = m_dir.filePath("exact.csv");
        QVERIFY(recordingcsv::write(path, r, &error));
        const auto back = recordingcsv::read(path, recordingcsv::Reference::Required, &error);
        QVERIFY2(back, qPrintable(error));
        QVERIFY(back->output == r.output);
        QVERIFY(back->reference == r.reference);
        QVERIFY(back->time == r.time);
    }

    void recordingRoundTrip()
    {
        Recording r;
        for (int i = 0; i < 5; ++i) {
            r.time.push_back(0.1 * i);
            r.output.emplace_back(50000.123456789 + i, -1.5, 3e-4);
            r.reference.emplace_back(1, 2, 3.25 * i);
        }
        QString error;
        const QString path = m_dir.filePath("rec.csv");
        QVERIFY(recordingcsv::write(path, r, &error));
        const auto back = recordingcsv::read(path, recordingcsv::Reference::Required, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->output, r.output);
        QCOMPARE(back->reference, r.reference);
        QCOMPARE(back->time[3], 0.3);
    }

    void recordingColumns()
    {
        QString error;
        const QString bare = write("bare.csv", "1 2 3\n4 5 6\n");
        auto r = recordingcsv::read(bare, recordingcsv::Reference::Optional, &error);
        QVERIFY(r && r->size() == 2 && !r->hasReference());
        QVERIFY(!recordingcsv::read(bare, recordingcsv::Reference::Required, &error));
        QVERIFY(error.contains("ref_x"));

        const QString wrong = write("wrong.csv", "a,b,c\n1,2,3\n");
        QVERIFY(!recordingcsv::read(wrong, recordingcsv::Reference::Optional, &error));
        QVERIFY(error.contains("no x, y, z columns"));

        const QString two = write("two.csv", "1,2\n3,4\n");
        QVERIFY(!recordingcsv::read(two, recordingcsv::Reference::Optional, &error));

        QVERIFY(!recordingcsv::read(m_dir.filePath("none.csv"), recordingcsv::Reference::Optional,
                                    &error));
        QVERIFY(error.contains("no such file"));
        QVERIFY(!recordingcsv::write(m_dir.filePath("no/such/dir/x.csv"), Recording{}, &error));
    }
};

QTEST_GUILESS_MAIN(TestCsv)
#include "tst_csv.moc"
