#include "Language.h"

#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QLocale>
#include <QRegularExpression>
#include <QTranslator>

#include <algorithm>
#include <memory>
#include <vector>

namespace magbench::language {

namespace {

QString& installed()
{
    static QString language = QStringLiteral("en");
    return language;
}

std::vector<std::unique_ptr<QTranslator>>& translators()
{
    static std::vector<std::unique_ptr<QTranslator>> list;
    return list;
}

} // namespace

QStringList available()
{
    return {QStringLiteral("en"), QStringLiteral("zh_CN")};
}

QString normalise(const QString& name)
{
    QString n = name.trimmed().toLower();
    n = n.left(n.indexOf(QLatin1Char('.')) < 0 ? n.size() : n.indexOf(QLatin1Char('.')));
    n.replace(QLatin1Char('-'), QLatin1Char('_'));
    if (n == QLatin1String("c") || n == QLatin1String("posix") || n == QLatin1String("en") ||
        n.startsWith(QLatin1String("en_")))
        return QStringLiteral("en");
    // Simplified Chinese: zh, zh_CN, zh_SG, zh_Hans…; not Traditional (zh_TW, zh_HK, zh_Hant).
    if (n == QLatin1String("zh") || n == QLatin1String("zh_cn") || n == QLatin1String("zh_sg") ||
        n.startsWith(QLatin1String("zh_hans")))
        return QStringLiteral("zh_CN");
    return {};
}

QString choose(const QString& requested, const QString& remembered)
{
    if (!requested.isEmpty())
        return requested;
    if (!remembered.isEmpty())
        return remembered;
    for (const QString& ui : QLocale::system().uiLanguages()) {
        const QString n = normalise(ui);
        if (!n.isEmpty())
            return n;
    }
    return QStringLiteral("en");
}

QString nativeName(const QString& language)
{
    return language == QLatin1String("zh_CN") ? QStringLiteral("简体中文")
                                              : QStringLiteral("English");
}

namespace {

void uninstall()
{
    for (const auto& t : translators())
        QCoreApplication::removeTranslator(t.get());
    translators().clear();
    installed() = QStringLiteral("en");
}

} // namespace

bool install(const QString& language, QString* error)
{
    uninstall();
    if (language == QLatin1String("en"))
        return true;
    const QStringList ours = QDir(QStringLiteral(":/i18n"))
                                 .entryList({QStringLiteral("magbench_*_") + language + ".qm"});
    if (ours.isEmpty()) {
        if (error)
            *error = QCoreApplication::translate(
                         "language", "no MagBench translation for \"%1\" in this program")
                         .arg(language);
        return false;
    }
    for (const QString& file : ours) {
        auto t = std::make_unique<QTranslator>();
        if (!t->load(QStringLiteral(":/i18n/") + file)) {
            if (error)
                *error = QCoreApplication::translate("language", "the translation %1 does not load")
                             .arg(file);
            uninstall(); // all of a language or none: English, not half of each
            return false;
        }
        QCoreApplication::installTranslator(t.get());
        translators().push_back(std::move(t));
    }
    // Qt's own (standard buttons and dialogs), from the system's Qt translations
    // (qt6-translations-l10n); without it those stay English.
    auto qt = std::make_unique<QTranslator>();
    if (qt->load(QStringLiteral("qt_") + language,
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(qt.get());
        translators().push_back(std::move(qt));
    }
    installed() = language;
    return true;
}

QString current()
{
    return installed();
}

Text Text::of(const char* context, const char* source)
{
    return {QCoreApplication::translate(context, source), QString::fromUtf8(source)};
}

Text join(const std::vector<Text>& texts, const QString& separator)
{
    QStringList shown, english;
    for (const Text& t : texts) {
        shown << t.shown;
        english << t.english;
    }
    return {shown.join(separator), english.join(separator)};
}

QString text(const char* context, const char* source, bool english)
{
    return english ? QString::fromUtf8(source) : QCoreApplication::translate(context, source);
}

QString shownFromEnglish(const char* context, const QString& english,
                         std::initializer_list<const char*> sources)
{
    static const QRegularExpression placeholder(QStringLiteral("%(\\d+)"));
    for (const char* source : sources) {
        const QString s = QString::fromUtf8(source);
        // The source as a pattern: its text literally, each %N any text.
        QString pattern = QStringLiteral("^");
        std::vector<int> numbers;
        qsizetype at = 0;
        for (auto it = placeholder.globalMatch(s); it.hasNext();) {
            const auto m = it.next();
            pattern += QRegularExpression::escape(s.mid(at, m.capturedStart() - at)) +
                       QStringLiteral("(.*?)");
            numbers.push_back(m.captured(1).toInt());
            at = m.capturedEnd();
        }
        pattern += QRegularExpression::escape(s.mid(at)) + QLatin1Char('$');
        const auto m = QRegularExpression(pattern, QRegularExpression::DotMatchesEverythingOption)
                           .match(english);
        if (!m.hasMatch())
            continue;
        // The translation with each %N replaced once, left to right (a value holding "%1" stays).
        const QString translated = QCoreApplication::translate(context, source);
        QString out;
        at = 0;
        for (auto it = placeholder.globalMatch(translated); it.hasNext();) {
            const auto p = it.next();
            out += translated.mid(at, p.capturedStart() - at);
            const int n = p.captured(1).toInt();
            const auto k = std::find(numbers.begin(), numbers.end(), n);
            out += k == numbers.end() ? p.captured()
                                      : m.captured(static_cast<int>(k - numbers.begin()) + 1);
            at = p.capturedEnd();
        }
        return out + translated.mid(at);
    }
    return english;
}

QString takeOption(QStringList& args, bool* missing)
{
    if (missing)
        *missing = false;
    QString value;
    for (int i = 0; i < args.size();) {
        if (args[i] == QLatin1String("--lang") || args[i] == QLatin1String("-lang")) {
            if (i + 1 >= args.size()) {
                if (missing)
                    *missing = true;
                args.removeAt(i);
                continue;
            }
            value = args[i + 1];
            args.remove(i, 2);
        } else if (args[i].startsWith(QLatin1String("--lang="))) {
            value = args[i].mid(7);
            args.removeAt(i);
        } else {
            ++i;
        }
    }
    return value;
}

} // namespace magbench::language
