// The Simplified Chinese catalogues are complete and current, and no user-visible text escapes
// them: every message translated (no unfinished, empty or vanished one), the same placeholders
// and accelerators in each translation as in its source, each .ts exactly what lupdate finds in
// its part's sources today, and no prose string literal in the sources left unmarked (neither
// inside tr()/translate()/QT_TR_NOOP/QT_TRANSLATE_NOOP nor carrying `// notr` on its line).
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

namespace {

const QString kSource = QStringLiteral(MAGBENCH_SOURCE_DIR);

/// Each catalogue and the source folders lupdate reads for it.
struct Part
{
    const char* name;
    QStringList dirs;
};

QList<Part> parts()
{
    return {{"core", {"core"}},
            {"ui", {"ui"}},
            {"report", {"report"}},
            {"cli", {"app/cli"}},
            {"gui", {"app/gui"}}};
}

QString tsPath(const char* part)
{
    return kSource + QStringLiteral("/resources/translations/magbench_%1_zh_CN.ts").arg(part);
}

struct Message
{
    QString context, source, comment;
    QStringList translations; // one, or the numerus forms
    QString type;             // "", "unfinished", "vanished", "obsolete"
    bool numerus = false;
    QString key() const { return context + QChar(0) + source + QChar(0) + comment; }
};

QList<Message> readTs(const QString& path, QString* error)
{
    QList<Message> out;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("cannot open %1").arg(path);
        return out;
    }
    QXmlStreamReader xml(&f);
    QString context;
    Message m;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        const auto name = xml.name();
        if (name == QLatin1String("name")) {
            context = xml.readElementText();
        } else if (name == QLatin1String("message")) {
            m = Message{};
            m.context = context;
            m.numerus = xml.attributes().value("numerus") == QLatin1String("yes");
        } else if (name == QLatin1String("source")) {
            m.source = xml.readElementText();
        } else if (name == QLatin1String("comment")) {
            m.comment = xml.readElementText();
        } else if (name == QLatin1String("translation")) {
            m.type = xml.attributes().value("type").toString();
            if (m.numerus) {
                while (xml.readNextStartElement())
                    m.translations << xml.readElementText();
            } else {
                m.translations << xml.readElementText();
            }
            out << m;
        }
    }
    if (xml.hasError())
        *error =
            QStringLiteral("%1: %2 at line %3").arg(path, xml.errorString()).arg(xml.lineNumber());
    return out;
}

/// %1…%99, %L1, %n: each as often in the translation as in the source.
QStringList placeholders(const QString& s)
{
    static const QRegularExpression re(QStringLiteral("%L?\\d{1,2}|%n"));
    QStringList found;
    for (auto it = re.globalMatch(s); it.hasNext();)
        found << it.next().captured();
    found.sort();
    return found;
}

/// A menu accelerator: "&" before a letter or digit ("&&" is a literal ampersand).
bool hasAccelerator(const QString& s)
{
    static const QRegularExpression re(QStringLiteral("(^|[^&])&[A-Za-z0-9]"));
    return re.match(s).hasMatch();
}

// --- the scanner of unmarked literals ---------------------------------------------------------

struct Literal
{
    int line = 0;     // where the run of adjacent literals starts
    int lastLine = 0; // where it ends
    QString text;     // the run's pieces, joined
    bool marked = false;
};

bool isIdentChar(QChar c)
{
    return c.isLetterOrNumber() || c == QLatin1Char('_');
}

