// The Debian package as a user gets it: made by CPack into a temporary folder, unpacked with
// dpkg-deb into an empty root, and its programs run from there, from another working directory
// and without any MAGBENCH_* variable, so that they can only find their data from their own
// location. Then the three checkers (lintian, desktop-file-validate, appstreamcli) on what the
// package holds. Registered only in an unsanitized build (MAGBENCH_PACKAGE_TEST).
#include "TestSupport.h"

#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QSet>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using testsupport::Run;
using testsupport::run;

namespace {

const QString kAppId = QStringLiteral("org.magbench.MagBench");

QString text(const QByteArray& bytes)
{
    return QString::fromUtf8(bytes);
}

QString describe(const Run& r)
{
    return QStringLiteral("exit %1%2\n--- stdout\n%3\n--- stderr\n%4")
        .arg(r.code)
        .arg(r.crashed ? QStringLiteral(" (crashed or timed out)") : QString())
        .arg(text(r.out), text(r.err));
}

/// The number of distinct colours in a picture.
int distinctColours(const QImage& image)
{
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    QSet<QRgb> colours;
    for (int y = 0; y < rgb.height(); ++y) {
        const auto* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
        for (int x = 0; x < rgb.width(); ++x)
            colours.insert(line[x]);
    }
    return int(colours.size());
}

} // namespace

