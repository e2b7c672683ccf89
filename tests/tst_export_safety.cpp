// What an export must never do, whatever the profile holds: let text become code or a new line in
// the generated file, write a number that is not finite, or take an instance the firmware lacks.
#include "ExportTestSupport.h"

#include "export/FirmwareExport.h"

#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace exporttest;

class TestExportSafety : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void hostileTextNeverBecomesCodeOrALine()
    {
        // A sensor id is typed by an operator or read from a profile someone sent: whatever it
        // holds, the generated files keep it inside their comment, on its line.
        const QStringList hostile = {
            QStringLiteral("a*\\\r/ int injected = 42; /*"),
            QStringLiteral("HMC-1\rARMING_CHECK,0"),
            QStringLiteral("HMC-1\nARMING_CHECK,0"),
            QStringLiteral("x\u2028int injected = 42;"),
            QStringLiteral("x\u0085int injected = 42;"),
            QStringLiteral("*/ int injected = 42; /*"),
            QStringLiteral("\\"),   // a line splice in a comment
            QStringLiteral("?\?/"), // a trigraph splice
        };
        QString cc;
        for (const char* name : {"cc", "gcc", "clang"})
            if (cc.isEmpty())
                cc = QStandardPaths::findExecutable(name);
        QTemporaryDir dir;
        const QString uses =
            testsupport::writeFile(dir.filePath("uses.c"), "#include \"calibration.h\"\n"
                                                           "int main(void) { return injected; }\n");
        for (const QString& id : hostile) {
            CalibrationProfile p = cases()[0].profile;
            p.sensorId = id;
            p.software = id;
            p.referenceSource = id;
            const QByteArray what = id.toUtf8().toPercentEncoding();

            for (ExportFormat f : {ExportFormat::ArduPilot, ExportFormat::Px4}) {
                ExportOptions o;
                o.deviceId = 97539u;
                const ExportResult r = exportProfile(p, f, o);
                QVERIFY2(r.ok, qPrintable(r.error));
                const QByteArray benign = exportProfile(cases()[0].profile, f, o).bytes;
                QVERIFY2(!r.bytes.contains('\r'), what.constData());
                QVERIFY2(!r.bytes.contains("\xe2\x80\xa8") && !r.bytes.contains("\xc2\x85"),
                         what.constData());
                auto parameters = [](const QByteArray& bytes) {
                    QList<QByteArray> lines;
                    for (const QByteArray& line : bytes.split('\n'))
                        if (!line.trimmed().isEmpty() && !line.startsWith('#'))
                            lines << line;
                    return lines;
                };
                QCOMPARE(parameters(r.bytes), parameters(benign));
            }

            const ExportResult r = exportProfile(p, ExportFormat::CHeader);
            QVERIFY2(r.ok, qPrintable(r.error));
            QVERIFY2(!r.bytes.contains('\r'), what.constData());
            if (cc.isEmpty())
                continue;
            testsupport::writeFile(dir.filePath("calibration.h"), r.bytes);
            QProcess build;
            build.setWorkingDirectory(dir.path());
            // The header alone compiles without a warning; a program that uses 'injected' does not
            // (the text defined nothing).
            build.start(cc, {"-std=c99", "-trigraphs", "-Wall", "-Wextra", "-Werror",
                             "-fsyntax-only", "-x", "c", "calibration.h"});
            QVERIFY(build.waitForFinished(60000));
            QVERIFY2(build.exitCode() == 0,
                     (what + ": " + build.readAllStandardError()).constData());
            build.start(cc, {"-std=c99", "-trigraphs", "-fsyntax-only", uses});
            QVERIFY(build.waitForFinished(60000));
            QVERIFY2(build.exitCode() != 0, what.constData());
            QVERIFY2(build.readAllStandardError().contains("injected"), what.constData());
        }
    }

    void badProfilesFailWithAMessage_data()
    {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("message");
        QTest::newRow("NaN in matrix") << 0 << "correction.matrix is not finite";
        QTest::newRow("infinite offset") << 1 << "beyond any magnetometer's range";
        QTest::newRow("singular matrix") << 2 << "correction.matrix scales by";
        QTest::newRow("NaN unit scale") << 3 << "nT_per_unit";
        QTest::newRow("NaN reference field") << 4 << "reference_field_nT";
        QTest::newRow("zero matrix") << 5 << "correction.matrix scales by 0";
    }

    void badProfilesFailWithAMessage()
    {
        QFETCH(int, which);
        QFETCH(QString, message);
        CalibrationProfile p = cases()[0].profile;
        Matrix3d m = p.correction.matrix();
        Vector3d o = p.correction.offset();
        if (which == 0)
            m(1, 2) = std::nan("");
        if (which == 1)
            o[2] = INFINITY;
        if (which == 2)
            m.row(2) = m.row(0) + m.row(1);
        if (which == 3)
            p.inputNtPerUnit = std::nan("");
        if (which == 4)
            p.referenceFieldNt = std::nan("");
        if (which == 5)
            m.setZero();
        p.correction = AffineModel(m, o);
        for (const QString& name : formatNames()) {
            const ExportResult r = exportProfile(p, *formatFromName(name));
            QVERIFY(!r.ok);
            QVERIFY(r.bytes.isEmpty());
            QVERIFY2(r.error.contains(message), qPrintable(name + ": " + r.error));
        }
    }

    void instancesOutOfRange()
    {
        const CalibrationProfile p = cases()[0].profile;
        for (const auto& [format, n] :
             {std::pair(ExportFormat::ArduPilot, 0), std::pair(ExportFormat::ArduPilot, 4),
              std::pair(ExportFormat::Px4, -1), std::pair(ExportFormat::Px4, 4)}) {
            ExportOptions options;
            options.instance = n;
            const ExportResult r = exportProfile(p, format, options);
            QVERIFY(!r.ok);
            QVERIFY2(r.error.contains(QString::number(n)), qPrintable(r.error));
            QCOMPARE(optionsError(format, options), r.error);
        }
    }
};

QTEST_GUILESS_MAIN(TestExportSafety)
#include "tst_export_safety.moc"
