#include "Certificate.h"
#include "ReportTestSupport.h"
#include "calibration/Calibration.h"
#include "io/Language.h"
#include "io/RecordingCsv.h"
#include "io/Units.h"

#include <QFile>
#include <QGuiApplication>
#include <QJsonArray>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

using namespace magbench;
using reporttest::allText;
using reporttest::calibrated;

/// The calibration certificate in English and in Simplified Chinese: every text fits where it
/// is drawn in both, the Chinese one is Chinese (its headings, in the PDF's own text too), and
/// both print the same numbers, with a "." decimal.
class TestReportI18n : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    CertificateInput m_pass, m_fail;

    /// Every number of a text, sorted: the same in both languages whatever the word order.
    static QStringList numbers(const QString& text)
    {
        static const QRegularExpression number(QStringLiteral("\\d+(?:\\.\\d+)?(?:e[-+]?\\d+)?"));
        QStringList all;
        for (auto it = number.globalMatch(text); it.hasNext();)
            all << it.next().captured();
        std::sort(all.begin(), all.end());
        return all;
    }

    /// The misfits of a certificate in the PDF and on page images.
    static QStringList misfits(const CertificateInput& input)
    {
        return certificateMisfits(input, 0) + certificateMisfits(input, 100);
    }

    /// The PDF's own text as poppler reads it back, or a null string without pdftotext.
    QString pdfText(const CertificateInput& input, const QString& name)
    {
        const QString path = m_dir.filePath(name);
        QString error;
        if (!writeCertificatePdf(input, path, &error))
            qFatal("%s", qPrintable(error));
        const QString pdftotext = QStandardPaths::findExecutable(QStringLiteral("pdftotext"));
        if (pdftotext.isEmpty())
            return {};
        QProcess p;
        p.start(pdftotext, {path, QStringLiteral("-")});
        if (!p.waitForFinished(30000))
            qFatal("pdftotext did not finish");
        return QString::fromUtf8(p.readAllStandardOutput());
    }

    /// The headings and fixed wording of the English certificate.
    static QStringList englishWords()
    {
        return {QStringLiteral("Calibration certificate"), // notr
                QStringLiteral("Identification"),
                QStringLiteral("Estimated parameters"), // notr
                QStringLiteral("3  Correction"),
                QStringLiteral("Quality gates"),                   // notr
                QStringLiteral("Total field"),                     // notr
                QStringLiteral("Shake error per"),                 // notr
                QStringLiteral("Coverage of the corrected field"), // notr
                QStringLiteral("Overall verdict"),                 // notr
                QStringLiteral("every quality gate passes"),       // notr
                QStringLiteral("page 1 of 2"),                     // notr
                QStringLiteral("Uncertainty"), QStringLiteral("Requirement"),
                QStringLiteral("PASS"), QStringLiteral("FAIL"),
                // Texts core makes and the profile keeps in English: shown translated.
                QStringLiteral("orientation coverage"), // notr
                QStringLiteral("residual rms"),         // notr
                QStringLiteral("samples used"),         // notr
                QStringLiteral("offset (hard iron)"),   // notr
                QStringLiteral("identifiable")};
    }

    static QStringList chineseHeadings()
    {
        return {QStringLiteral("校准证书"), QStringLiteral("基本信息"),
                QStringLiteral("估计参数"), QStringLiteral("校正"),
                QStringLiteral("质量门限"), QStringLiteral("总场"),
                QStringLiteral("晃动误差"), QStringLiteral("校正后磁场方向的覆盖"),
                QStringLiteral("总体结论"), QStringLiteral("全部质量门限通过"),
                QStringLiteral("不确定度"), QStringLiteral("通过")};
    }

    /// Every certificate of the suite, and one of a profile alone, fits in `lang`.
    void everyCertificateFits(const QString& lang)
    {
        QString error;
        QVERIFY2(language::install(lang, &error), qPrintable(error));
        CertificateInput bare;
        bare.profile = m_pass.profile;
        for (const CertificateInput* input : {&m_pass, &m_fail, &bare}) {
            const QStringList m = misfits(*input);
            QVERIFY2(m.isEmpty(), qPrintable(m.join(QLatin1Char('\n'))));
        }
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        const reporttest::PassAndFail both;
        m_pass = both.pass;
        m_fail = both.fail;
    }

    void cleanup() { language::install(QStringLiteral("en")); }

    void englishFits() { everyCertificateFits(QStringLiteral("en")); }

    void chineseFits() { everyCertificateFits(QStringLiteral("zh_CN")); }

    void misfitsAreFound()
    {
        // A sensor id too long for the header is shortened, a gate's name too long for its
        // column spills over: both are reported, in either language.
        for (const QString& lang : {QStringLiteral("en"), QStringLiteral("zh_CN")}) {
            QVERIFY(language::install(lang));
            CertificateInput input = m_fail;
            input.profile.sensorId = QString(120, QLatin1Char('W'));
            QJsonObject q = input.profile.quality;
            QJsonArray gates = q.value("gates").toArray();
            QJsonObject g = gates[0].toObject();
            g.insert("label", QStringLiteral("a gate whose name is far too long for its column "
                                             "of the table of gates")); // notr
            gates[0] = g;
            q.insert("gates", gates);
            input.profile.quality = q;
            const QString m = certificateMisfits(input, 0).join(QLatin1Char('\n'));
            QVERIFY2(m.contains(QStringLiteral("shortened: \"WWWW")), qPrintable(m));
            QVERIFY2(m.contains(QStringLiteral("far too long")), qPrintable(m));
            QVERIFY2(m.startsWith(QStringLiteral("page 1: ")), qPrintable(m));
        }
    }

    void chineseIsChineseWithTheSameNumbers()
    {
        QVERIFY(language::install(QStringLiteral("en")));
        const QString en = allText(m_pass);
        const QString enFail = allText(m_fail);
        QVERIFY(language::install(QStringLiteral("zh_CN")));
        const QString zh = allText(m_pass);
        const QString zhFail = allText(m_fail);
        for (const QString& word : englishWords()) {
            QVERIFY2(en.contains(word) || enFail.contains(word), qPrintable(word));
            QVERIFY2(!zh.contains(word), qPrintable(word));
            QVERIFY2(!zhFail.contains(word), qPrintable(word));
        }
        for (const QString& word : chineseHeadings())
            QVERIFY2(zh.contains(word), qPrintable(word));
        QVERIFY(zh.contains(QStringLiteral("第 1 页，共 2 页")));
        QVERIFY(zhFail.contains(
            QRegularExpression(QStringLiteral("^未通过$"), QRegularExpression::MultilineOption)));
        // The same figures, with a "." decimal, never a ",".
        QCOMPARE(numbers(zh), numbers(en));
        QCOMPARE(numbers(zhFail), numbers(enFail));
        QVERIFY(zh.contains(QRegularExpression(QStringLiteral("\\d\\.\\d"))));
        QVERIFY(!zh.contains(QRegularExpression(QStringLiteral("\\d,\\d"))));
    }

    void chinesePdfReadsBackAsChinese()
    {
        QVERIFY(language::install(QStringLiteral("en")));
        const QString en = pdfText(m_pass, QStringLiteral("en.pdf"));
        QVERIFY(language::install(QStringLiteral("zh_CN")));
        const QString zh = pdfText(m_pass, QStringLiteral("zh.pdf"));
        if (zh.isNull())
            QSKIP("pdftotext not found");
        for (const QString& word : chineseHeadings())
            QVERIFY2(zh.contains(word), qPrintable(word));
        for (const QString& word :
             {QStringLiteral("Calibration certificate"), QStringLiteral("Quality gates"),
              QStringLiteral("Identification"), QStringLiteral("Overall verdict"),
              QStringLiteral("PASS")}) {
            QVERIFY2(en.contains(word), qPrintable(word));
            QVERIFY2(!zh.contains(word), qPrintable(word));
        }
        // Searched or copied, 门 and 方 are themselves, not the radicals ⻔ and ⽅ that Noto Sans
        // CJK draws with the same glyphs.
        static const QRegularExpression radical(QStringLiteral("[\\x{2E80}-\\x{2FDF}]"));
        const QRegularExpressionMatch found = radical.match(zh);
        QVERIFY2(!found.hasMatch(), qPrintable(found.captured()));
        // The figures of the English PDF are there.
        const QJsonObject& q = m_pass.profile.quality;
        for (const QString& figure :
             {QString::number(q.value("residual_rms_nT").toDouble(), 'f', 2),
              QString::number(m_pass.profile.referenceFieldNt, 'f', 1),
              QString::number(q.value("samples_used").toInt()), QStringLiteral("HMC-TEST-0042")}) {
            QVERIFY2(en.contains(figure), qPrintable(figure));
            QVERIFY2(zh.contains(figure), qPrintable(figure));
        }
    }
};

int main(int argc, char** argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    TestReportI18n test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_report_i18n.moc"
