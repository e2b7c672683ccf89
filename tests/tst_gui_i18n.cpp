// The window in Simplified Chinese, read as a user reads it: every menu and action, tab, label,
// button, check box, group box, table header, plot title, axis and legend, and every tooltip
// holds Chinese, or only what rightly stays (units, names, numbers, file and port names); Qt's
// own texts are Chinese too; View → Language remembers the choice, and `magbench --lang` takes
// the languages MagBench speaks and refuses the others.
#include "GuiTestSupport.h"
#include "TestSupport.h"

#include "BenchSettings.h"
#include "ConnectionPanel.h"
#include "LivePlot.h"
#include "VerdictBanner.h"
#include "ExportDialog.h"
#include "HelpDialog.h"
#include "MainWindow.h"

#include "io/Language.h"

#include <QAbstractButton>
#include <QAction>
#include <QChart>
#include <QChartView>
#include <QDialogButtonBox>
#include <QDir>
#include <QGroupBox>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QLegendMarker>
#include <QMenu>
#include <QMenuBar>
#include <QProcessEnvironment>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextDocumentFragment>
#include <QToolBar>

using namespace magbench;
using guitest::Bench;

namespace {

/// What rightly stays Latin in a Chinese window, word by word (a text with a Chinese character
/// is never looked into): units, names of things, abbreviations the glossary keeps.
const QStringList kAllowedWords = {"nT",      "µT",  "mG",  "MagBench", "WMM",
                                   "WMM2025", "RMS", "BIC", "English"};

/// File names, port names and paths, numbers (with their units' symbols), keys.
const QRegularExpression kAllowedPatterns(
    QStringLiteral("(/[\\w./+-]+)"                                              // a path, a port
                   "|\\b[\\w-]+\\.(csv|json|pdf|bin|param|params|h|png|txt)\\b" // a file
                   "|\\bCOM\\d+\\b"                                             // a Windows port
                   "|[-+−±]?\\d[\\d.,  ]*"),                                    // a number
    QRegularExpression::UseUnicodePropertiesOption);

bool hasChinese(const QString& text)
{
    for (const QChar c : text) {
        if (c.unicode() >= 0x4E00 && c.unicode() <= 0x9FFF)
            return true;
    }
    return false;
}

/// The text as a user reads it: HTML as its plain text, without accelerator marks.
QString readable(QString text)
{
    if (Qt::mightBeRichText(text))
        text = QTextDocumentFragment::fromHtml(text).toPlainText();
    text.replace(QStringLiteral("&&"), QStringLiteral("\x01"));
    text.remove(QLatin1Char('&'));
    text.replace(QStringLiteral("\x01"), QStringLiteral("&"));
    return text;
}

/// Latin words of two letters or more, left when the allowed words and patterns are taken out;
/// none for a text with a Chinese character.
QStringList untranslatedWords(const QString& text)
{
    QString t = readable(text);
    if (hasChinese(t))
        return {};
    t.replace(kAllowedPatterns, QStringLiteral(" "));
    QStringList words;
    static const QRegularExpression word(QStringLiteral("[A-Za-z]{2,}"));
    for (auto it = word.globalMatch(t); it.hasNext();) {
        const QString w = it.next().captured();
        if (!kAllowedWords.contains(w))
            words << w;
    }
    return words;
}

/// Every text a user reads on what is shown, each with where it is.
struct Reader
{
    QStringList offenders;
    QSet<QString> seen;

    void read(const QString& where, const QString& text)
    {
        if (text.trimmed().isEmpty())
            return;
        const QString key = where + QChar(0) + text;
        if (seen.contains(key))
            return;
        seen.insert(key);
        if (!untranslatedWords(text).isEmpty())
            offenders << QStringLiteral("%1: \"%2\"").arg(where, readable(text).simplified());
    }

    /// A widget by its class and name, under the nearest of the window's own widgets.
    static QString name(const QObject* o)
    {
        QString n = QString::fromLatin1(o->metaObject()->className());
        if (!o->objectName().isEmpty())
            n += QLatin1Char(' ') + o->objectName();
        for (const QObject* p = o->parent(); p; p = p->parent()) {
            const QString owner = QString::fromLatin1(p->metaObject()->className());
            if (owner.startsWith(QLatin1String("magbench::")))
                return owner.mid(10) + QStringLiteral(" › ") + n;
        }
        return n;
    }

