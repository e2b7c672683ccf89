#include "TestSupport.h"
#include "io/CsvTable.h"
#include "io/RecordingCsv.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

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
        QTest::newRow("binary") << QString::fromLatin1("\x01\x02\xff,\x7f\n\x03\n") << "line 2";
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

    void writtenNumbersReadBackExactly()
    {
        // Each number written as the shortest text that reads back to the same double.
        Recording r;
        std::mt19937_64 rng(11);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int i = 0; i < 2000; ++i) {
            r.time.push_back(i * 0.013);
            r.output.emplace_back(60000.0 * u(rng), 1e-7 * u(rng), std::ldexp(u(rng), 40));
            r.reference.emplace_back(u(rng), 3.0 * u(rng), 1e300 * u(rng));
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