/// The string literals of C++ source `src`, adjacent pieces joined, each told whether it stands
/// inside the parentheses of a translation call. Lines holding `// notr` are returned in *notr.
QList<Literal> literals(const QString& src, QSet<int>* notr)
{
    static const QSet<QString> calls{
        "tr",           "translate",           "QT_TR_NOOP",         "QT_TRANSLATE_NOOP",
        "QT_TR_N_NOOP", "QT_TRANSLATE_N_NOOP", "QT_TRANSLATE_NOOP3", "qtTrId"};
    QList<Literal> out;
    QList<bool> parens; // for each open '(': is it a translation call's?
    int line = 1;
    bool lineStart = true;
    QString lastIdent;
    int lastLiteralEnd = -2; // index in out of a literal that only whitespace/comments follow
    const int n = src.size();
    auto inTr = [&parens] { return parens.contains(true); };
    for (int i = 0; i < n;) {
        const QChar c = src[i];
        if (c == QLatin1Char('\n')) {
            ++line;
            lineStart = true;
            ++i;
            continue;
        }
        if (c.isSpace()) {
            ++i;
            continue;
        }
        if (lineStart && c == QLatin1Char('#')) { // preprocessor line (with continuations)
            while (i < n && !(src[i] == QLatin1Char('\n') && src[i - 1] != QLatin1Char('\\')))
                ++i;
            continue;
        }
        lineStart = false;
        if (src.mid(i, 2) == QLatin1String("//")) {
            const int end = src.indexOf(QLatin1Char('\n'), i);
            const QString comment = src.mid(i, end < 0 ? -1 : end - i);
            if (comment.contains(QLatin1String("notr")))
                notr->insert(line);
            i = end < 0 ? n : end;
            continue;
        }
        if (src.mid(i, 2) == QLatin1String("/*")) {
            const int end = src.indexOf(QLatin1String("*/"), i + 2);
            const int stop = end < 0 ? n : end + 2;
            line += src.mid(i, stop - i).count(QLatin1Char('\n'));
            i = stop;
            continue;
        }
        if (c == QLatin1Char('\'')) { // a character literal
            ++i;
            while (i < n && src[i] != QLatin1Char('\'')) {
                if (src[i] == QLatin1Char('\\'))
                    ++i;
                ++i;
            }
            ++i;
            lastLiteralEnd = -2;
            continue;
        }
        if (c == QLatin1Char('"') ||
            (c == QLatin1Char('R') && i + 1 < n && src[i + 1] == QLatin1Char('"'))) {
            QString text;
            const int startLine = line;
            if (c == QLatin1Char('R')) { // R"delim( … )delim"
                const int open = src.indexOf(QLatin1Char('('), i + 2);
                const QString delim = src.mid(i + 2, open - i - 2);
                const QString close = QLatin1Char(')') + delim + QLatin1Char('"');
                const int end = src.indexOf(close, open);
                text = src.mid(open + 1, end - open - 1);
                line += text.count(QLatin1Char('\n'));
                i = end + close.size();
            } else {
                ++i;
                while (i < n && src[i] != QLatin1Char('"')) {
                    if (src[i] == QLatin1Char('\\') && i + 1 < n) {
                        text += src[i + 1] == QLatin1Char('n') ? QStringLiteral(" ") : QString();
                        i += 2;
                        continue;
                    }
                    if (src[i] == QLatin1Char('\n'))
                        ++line;
                    text += src[i++];
                }
                ++i;
            }
            if (lastLiteralEnd >= 0 && lastLiteralEnd == out.size() - 1) {
                out.last().text += text;
                out.last().lastLine = line;
            } else {
                out << Literal{startLine, line, text, inTr()};
            }
            lastLiteralEnd = out.size() - 1;
            lastIdent.clear();
            continue;
        }
        lastLiteralEnd = -2;
        if (isIdentChar(c)) {
            int j = i;
            while (j < n && isIdentChar(src[j]))
                ++j;
            lastIdent = src.mid(i, j - i);
            // A literal's prefix (u8"", L"", u"") keeps the run going.
            i = j;
            continue;
        }
        if (c == QLatin1Char('(')) {
            parens << calls.contains(lastIdent);
        } else if (c == QLatin1Char(')')) {
            if (!parens.isEmpty())
                parens.removeLast();
        }
        lastIdent.clear();
        ++i;
    }
    return out;
}

/// Words a person reads: two words of two letters or more with a space between.
bool isProse(const QString& s)
{
    static const QRegularExpression re(QStringLiteral("[A-Za-z]{2,}[ ]+[A-Za-z]{2,}"));
    return re.match(s).hasMatch();
}

QStringList sourceFiles(const QStringList& dirs)
{
    QStringList files;
    for (const QString& d : dirs) {
        QDirIterator it(kSource + QLatin1Char('/') + d, {"*.cpp", "*.h"}, QDir::Files,
                        QDirIterator::Subdirectories);
        while (it.hasNext())
            files << it.next();
    }
    files.sort();
    return files;
}

} // namespace

class TestTranslations : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void everyMessageIsTranslated_data();
    void everyMessageIsTranslated();
    void oneTranslationPerText();
    void catalogueIsWhatLupdateFinds_data();
    void catalogueIsWhatLupdateFinds();
    void noProseLiteralIsUnmarked_data();
    void noProseLiteralIsUnmarked();
    void theScannerFindsWhatItShould();
};