    void readMenu(const QString& path, QMenu* menu)
    {
        read(path + QStringLiteral(" (menu)"), menu->title());
        read(path + QStringLiteral(" (menu tooltip)"), menu->toolTip());
        for (QAction* a : menu->actions()) {
            if (a->isSeparator())
                continue;
            if (a->menu()) {
                readMenu(path + QStringLiteral(" → ") + readable(a->text()), a->menu());
                continue;
            }
            read(path + QStringLiteral(" → action"), a->text());
            read(path + QStringLiteral(" → action tooltip"), a->toolTip());
        }
    }

    void readMenuBar(QMenuBar* bar)
    {
        for (QAction* a : bar->actions()) {
            if (a->menu())
                readMenu(readable(a->text()), a->menu());
        }
    }

    void readChart(const QString& where, QChart* chart)
    {
        read(where + QStringLiteral(" title"), chart->title());
        for (QAbstractAxis* axis : chart->axes())
            read(where + QStringLiteral(" axis"), axis->titleText());
        if (chart->legend()->isVisible()) {
            for (QLegendMarker* m : chart->legend()->markers()) {
                if (m->isVisible())
                    read(where + QStringLiteral(" legend"), m->label());
            }
        }
    }

    /// The visible widgets under root (and root): texts, titles, headers, charts, tooltips.
    void readWidgets(QWidget* root)
    {
        QList<QWidget*> all = root->findChildren<QWidget*>();
        all.prepend(root);
        for (QWidget* w : all) {
            if (!w->isVisible())
                continue;
            const QString where = name(w);
            if (w->isWindow())
                read(where + QStringLiteral(" window title"), w->windowTitle());
            read(where + QStringLiteral(" tooltip"), w->toolTip());
            if (auto* l = qobject_cast<QLabel*>(w))
                read(where, l->text());
            else if (auto* b = qobject_cast<QAbstractButton*>(w))
                read(where, b->text());
            else if (auto* g = qobject_cast<QGroupBox*>(w))
                read(where + QStringLiteral(" title"), g->title());
            if (auto* tabs = qobject_cast<QTabWidget*>(w)) {
                for (int i = 0; i < tabs->count(); ++i) {
                    read(where + QStringLiteral(" tab"), tabs->tabText(i));
                    read(where + QStringLiteral(" tab tooltip"), tabs->tabToolTip(i));
                }
            }
            if (auto* table = qobject_cast<QTableWidget*>(w)) {
                for (int c = 0; c < table->columnCount(); ++c) {
                    if (QTableWidgetItem* h = table->horizontalHeaderItem(c);
                        h && !table->horizontalHeader()->isSectionHidden(c)) {
                        read(where + QStringLiteral(" header"), h->text());
                        read(where + QStringLiteral(" header tooltip"), h->toolTip());
                    }
                }
            }
            if (auto* view = qobject_cast<QChartView*>(w))
                readChart(name(view->parentWidget()), view->chart());
            if (auto* bar = qobject_cast<QToolBar*>(w)) {
                for (QAction* a : bar->actions())
                    read(where + QStringLiteral(" action tooltip"), a->toolTip());
            }
        }
    }

    /// The window as it stands, each tab of the plots brought to the front in turn.
    void readWindow(MainWindow& window)
    {
        readMenuBar(window.menuBar());
        auto* tabs = window.findChild<QTabWidget*>();
        const int was = tabs->currentIndex();
        for (int i = 0; i < tabs->count(); ++i) {
            tabs->setCurrentIndex(i);
            QTest::qWait(80); // laid out and refreshed, as a user would see it
            readWidgets(&window);
        }
        tabs->setCurrentIndex(was);
    }
};

QString report(const QStringList& offenders)
{
    return QStringLiteral("%1 text(s) with Latin words and no Chinese:\n  ").arg(offenders.size()) +
           offenders.join(QStringLiteral("\n  "));
}

/// The program run with its own settings (nothing remembered) and a language of the system's
/// that is not Chinese, so that only --lang chooses.
QProcessEnvironment programEnvironment(const QTemporaryDir& config)
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_CONFIG_HOME", config.path());
    env.insert("LANG", "C.UTF-8");
    env.remove("LANGUAGE");
    env.remove("LC_ALL");
    env.remove("LC_MESSAGES");
    env.insert("QT_QPA_PLATFORM", "offscreen");
    return env;
}

} // namespace

