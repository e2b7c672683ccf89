#include "Certificate.h"
#include "ReportTestSupport.h"
#include "calibration/Calibration.h"
#include "fit/ParameterText.h"
#include "io/RecordingCsv.h"
#include "io/Units.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <random>

using namespace magbench;
using reporttest::allText;
using reporttest::calibrated;

/// The calibration certificate: its pages, its PDF and its text, from calibrations of real
/// recordings (tests/data).
class TestReport : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    CertificateInput m_pass, m_fail;

    /// Share of the pixels in a region that are not white.
    static double ink(const QImage& image, const QRectF& region)
    {
        const QRect r = region.toRect().intersected(image.rect());
        long long dark = 0;
        for (int y = r.top(); y <= r.bottom(); ++y) {
            for (int x = r.left(); x <= r.right(); ++x)
                dark += image.pixel(x, y) != qRgb(255, 255, 255);
        }
        return static_cast<double>(dark) / std::max(1LL, 1LL * r.width() * r.height());
    }

    /// Pixels in a region close to a colour.
    static int pixelsNear(const QImage& image, const QRectF& region, const QColor& colour)
    {
        const QRect r = region.toRect().intersected(image.rect());
        int n = 0;
        for (int y = r.top(); y <= r.bottom(); ++y) {
            for (int x = r.left(); x <= r.right(); ++x) {
                const QColor c = image.pixelColor(x, y);
                n += std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) +
                         std::abs(c.blue() - colour.blue()) <
                     60;
            }
        }
        return n;
    }

    static int pdfPages(const QByteArray& pdf)
    {
        return static_cast<int>(pdf.count("/Type /Page\n") + pdf.count("/Type /Page\r") +
                                pdf.count("/Type /Page ") + pdf.count("/Type /Page/") +
                                pdf.count("/Type /Page>"));
    }

    static QByteArray readAll(const QString& path)
    {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        const reporttest::PassAndFail both;
        m_pass = both.pass;
        m_fail = both.fail;
    }

    void pagesAreA4WithPlotsDrawn()
    {
        const int dpi = 100;
        const auto pages = renderCertificatePages(m_pass, dpi);
        QCOMPARE(static_cast<int>(pages.size()), kCertificatePages);
        for (const QImage& page : pages) {
            QCOMPARE(page.width(), qRound(210 / 25.4 * dpi));
            QCOMPARE(page.height(), qRound(297 / 25.4 * dpi));
            QVERIFY(ink(page, page.rect()) > 0.02);
        }
        const CertificatePlotRegions regions = certificatePlotRegions(dpi);
        const QImage& plots = pages[1];
        for (const QRectF& r : {regions.field, regions.shake, regions.coverage})
            QVERIFY2(ink(plots, r) > 0.05, qPrintable(QString::number(ink(plots, r))));
        // Both series are drawn in their colours: raw (orange) and corrected (blue).
        QVERIFY(pixelsNear(plots, regions.field, QColor(214, 110, 26)) > 100);
        QVERIFY(pixelsNear(plots, regions.field, QColor(28, 92, 184)) > 100);
        // The raw shake as a tinted area (raw at alpha 90 over white), the corrected as a line.
        QVERIFY(pixelsNear(plots, regions.shake, QColor(241, 204, 174)) > 100);
        QVERIFY(pixelsNear(plots, regions.shake, QColor(28, 92, 184)) > 100);
        // The coverage map of a full-sphere recording is mostly green.
        QVERIFY(pixelsNear(plots, regions.coverage, QColor(46, 160, 84)) >
                regions.coverage.width() * regions.coverage.height() * 0.4);
        // Page 1 carries the green PASS box, and no red.
        QVERIFY(pixelsNear(pages[0], pages[0].rect(), QColor(0, 122, 61)) > 500);
        QCOMPARE(pixelsNear(pages[0], pages[0].rect(), QColor(186, 28, 36)), 0);
    }

    void textNamesTheEssentials()
    {
        const auto pages = certificateText(m_pass);
        QCOMPARE(static_cast<int>(pages.size()), kCertificatePages);
        const QString text = allText(m_pass);
        for (const QString& s :
             {QStringLiteral("Calibration certificate"), QStringLiteral("HMC-TEST-0042"),
              QStringLiteral("A. Technician"), QStringLiteral("UTC"), QStringLiteral("PASS"),
              QStringLiteral("every quality gate passes"), QStringLiteral("paper9"),
              QStringLiteral("orientation coverage"), QStringLiteral("identifiable: yes"),
              QStringLiteral("page 1 of 2"), QStringLiteral("page 2 of 2"),
              QStringLiteral("magbench " MAGBENCH_VERSION)})
            QVERIFY2(text.contains(s), qPrintable(s));
        QVERIFY(!text.contains("FAIL"));
        QVERIFY(!text.contains("plots omitted"));
        // Parameters ± σ in natural units: σ of angles in arcseconds, of scales in ppm.
        QVERIFY(text.contains(
            QRegularExpression("^± [0-9.e+-]+″$", QRegularExpression::MultilineOption)));
        QVERIFY(text.contains(
            QRegularExpression("^± [0-9.e+-]+ ppm$", QRegularExpression::MultilineOption)));
        QVERIFY(text.contains(
            QRegularExpression("^-?[0-9]+\\.[0-9]{2} nT$", QRegularExpression::MultilineOption)));
        // The date is the profile's, in UTC.
        QVERIFY(text.contains(m_pass.profile.created.toUTC().toString("yyyy-MM-dd HH:mm")));
    }

    void pdfIsCompleteWithTwoPages()
    {
        const QString path = m_dir.filePath("pass.pdf");
        QString error;
        QVERIFY2(writeCertificatePdf(m_pass, path, &error), qPrintable(error));
        const QByteArray pdf = readAll(path);
        QVERIFY(pdf.startsWith("%PDF-"));
        QVERIFY(pdf.trimmed().endsWith("%%EOF"));
        QCOMPARE(pdfPages(pdf), kCertificatePages);
        QCOMPARE(static_cast<int>(pdf.count("/Type /Pages")), 1);
        // Qt compresses the page text, so look for the sensor in the document's title.
        const QString title = QStringLiteral("Calibration certificate — HMC-TEST-0042");
        QByteArray utf16("\xfe\xff");
        for (QChar ch : title)
            utf16 += QByteArray(1, static_cast<char>(ch.unicode() >> 8)) +
                     QByteArray(1, static_cast<char>(ch.unicode() & 0xff));
        QVERIFY(pdf.contains(title.toUtf8()) || pdf.contains(utf16) ||
                pdf.contains(QByteArray("HMC-TEST-0042")));
        // And the pages' own text, read back by poppler (run.sh installs it).
        const QString pdftotext = QStandardPaths::findExecutable("pdftotext");
        if (pdftotext.isEmpty()) {
            qInfo("pdftotext not found: the PDF's text is checked through its title only");
            return;
        }
        QProcess p;
        p.start(pdftotext, {path, "-"});
        QVERIFY(p.waitForFinished(30000));
        const QString text = QString::fromUtf8(p.readAllStandardOutput());
        for (const char* s : {"Calibration certificate", "HMC-TEST-0042", "A. Technician", "PASS",
                              "orientation coverage", "page 1 of 2", "page 2 of 2", "|B| (nT)"})
            QVERIFY2(text.contains(QString::fromUtf8(s)), s);
        // No temporary file is left beside it.
        QCOMPARE(QDir(m_dir.path()).entryList({"pass.pdf*"}, QDir::Files).size(), 1);
    }

    void failingCalibrationSaysFail()
    {
        const QString text = allText(m_fail);
        QVERIFY(text.contains(QRegularExpression("^FAIL$", QRegularExpression::MultilineOption)));
        QVERIFY(text.contains("failed: orientation coverage"));
        QVERIFY(!text.contains("every quality gate passes"));
        const auto pages = renderCertificatePages(m_fail, 72);
        // The red FAIL box and the red rows of the gates that fail.
        QVERIFY(pixelsNear(pages[0], pages[0].rect(), QColor(186, 28, 36)) > 300);
        QString error;
        const QString path = m_dir.filePath("fail.pdf");
        QVERIFY2(writeCertificatePdf(m_fail, path, &error), qPrintable(error));
        QCOMPARE(pdfPages(readAll(path)), kCertificatePages);
    }

    void withoutSamplesTheNoteReplacesThePlots()
    {
        CertificateInput bare;
        bare.profile = m_pass.profile;
        const QString text = allText(bare);
        QVERIFY(text.contains("recording not available: plots omitted"));
        QVERIFY(text.contains("HMC-TEST-0042"));
        QVERIFY(!text.contains("|B| (nT)"));
        const int dpi = 72;
        const auto pages = renderCertificatePages(bare, dpi);
        const CertificatePlotRegions regions = certificatePlotRegions(dpi);
        QCOMPARE(ink(pages[1], regions.shake), 0.0);
        QCOMPARE(ink(pages[1], regions.coverage), 0.0);
        QString error;
        const QString path = m_dir.filePath("bare.pdf");
        QVERIFY2(writeCertificatePdf(bare, path, &error), qPrintable(error));
        QCOMPARE(pdfPages(readAll(path)), kCertificatePages);
    }

    void aMillionSamplesStaySmall()
    {
        // A tumbling sensor with hard and soft iron, 1 000 000 samples at 1 kHz.
        CertificateInput big;
        big.profile = m_pass.profile;
        std::mt19937_64 rng(7);
        std::normal_distribution<double> noise(0.0, 30.0);
        const int n = 1000000;
        big.t.reserve(n);
        big.rawNt.reserve(n);
        for (int i = 0; i < n; ++i) {
            const double s = i * 1e-3;
            const Eigen::Vector3d d(std::cos(0.7 * s) * std::cos(0.05 * s),
                                    std::sin(0.7 * s) * std::cos(0.05 * s), std::sin(0.05 * s));
            big.t.push_back(s);
            big.rawNt.push_back(Eigen::Vector3d(1.05, 0.97, 1.01).cwiseProduct(50000.0 * d) +
                                Eigen::Vector3d(1500, -800, 300) +
                                Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
        }
        QElapsedTimer timer;
        timer.start();
        QString error;
        const QString path = m_dir.filePath("big.pdf");
        QVERIFY2(writeCertificatePdf(big, path, &error), qPrintable(error));
        const qint64 ms = timer.elapsed();
        const qint64 bytes = QFileInfo(path).size();
        qInfo("1 000 000 samples: PDF in %lld ms, %lld bytes", ms, bytes);
        // How fast is the benchmarks' business (no timing assertion on a shared machine).
        QVERIFY2(bytes < 1500000, qPrintable(QString::number(bytes)));
        QCOMPARE(pdfPages(readAll(path)), kCertificatePages);
    }

    void unwritablePathFailsWithAMessage()
    {
        QString error;
        const QString path = m_dir.filePath("no/such/folder/cert.pdf");
        QVERIFY(!writeCertificatePdf(m_pass, path, &error));
        QVERIFY(error.contains(path));
        QVERIFY(!QFileInfo::exists(path));
        // An existing certificate is replaced whole.
        const QString again = m_dir.filePath("again.pdf");
        QFile old(again);
        QVERIFY(old.open(QIODevice::WriteOnly));
        old.write("old");
        old.close();
        QVERIFY2(writeCertificatePdf(m_pass, again, &error), qPrintable(error));
        QVERIFY(readAll(again).startsWith("%PDF-"));
    }

    void parameterFiguresUseNaturalUnits()
    {
        const double arcsec = 3.14159265358979323846 / 180.0 / 3600.0;
        QCOMPARE(valueWithSigma("alpha_rad", 0.0235620, 2.5 * arcsec), "0.0235620 rad ± 2.5″");
        QCOMPARE(valueWithSigma("kx", 1.02, 1.02 * 40e-6), "1.0200000 ± 40 ppm");
        QCOMPARE(valueWithSigma("qx_nT", -123.456, 0.5), "-123.46 nT ± 0.50 nT");
        QCOMPARE(parameterFigures("qy_nT", 1.0, std::nan("")).sigma, "—");
        // In degrees, σ stays in arcseconds below 1° and goes to degrees from there: never rad.
        const ParameterFigures deg =
            parameterFigures("alpha_rad", 0.0235620, 2.5 * arcsec, AngleText::Degrees);
        QCOMPARE(deg.value, "1.35000°");
        QCOMPARE(deg.sigma, "2.5″");
        QCOMPARE(parameterFigures("gamma_rad", -0.1, 7200 * arcsec, AngleText::Degrees).sigma,
                 "2.0°");
        QCOMPARE(parameterSymbol("beta_rad"), "β");
        QCOMPARE(parameterSymbol("qz_nT"), "Qz");
        QCOMPARE(parameterSymbol("m12"), "m12");
        const QStringList yes = verdictLines(VerdictFacts::fromQuality(m_pass.profile.quality));
        QVERIFY(yes.value(0).startsWith("identifiable: yes (largest correlation "));
        VerdictFacts no;
        no.rank = 6;
        no.freeCount = 9;
        no.undetermined = {"alpha_rad", "gamma_rad", "qz_nT"};
        no.advice = "turn about another axis";
        QCOMPARE(verdictLines(no),
                 QStringList({"identifiable: NO (rank 6 of 9); undetermined: alpha_rad, "
                              "gamma_rad, qz_nT",
                              "advice: turn about another axis"}));
    }
};

QTEST_MAIN(TestReport)
#include "tst_report.moc"
