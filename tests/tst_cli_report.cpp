#include "TestSupport.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

/// magbench-cli report through its real executable: calibrate a real recording, then certify it.
class TestCliReport : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_profile;

    using Run = testsupport::Run;

    static Run cli(const QStringList& args, const QProcessEnvironment& env = {})
    {
        return testsupport::run(QStringLiteral(MAGBENCH_CLI), args, env);
    }

    static QByteArray readAll(const QString& path)
    {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }

    static int pdfPages(const QByteArray& pdf)
    {
        int n = 0;
        for (qsizetype at = pdf.indexOf("/Type /Page"); at >= 0;
             at = pdf.indexOf("/Type /Page", at + 1))
            n += pdf.mid(at + 11, 1) != "s";
        return n;
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_profile = m_dir.filePath("profile.json");
        const Run r =
            cli({"calibrate",
                 QStringLiteral(MAGBENCH_SOURCE_DIR
                                "/tests/data/sunsided_set2_full_sphere_hmc5883l_gauss.csv"),
                 "--sensor-id", "HMC-CLI-1", "--operator", "Bench Tester", "--out", m_profile});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(QFileInfo::exists(m_profile));
    }

    void reportWritesAPdfWithThePlots()
    {
        const QString pdf = m_dir.filePath("cert.pdf");
        const QString pngs = m_dir.filePath("pages");
        // No display: the command picks the offscreen platform itself.
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove("QT_QPA_PLATFORM");
        env.remove("DISPLAY");
        env.remove("WAYLAND_DISPLAY");
        const Run r =
            cli({"report", m_profile, "--pdf", pdf, "--png-dir", pngs, "--dpi", "60"}, env);
        QVERIFY2(r.code == 0 && !r.crashed, r.err.constData());
        // The profile's own recording was found: no note about it.
        QVERIFY2(!r.err.contains("plots omitted"), r.err.constData());
        QVERIFY(r.out.contains("Certificate written to"));
        const QByteArray bytes = readAll(pdf);
        QVERIFY(bytes.startsWith("%PDF-"));
        QCOMPARE(pdfPages(bytes), 2);
        for (const char* page : {"page-1.png", "page-2.png"}) {
            const QByteArray png = readAll(QDir(pngs).filePath(page));
            QVERIFY2(png.startsWith("\x89PNG\r\n\x1a\n"), page);
            // The width in the IHDR chunk: A4 at 60 dpi.
            const auto byte = [&](int i) { return static_cast<unsigned char>(png[i]); };
            const int width = byte(16) << 24 | byte(17) << 16 | byte(18) << 8 | byte(19);
            QCOMPARE(width, qRound(210 / 25.4 * 60));
        }
    }

    void aLiveSessionsReportIsOfItsOwnSamples()
    {
        // `demo --sessions` keeps the session and names it in the profile by checksum; `report`
        // of that profile draws the samples up to the finish, whatever came after, and its shake
        // figure is the one demo printed (one function, the same samples).
        const QString sessions = m_dir.filePath("sessions");
        const QString profile = m_dir.filePath("live.json");
        const Run demo = cli({"demo", "--sessions", sessions, "--out", profile});
        QVERIFY2(demo.code == 0, demo.err.constData());
        const QString said = QString::fromUtf8(demo.out);
        const QRegularExpression shake("shake error per 1° of turn: raw ([0-9.]+) nT, corrected "
                                       "([0-9.]+) nT");
        const auto m = shake.match(said);
        QVERIFY2(m.hasMatch(), qPrintable(said));
        const QJsonObject p = QJsonDocument::fromJson(readAll(profile)).object();
        const QString csv = p.value("recording").toString();
        QVERIFY2(csv.startsWith(sessions) && QFileInfo::exists(csv), qPrintable(csv));
        QVERIFY(p.value("recording_samples").toInt() > 100);
        // More rows after the finish: not the calibration's, not drawn.
        {
            QFile f(csv);
            QVERIFY(f.open(QIODevice::Append));
            for (int i = 0; i < 500; ++i)
                f.write("99.0,90000,90000,90000,0,0,0\n");
        }
        Run r = cli({"report", profile, "--text"});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY2(!r.err.contains("changed since"), r.err.constData());
        const QStringList lines = QString::fromUtf8(r.out).split('\n');
        const qsizetype at = lines.indexOf("shake error per 1° of turn, largest");
        QVERIFY2(at > 0, r.out.constData());
        // The same figure, each printed to its own digits (demo 4, the certificate 3).
        for (int k : {1, 2}) {
            const QString cert = lines.value(at + k);
            QVERIFY2(cert.endsWith(" nT"), qPrintable(cert));
            const double a = cert.chopped(3).toDouble(), b = m.captured(k).toDouble();
            QVERIFY2(std::abs(a - b) <= 0.006 * std::abs(b) + (b >= 100 ? 0.5 : 0.0),
                     qPrintable(QString("%1 against %2").arg(cert).arg(b)));
        }
        // The calibration's samples, not the 500 after: how many a loaded machine's demo
        // records varies (a caption of fewer than two per plot column says no min/max).
        const int n = p.value("recording_samples").toInt();
        QVERIFY2(lines.contains(QString("%1 samples · min/max per plot column").arg(n)) ||
                     lines.contains(QString("%1 samples").arg(n)),
                 r.out.constData());
        // A recording changed inside what the checksum covers is said.
        {
            QFile f(csv);
            QVERIFY(f.open(QIODevice::ReadWrite));
            f.seek(40);
            f.write("7");
        }
        r = cli({"report", profile, "--text"});
        QVERIFY2(r.err.contains("changed since the profile was saved"), r.err.constData());
    }

    void missingRecordingStillCertifies()
    {
        QJsonObject o = QJsonDocument::fromJson(readAll(m_profile)).object();
        o.insert("recording", m_dir.filePath("gone.csv"));
        const QString moved =
            testsupport::writeFile(m_dir.filePath("moved.json"), QJsonDocument(o).toJson());
        const QString pdf = m_dir.filePath("moved.pdf");
        const Run r = cli({"report", moved, "--pdf", pdf});
        QCOMPARE(r.code, 0);
        QVERIFY(r.err.contains("not found"));
        QVERIFY(r.out.contains("without plots"));
        QVERIFY(readAll(pdf).startsWith("%PDF-"));
        // The recording given on the command line is used instead.
        const Run given = cli(
            {"report", moved, "--pdf", pdf, "--recording",
             QStringLiteral(MAGBENCH_SOURCE_DIR "/tests/data/"
                                                "sunsided_set2_full_sphere_hmc5883l_gauss.csv")});
        QCOMPARE(given.code, 0);
        QVERIFY(!given.out.contains("without plots"));
    }

    void badProfileIsOneLineAndExitOne()
    {
        const QString bad = testsupport::writeFile(m_dir.filePath("bad.json"), "{\"format\": 1}");
        const QString pdf = m_dir.filePath("bad.pdf");
        const Run r = cli({"report", bad, "--pdf", pdf});
        QCOMPARE(r.code, 1);
        QVERIFY(!r.crashed);
        QCOMPARE(r.err.trimmed().count('\n'), 0);
        QVERIFY(r.err.startsWith("magbench-cli: "));
        QVERIFY(!QFileInfo::exists(pdf));
        QCOMPARE(cli({"report", m_dir.filePath("none.json"), "--pdf", pdf}).code, 1);
        // A recording asked for but unreadable is an error too.
        const Run norec =
            cli({"report", m_profile, "--pdf", pdf, "--recording", m_dir.filePath("none.csv")});
        QCOMPARE(norec.code, 1);
        QVERIFY(!QFileInfo::exists(pdf));
    }

    void usageErrors()
    {
        QCOMPARE(cli({"report"}).code, 2);
        QCOMPARE(cli({"report", m_profile}).code, 2);
        QCOMPARE(cli({"report", "--help"}).code, 0);
    }
};

QTEST_GUILESS_MAIN(TestCliReport)
#include "tst_cli_report.moc"