class TestGuiI18n : public QObject
{
    Q_OBJECT

    QTemporaryDir m_data;

private Q_SLOTS:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName("MagBenchTestI18n");
        QCoreApplication::setApplicationName("tst_gui_i18n");
        qputenv("XDG_DATA_HOME", m_data.path().toUtf8());
        QString error;
        QVERIFY2(language::install(QStringLiteral("zh_CN"), &error), qPrintable(error));
        QCOMPARE(language::current(), QStringLiteral("zh_CN"));
    }

    void cleanupTestCase() { language::install(QStringLiteral("en")); }

    void init() { guitest::freshSettings(); }

    void theCheckerKnowsWhatStays()
    {
        // The rules themselves: Chinese passes, whatever else is in it; units, names, numbers,
        // files and ports pass alone; an English word does not.
        QVERIFY(untranslatedWords(QStringLiteral("保存校准文件(&S)…")).isEmpty());
        QVERIFY(untranslatedWords(QStringLiteral("通过 — paper 9，残差 3.2 nT")).isEmpty());
        QVERIFY(untranslatedWords(QStringLiteral("µT")).isEmpty());
        QVERIFY(untranslatedWords(QStringLiteral("RMS (nT)")).isEmpty());
        QVERIFY(untranslatedWords(QStringLiteral("/dev/ttyUSB0 · 9 600")).isEmpty());
        QVERIFY(untranslatedWords(QStringLiteral("SN-8_2026-12-18.json")).isEmpty());
        QVERIFY(untranslatedWords(QStringLiteral("<b>MagBench</b> 1.0")).isEmpty());
        QCOMPARE(untranslatedWords(QStringLiteral("&Save profile…")),
                 QStringList({"Save", "profile"}));
        QCOMPARE(untranslatedWords(QStringLiteral("<i>Not connected.</i>")),
                 QStringList({"Not", "connected"}));
    }

    void qtsOwnTextsAreChinese()
    {
        // Qt's catalogue is loaded: its standard buttons speak Chinese too.
        QDialogButtonBox box(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
        QCOMPARE(box.button(QDialogButtonBox::Cancel)->text(), QStringLiteral("取消"));
        QVERIFY(hasChinese(box.button(QDialogButtonBox::Ok)->text()));
    }

    void theWindowBeforeAnythingIsConnected()
    {
        Bench b;
        QTest::qWait(100);
        Reader r;
        r.readWindow(b.window);
        QVERIFY2(r.seen.size() > 60, qPrintable(QString::number(r.seen.size())));
        QVERIFY2(r.offenders.isEmpty(), qPrintable(report(r.offenders)));
        // The titles of the tabs are Chinese, and --tab still finds them by their English one.
        QVERIFY(b.window.tabTitles().contains(QStringLiteral("拟合结果")));
        QVERIFY(b.window.showTab(QStringLiteral("Fit result")));
        QVERIFY(b.window.showTab(QStringLiteral("拟合结果")));
    }

    void theWindowAtAPass()
    {
        // Connected, collected, fitted and passed: the banner, the gates, the fit result, the
        // legends with their figures.
        Bench b(QSize(1024, 640));
        guitest::collectToPass(b);
        QTest::qWait(1200); // the shake legend's figures, drawn once a second
        Reader r;
        r.readWindow(b.window);
        QVERIFY2(r.offenders.isEmpty(), qPrintable(report(r.offenders)));
        // The model and the wire format said in Chinese beside their names, and the shake
        // ratio as a plain number (it read "1/1.06e+03").
        const QString banner = b.window.verdictBanner()->text();
        QVERIFY2(banner.contains("（论文九参数模型）") || banner.contains("（偏置与各轴比例）") ||
                     banner.contains("（十二参数仿射）") || banner.contains("（仅硬铁偏置）"),
                 qPrintable(banner));
        QVERIFY2(b.window.connectionPanel()->summary().contains("固件"),
                 qPrintable(b.window.connectionPanel()->summary()));
        QVERIFY(!b.window.shakePlot()->seriesName(1).contains("e+"));
    }

    void theDialogs()
    {
        Bench b;
        Reader r;
        for (HelpDialog::Page page :
             {HelpDialog::Guide, HelpDialog::Gates, HelpDialog::Shortcuts, HelpDialog::About}) {
            HelpDialog help(&b.window, page, &b.window);
            help.show();
            QVERIFY(QTest::qWaitForWindowExposed(&help));
            r.readWidgets(&help);
        }
        {
            ExportDialog exportDialog(QDir::temp().filePath("SN-8_2026-12-18"), &b.window);
            exportDialog.show();
            QVERIFY(QTest::qWaitForWindowExposed(&exportDialog));
            r.readWidgets(&exportDialog);
            guitest::shoot(exportDialog, "zh-export.png");
        }
        {
            BenchSettingsDialog settings(b.window.benchSettings(), &b.window);
            settings.show();
            QVERIFY(QTest::qWaitForWindowExposed(&settings));
            r.readWidgets(&settings);
            guitest::shoot(settings, "zh-bench-settings.png");
        }
        QVERIFY2(r.offenders.isEmpty(), qPrintable(report(r.offenders)));
    }

    void theLanguageMenuRemembersTheChoice()
    {
        Bench b;
        auto* english = b.window.findChild<QAction*>("actionLanguage_en");
        auto* chinese = b.window.findChild<QAction*>("actionLanguage_zh_CN");
        QVERIFY(english && chinese);
        QCOMPARE(english->text(), QStringLiteral("English"));
        QCOMPARE(chinese->text(), QStringLiteral("简体中文"));
        // The language in use is the one checked.
        QVERIFY(chinese->isChecked());
        QVERIFY(!english->isChecked());
        QVERIFY(!QSettings().contains("view/language"));

        english->trigger();
        QCOMPARE(QSettings().value("view/language").toString(), QStringLiteral("en"));
        QVERIFY(english->isChecked());
        QVERIFY(!chinese->isChecked());
        // Said in the language of now, for the next start.
        QVERIFY2(hasChinese(b.window.statusBar()->currentMessage()) &&
                     b.window.statusBar()->currentMessage().contains("English"),
                 qPrintable(b.window.statusBar()->currentMessage()));

        chinese->trigger();
        QCOMPARE(QSettings().value("view/language").toString(), QStringLiteral("zh_CN"));
        QVERIFY(chinese->isChecked());
        QVERIFY(!english->isChecked());
        // A window built after it checks what is remembered and in use.
        Bench again;
        QVERIFY(again.window.findChild<QAction*>("actionLanguage_zh_CN")->isChecked());
    }

    void langOnTheCommandLine()
    {
        QTemporaryDir config;
        const QProcessEnvironment env = programEnvironment(config);
        const QString gui = QStringLiteral(MAGBENCH_GUI);
        for (const char* lang : {"zh_CN", "zh-CN", "en"}) {
            const auto r = testsupport::run(gui, {"--lang", lang, "--version"}, env);
            QVERIFY(!r.crashed);
            QVERIFY2(r.code == 0, r.err.constData());
            QVERIFY2(r.out.startsWith("magbench "), r.out.constData());
        }
        for (const QStringList& args :
             {QStringList{"--lang", "fr", "--version"}, QStringList{"--lang=klingon", "--help"},
              QStringList{"--version", "--lang"}}) {
            const auto r = testsupport::run(gui, args, env);
            QVERIFY(!r.crashed);
            QCOMPARE(r.code, 2);
            const QString err = QString::fromUtf8(r.err);
            QVERIFY2(err.contains("--lang") && err.contains("en, zh_CN"), qPrintable(err));
        }
        // The window in Chinese finds a tab by its English title, and pictures it.
        const QString shot = QDir(config.path()).filePath("zh-fit.png");
        const auto ok = testsupport::run(gui,
                                         {"--lang", "zh_CN", "--tab", "Fit result", "--quit-after",
                                          "1", "--size", "1024x640", "--screenshot", shot},
                                         env);
        QVERIFY2(ok.code == 0, ok.err.constData());
        QCOMPARE(QImage(shot).size(), QSize(1024, 640));
        // An unknown tab is said with the titles the window shows: Chinese ones.
        const auto bad = testsupport::run(
            gui, {"--lang", "zh_CN", "--tab", "No such tab", "--quit-after", "5"}, env);
        QCOMPARE(bad.code, 2);
        QVERIFY2(QString::fromUtf8(bad.err).contains(QStringLiteral("拟合结果")),
                 bad.err.constData());
    }
};

QTEST_MAIN(TestGuiI18n)
#include "tst_gui_i18n.moc"