void TestTranslations::everyMessageIsTranslated_data()
{
    QTest::addColumn<QString>("path");
    for (const Part& p : parts())
        QTest::newRow(p.name) << tsPath(p.name);
}

void TestTranslations::everyMessageIsTranslated()
{
    QFETCH(QString, path);
    QString error;
    const QList<Message> messages = readTs(path, &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QStringList problems;
    int finished = 0;
    for (const Message& m : messages) {
        const QString where = m.context + QStringLiteral(": \"") + m.source.left(70) + '"';
        if (m.type == QLatin1String("unfinished")) {
            problems << QStringLiteral("unfinished  ") + where;
            continue;
        }
        if (!m.type.isEmpty()) {
            problems << m.type + QStringLiteral("  ") + where;
            continue;
        }
        bool ok = !m.translations.isEmpty();
        for (const QString& t : m.translations) {
            if (t.trimmed().isEmpty()) {
                problems << QStringLiteral("empty  ") + where;
                ok = false;
            } else if (placeholders(t) != placeholders(m.source) &&
                       !(m.numerus && placeholders(t + "%n") == placeholders(m.source))) {
                problems << QStringLiteral("placeholders %1 against %2  ")
                                    .arg(placeholders(t).join(','),
                                         placeholders(m.source).join(',')) +
                                where;
                ok = false;
            } else if (hasAccelerator(m.source) && !hasAccelerator(t)) {
                problems << QStringLiteral("accelerator lost  ") + where;
                ok = false;
            }
        }
        finished += ok ? 1 : 0;
    }
    qInfo("%s: %lld messages, %d finished", qPrintable(QFileInfo(path).fileName()),
          static_cast<long long>(messages.size()), finished);
    QVERIFY2(
        problems.isEmpty(),
        qPrintable(
            QStringLiteral("%1 of %2 messages:\n  ").arg(problems.size()).arg(messages.size()) +
            problems.join(QStringLiteral("\n  "))));
}

void TestTranslations::oneTranslationPerText()
{
    // One term per concept: a text of two words or more (with the same disambiguation) reads the
    // same in every catalogue. A single word may rightly differ with its place (a column title
    // against a trace's name).
    QHash<QString, QSet<QString>> seen;
    for (const Part& p : parts()) {
        QString error;
        for (const Message& m : readTs(tsPath(p.name), &error)) {
            if (isProse(m.source) || m.source.trimmed().contains(QLatin1Char(' ')))
                seen[m.source + QStringLiteral("  [") + m.comment + ']']
                    << m.translations.join('|');
        }
        QVERIFY2(error.isEmpty(), qPrintable(error));
    }
    QStringList differing;
    for (auto it = seen.cbegin(); it != seen.cend(); ++it) {
        if (it.value().size() > 1)
            differing << it.key() + QStringLiteral(" → ") +
                             QStringList(it.value().values()).join(" / ");
    }
    QVERIFY2(differing.isEmpty(), qPrintable(QStringLiteral("translated differently:\n  ") +
                                             differing.join(QStringLiteral("\n  "))));
}

void TestTranslations::catalogueIsWhatLupdateFinds_data()
{
    QTest::addColumn<QString>("part");
    QTest::addColumn<QStringList>("dirs");
    for (const Part& p : parts())
        QTest::newRow(p.name) << QString::fromLatin1(p.name) << p.dirs;
}

void TestTranslations::catalogueIsWhatLupdateFinds()
{
    QFETCH(QString, part);
    QFETCH(QStringList, dirs);
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    const QString committed = tsPath(qPrintable(part));
    const QString fresh = tmp.filePath(QFileInfo(committed).fileName());
    QVERIFY(QFile::copy(committed, fresh));
    QFile::setPermissions(fresh, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    QProcess lupdate;
    lupdate.setWorkingDirectory(kSource);
    QStringList args{"-locations", "none", "-no-obsolete", "-target-language", "zh_CN"};
    args << dirs << "-ts" << fresh;
    lupdate.start(QStringLiteral(MAGBENCH_LUPDATE), args);
    QVERIFY2(lupdate.waitForFinished(120000), "lupdate did not finish");
    const QString said =
        QString::fromUtf8(lupdate.readAllStandardOutput() + lupdate.readAllStandardError());
    QCOMPARE(lupdate.exitCode(), 0);
    // "Found N source text(s) (M new and K already existing)": lupdate's own count.
    const auto found = QRegularExpression(QStringLiteral("Found (\\d+) source text")).match(said);
    QVERIFY2(found.hasMatch(), qPrintable(said));
    QString error;
    const QList<Message> now = readTs(fresh, &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    const QList<Message> before = readTs(committed, &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QSet<QString> beforeKeys, nowKeys;
    for (const Message& m : before)
        beforeKeys << m.key();
    QStringList problems;
    for (const Message& m : now) {
        nowKeys << m.key();
        if (!beforeKeys.contains(m.key()))
            problems << QStringLiteral("not in the .ts  %1: \"%2\"").arg(m.context, m.source);
    }
    for (const Message& m : before) {
        if (!nowKeys.contains(m.key()))
            problems
                << QStringLiteral("no longer in the sources  %1: \"%2\"").arg(m.context, m.source);
    }
    qInfo("%s: lupdate finds %s source texts; the .ts holds %lld", qPrintable(part),
          qPrintable(found.captured(1)), static_cast<long long>(before.size()));
    QVERIFY2(problems.isEmpty(),
             qPrintable(QStringLiteral("the .ts is stale (cmake --build build --target "
                                       "update_translations, then translate):\n  ") +
                        problems.join(QStringLiteral("\n  "))));
    QCOMPARE(found.captured(1).toInt(), static_cast<int>(before.size()));
}

void TestTranslations::noProseLiteralIsUnmarked_data()
{
    QTest::addColumn<QStringList>("dirs");
    for (const Part& p : parts())
        QTest::newRow(p.name) << p.dirs;
}

void TestTranslations::noProseLiteralIsUnmarked()
{
    QFETCH(QStringList, dirs);
    QStringList offenders;
    int marked = 0, exempt = 0;
    for (const QString& path : sourceFiles(dirs)) {
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QSet<int> notr;
        const QList<Literal> found = literals(QString::fromUtf8(f.readAll()), &notr);
        for (const Literal& l : found) {
            if (!isProse(l.text))
                continue;
            if (l.marked) {
                ++marked;
                continue;
            }
            bool isExempt = false;
            for (int line = l.line; line <= l.lastLine && !isExempt; ++line)
                isExempt = notr.contains(line);
            if (isExempt) {
                ++exempt;
                continue;
            }
            offenders << QStringLiteral("%1:%2: \"%3\"")
                             .arg(QDir(kSource).relativeFilePath(path))
                             .arg(l.line)
                             .arg(l.text.left(80));
        }
    }
    qInfo("%s: %d prose literals marked, %d exempt (// notr), %lld unmarked",
          qPrintable(dirs.join(',')), marked, exempt, static_cast<long long>(offenders.size()));
    QVERIFY2(offenders.isEmpty(),
             qPrintable(QStringLiteral("%1 prose literals neither marked for translation nor "
                                       "// notr:\n  ")
                            .arg(offenders.size()) +
                        offenders.join(QStringLiteral("\n  "))));
}

void TestTranslations::theScannerFindsWhatItShould()
{
    const QString src = QStringLiteral(
        "#include \"some header file\"\n"
        "auto a = tr(\"the sensor is \"\n"
        "            \"turning\").arg(QStringLiteral(\"not marked here\"));\n"
        "auto b = QCoreApplication::translate(\"ctx\", \"marked as well\");\n"
        "auto c = QStringLiteral(\"goes into a file\"); // notr\n"
        "/* \"in a comment\" */ auto d = \"left unmarked\"\n"
        "    \"across two lines\";\n"
        "char e = '\"'; auto f = \"one\"; auto g = QT_TRANSLATE_NOOP(\"x\", \"a noop text\");\n");
    QSet<int> notr;
    const QList<Literal> found = literals(src, &notr);
    QStringList unmarked, marked;
    for (const Literal& l : found) {
        if (isProse(l.text) && !(l.marked || notr.contains(l.line)))
            unmarked << l.text;
        else if (l.marked)
            marked << l.text;
    }
    QCOMPARE(unmarked, QStringList({"not marked here", "left unmarkedacross two lines"}));
    QVERIFY(marked.contains("the sensor is turning"));
    QVERIFY(marked.contains("marked as well"));
    QVERIFY(marked.contains("a noop text"));
    QCOMPARE(notr, QSet<int>({5}));
}

QTEST_GUILESS_MAIN(TestTranslations)
#include "tst_translations.moc"