class TestPackage : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_deb, m_root, m_elsewhere;
    QProcessEnvironment m_env; ///< the user's: no MAGBENCH_*, a home of its own

    QString installed(const QString& path) const { return m_root + QStringLiteral("/usr/") + path; }

    /// Runs an installed program (usr/bin/NAME) from m_elsewhere, in m_env (plus `extra`).
    Run runInstalled(const QString& name, const QStringList& args,
                     const QList<QPair<QString, QString>>& extra = {}, int timeoutMs = 180000) const
    {
        QProcessEnvironment env = m_env;
        for (const auto& [key, value] : extra)
            env.insert(key, value);
        return run(installed(QStringLiteral("bin/") + name), args, env, timeoutMs, m_elsewhere);
    }

    /// A tool's output (stdout and stderr together, as a user sees it), printed for the log.
    Run checker(const QString& tool, const QStringList& args)
    {
        const QString path = QStandardPaths::findExecutable(tool);
        if (path.isEmpty()) {
            Run r;
            r.err = tool.toUtf8() + " is not installed (./run.sh installs it)";
            return r;
        }
        Run r = run(path, args, {}, 600000);
        qInfo().noquote() << QStringLiteral("$ %1 %2\n%3%4(exit %5)")
                                 .arg(tool, args.join(QLatin1Char(' ')), text(r.out), text(r.err))
                                 .arg(r.code);
        return r;
    }

    QString manPage(const QString& name) const
    {
        const Run r = run(QStringLiteral("gzip"),
                          {"-dc", installed(QStringLiteral("share/man/man1/") + name + ".1.gz")});
        // roff's minus signs and hyphens as a reader sees them.
        return text(r.out).replace(QStringLiteral("\\-"), QStringLiteral("-"));
    }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        const QString out = m_dir.filePath("cpack");
        // CPack runs the install step into its own staging folder under `out`; it reads build/bin
        // and writes nothing there.
        const Run pack = run(QStringLiteral("cpack"),
                             {"--config", MAGBENCH_BINARY_DIR "/CPackConfig.cmake", "-B", out},
                             {}, 600000);
        QVERIFY2(pack.code == 0, qPrintable(describe(pack)));
        const Run arch = run(QStringLiteral("dpkg"), {"--print-architecture"});
        QCOMPARE(arch.code, 0);
        m_deb = out + QStringLiteral("/magbench_" MAGBENCH_VERSION "_") + text(arch.out).trimmed() +
                QStringLiteral(".deb");
        QVERIFY2(QFileInfo::exists(m_deb), qPrintable(m_deb + " missing\n" + describe(pack)));

        m_root = m_dir.filePath("root");
        QVERIFY(QDir().mkpath(m_root));
        const Run x = run(QStringLiteral("dpkg-deb"), {"-x", m_deb, m_root});
        QVERIFY2(x.code == 0, qPrintable(describe(x)));

        m_elsewhere = m_dir.filePath("elsewhere");
        QVERIFY(QDir().mkpath(m_elsewhere));
        m_env = QProcessEnvironment::systemEnvironment();
        for (const QString& key : m_env.keys()) {
            if (key.startsWith(QLatin1String("MAGBENCH_")) || key.startsWith(QLatin1String("QT_")))
                m_env.remove(key);
        }
        const QString home = m_dir.filePath("home");
        QVERIFY(QDir().mkpath(home));
        m_env.insert("HOME", home);
        m_env.insert("XDG_CONFIG_HOME", home + "/.config");
        m_env.insert("XDG_DATA_HOME", home + "/.local/share");
        m_env.insert("XDG_CACHE_HOME", home + "/.cache");
        m_env.insert("LC_ALL", "C.UTF-8");
        m_env.insert("LANGUAGE", "en");
    }

    void control()
    {
        auto field = [&](const char* name) {
            const Run r = run(QStringLiteral("dpkg-deb"), {"--field", m_deb, name});
            return text(r.out).trimmed();
        };
        QCOMPARE(field("Package"), QStringLiteral("magbench"));
        QCOMPARE(field("Version"), QStringLiteral(MAGBENCH_VERSION));
        QCOMPARE(field("Section"), QStringLiteral("science"));
        const QString depends = field("Depends");
        // dpkg-shlibdeps found the linked libraries ...
        for (const char* lib :
             {"libqt6widgets6", "libqt6serialport6", "libqt6sql6", "libgeographiclib"})
            QVERIFY2(depends.contains(QLatin1String(lib)), qPrintable(depends));
        // ... and these are loaded or read without being linked.
        for (const char* pkg : {"fonts-dejavu-core", "fonts-noto-cjk", "libqt6sql6-sqlite",
                                "qt6-qpa-plugins", "qt6-translations-l10n"})
            QVERIFY2(depends.contains(QLatin1String(pkg)), qPrintable(depends));
    }

    void layout()
    {
        for (const QString& f :
             {QStringLiteral("bin/magbench"), QStringLiteral("bin/magbench-cli"),
              QStringLiteral("share/magbench/wmm/wmm2025.wmm"),
              QStringLiteral("share/magbench/wmm/wmm2025.wmm.cof"),
              QStringLiteral("share/magbench/params/paper.json"),
              "share/applications/" + kAppId + ".desktop",
              "share/metainfo/" + kAppId + ".metainfo.xml",
              "share/icons/hicolor/scalable/apps/" + kAppId + ".svg",
              QStringLiteral("share/man/man1/magbench.1.gz"),
              QStringLiteral("share/man/man1/magbench-cli.1.gz"),
              QStringLiteral("share/doc/magbench/copyright"),
              QStringLiteral("share/doc/magbench/changelog.gz")})
            QVERIFY2(QFileInfo(installed(f)).isFile(), qPrintable(f));
        for (int size : {16, 22, 24, 32, 48, 64, 128, 256}) {
            const QString png =
                installed(QStringLiteral("share/icons/hicolor/%1x%1/apps/").arg(size) + kAppId +
                          ".png");
            const QImage icon(png);
            QVERIFY2(!icon.isNull(), qPrintable(png));
            QCOMPARE(icon.size(), QSize(size, size));
            QVERIFY2(distinctColours(icon) > 20, qPrintable(png)); // drawn, not empty
        }
        // Nothing outside /usr, nothing but what is listed in packaging/README.md.
        QCOMPARE(QDir(m_root).entryList(QDir::AllEntries | QDir::NoDotAndDotDot),
                 QStringList{"usr"});
    }

    /// Stripped, no run path, and no trace of the source or build tree.
    void binaries()
    {
        for (const QString& name : {QStringLiteral("magbench"), QStringLiteral("magbench-cli")}) {
            const QString path = installed(QStringLiteral("bin/") + name);
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QByteArray bytes = f.readAll();
            QVERIFY2(!bytes.contains(MAGBENCH_SOURCE_DIR), qPrintable(name));
            QVERIFY2(!bytes.contains(MAGBENCH_BINARY_DIR), qPrintable(name));
            const Run sections = run(QStringLiteral("readelf"), {"--section-headers", "-W", path});
            QCOMPARE(sections.code, 0);
            QVERIFY2(!sections.out.contains(".symtab"), qPrintable(name + " is not stripped"));
            QVERIFY2(!sections.out.contains(".debug_"), qPrintable(name + " has debug info"));
            const Run dynamic = run(QStringLiteral("readelf"), {"--dynamic", "-W", path});
            QCOMPARE(dynamic.code, 0);
            QVERIFY2(!dynamic.out.contains("RPATH") && !dynamic.out.contains("RUNPATH"),
                     qPrintable(text(dynamic.out)));
        }
    }

    void cliPaper()
    {
        const Run r = runInstalled(QStringLiteral("magbench-cli"), {"paper"});
        QVERIFY2(r.code == 0 && !r.crashed, qPrintable(describe(r)));
        QVERIFY2(r.out.contains("Table 1"), qPrintable(describe(r)));
    }

    void cliDemo()
    {
        const QString profile = m_dir.filePath("demo-profile.json");
        const Run r = runInstalled(QStringLiteral("magbench-cli"), {"demo", "--out", profile});
        QVERIFY2(r.code == 0 && !r.crashed, qPrintable(describe(r)));
        QVERIFY2(QFileInfo(profile).size() > 0, qPrintable(describe(r)));
    }

    /// The WMM data, found beside the installed program (<bin>/../share/magbench/wmm).
    void cliWmmReference()
    {
        const QString recording = m_dir.filePath("sim.csv");
        const Run sim =
            runInstalled(QStringLiteral("magbench-cli"), {"simulate", "--out", recording});
        QVERIFY2(sim.code == 0, qPrintable(describe(sim)));
        const Run r = runInstalled(QStringLiteral("magbench-cli"),
                                   {"calibrate", recording, "--field", "wmm:45,7,0,2026-06-01"});
        QVERIFY2(!r.crashed && r.out.contains("WMM2025"), qPrintable(describe(r)));
    }

    void guiVersion()
    {
        const Run r = runInstalled(QStringLiteral("magbench"), {"--version"});
        QVERIFY2(r.code == 0, qPrintable(describe(r)));
        QCOMPARE(text(r.out).trimmed(), QStringLiteral("magbench " MAGBENCH_VERSION));
    }

    void guiScreenshot()
    {
        const QString shot = m_dir.filePath("window.png");
        const Run r = runInstalled(QStringLiteral("magbench"),
                                   {"--simulate", "--quit-after", "8", "--screenshot", shot},
                                   {{"QT_QPA_PLATFORM", "offscreen"}});
        QVERIFY2(r.code == 0 && !r.crashed, qPrintable(describe(r)));
        const QImage picture(shot);
        QVERIFY2(!picture.isNull(), qPrintable(describe(r)));
        QVERIFY(picture.width() >= 800 && picture.height() >= 500);
        // A window with text, plots and the coverage map: hundreds of colours, not a blank.
        const int colours = distinctColours(picture);
        QVERIFY2(colours > 200, qPrintable(QString::number(colours)));
    }

    /// Every command of `magbench-cli --help` has its section and an example in the manual,
    /// every option of `magbench --help` its entry.
    void manPages()
    {
        const Run cliHelp = runInstalled(QStringLiteral("magbench-cli"), {"--help"});
        QCOMPARE(cliHelp.code, 0);
        const QString cliMan = manPage(QStringLiteral("magbench-cli"));
        QStringList commands;
        bool inCommands = false;
        for (const QString& line : text(cliHelp.out).split(QLatin1Char('\n'))) {
            if (line.startsWith(QLatin1String("commands:"))) {
                inCommands = true;
                continue;
            }
            const auto m = QRegularExpression(QStringLiteral("^  ([a-z][a-z-]+)  ")).match(line);
            if (inCommands && m.hasMatch())
                commands << m.captured(1);
            else if (inCommands && !line.startsWith(QLatin1String("    ")))
                inCommands = false;
        }
        QVERIFY2(commands.size() >= 14, qPrintable(commands.join(' ')));
        for (const QString& c : commands) {
            QVERIFY2(cliMan.contains(QStringLiteral("\n.SS ") + c + QLatin1Char('\n')),
                     qPrintable("magbench-cli.1 has no section for " + c));
            QVERIFY2(cliMan.contains(QStringLiteral("\nmagbench-cli ") + c),
                     qPrintable("magbench-cli.1 has no example of " + c));
        }

        const Run guiHelp = runInstalled(QStringLiteral("magbench"), {"--help"});
        QCOMPARE(guiHelp.code, 0);
        const QString guiMan = manPage(QStringLiteral("magbench"));
        const auto options =
            QRegularExpression(QStringLiteral("(?:^|[ ,])(--[a-z][a-z-]*)"),
                               QRegularExpression::MultilineOption)
                .globalMatch(text(guiHelp.out));
        int n = 0;
        for (auto it = options; it.hasNext(); ++n) {
            const QString option = it.next().captured(1);
            // An entry: a bold macro line naming it (".B --simulate", ".BR -h \", \" --help").
            const QRegularExpression entry(
                QStringLiteral("^\\.B[IR]? (.* )?") + QRegularExpression::escape(option) +
                    QStringLiteral("( |$)"),
                QRegularExpression::MultilineOption);
            QVERIFY2(entry.match(guiMan).hasMatch(),
                     qPrintable("magbench.1 has no entry for " + option));
        }
        QVERIFY(n >= 10);
    }

    void lintian()
    {
        const Run r = checker(QStringLiteral("lintian"), {m_deb});
        QVERIFY2(r.code == 0, qPrintable(describe(r)));
        // No error and no warning (packaging/README.md says why none is left).
        for (const QString& line : text(r.out).split(QLatin1Char('\n')))
            QVERIFY2(!line.startsWith(QLatin1String("E: ")) && !line.startsWith(QLatin1String("W: ")),
                     qPrintable(line));
    }

    void desktopFileValidate()
    {
        const Run r = checker(QStringLiteral("desktop-file-validate"),
                              {installed("share/applications/" + kAppId + ".desktop")});
        QVERIFY2(r.code == 0 && r.out.isEmpty() && r.err.isEmpty(), qPrintable(describe(r)));
    }

    void appstreamValidate()
    {
        const Run r = checker(QStringLiteral("appstreamcli"),
                              {"validate", "--no-net", "--explain",
                               installed("share/metainfo/" + kAppId + ".metainfo.xml")});
        QVERIFY2(r.code == 0, qPrintable(describe(r)));
        // No error, warning or info; a pedantic note is only counted, never printed, here.
        const QString all = text(r.out + r.err);
        QVERIFY2(!QRegularExpression(QStringLiteral("(^|\\n) *[EWI]: ")).match(all).hasMatch(),
                 qPrintable(all));
        QVERIFY2(all.contains(QLatin1String("Validation was successful")), qPrintable(all));

        // The installed tree as a software centre reads it: metainfo, desktop entry and icon.
        const Run tree = checker(QStringLiteral("appstreamcli"),
                                 {"validate-tree", "--no-net", "--explain", m_root});
        QVERIFY2(tree.code == 0, qPrintable(describe(tree)));
        const QString treeAll = text(tree.out + tree.err);
        QVERIFY2(!QRegularExpression(QStringLiteral("(^|\\n) *[EWI]: ")).match(treeAll).hasMatch(),
                 qPrintable(treeAll));
    }
};

QTEST_GUILESS_MAIN(TestPackage)
#include "tst_package.moc"
