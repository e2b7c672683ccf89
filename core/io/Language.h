#pragma once

#include <QString>
#include <QStringList>

#include <initializer_list>
#include <map>
#include <mutex>
#include <vector>

/// The language MagBench speaks: English (the source texts) or Simplified Chinese. The window, the
/// command line and the certificate are translated with Qt Linguist catalogues embedded in the
/// programs (resources/translations/*.ts, built to :/i18n/*.qm); Qt's own catalogue (standard
/// dialogs and buttons) comes from the system's Qt translations. Numbers written into files never
/// follow the language: they always have a "." decimal.
namespace magbench::language {

/// The languages there are: "en" and "zh_CN".
QStringList available();

/// A language as the user may spell it (en, en_US, C, zh, zh_CN, zh-CN, zh_Hans, zh_CN.UTF-8 …)
/// as one of available(), or empty when MagBench does not speak it.
QString normalise(const QString& name);

/// The language to use: `requested` (--lang) if given, else `remembered` (View → Language) if
/// given, else the first of the system's UI languages MagBench speaks, else English. The first
/// two must already be normalised.
QString choose(const QString& requested, const QString& remembered);

/// The language's own name, for a menu: "English", "简体中文".
QString nativeName(const QString& language);

/// Installs MagBench's catalogues that this program embeds and Qt's own for `language` on the
/// running application (English needs none). False, with *error saying what was missing, when a
/// catalogue of MagBench's could not be loaded; Qt's own missing is not an error (its dialogs
/// then stay English).
bool install(const QString& language, QString* error = nullptr);

/// The language last installed ("en" before any).
QString current();

/// What `make` builds of translated texts (a catalogue of gates, the guided steps), made once per
/// language on first use there and kept: references into it stay valid when the language changes.
/// One store per call site (each lambda is a type of its own).
template <typename T, typename Make> const T& perLanguage(Make make)
{
    static std::mutex mutex;
    static std::map<QString, T> byLanguage;
    const std::lock_guard<std::mutex> lock(mutex);
    const QString shown = current();
    auto it = byLanguage.find(shown);
    if (it == byLanguage.end())
        it = byLanguage.emplace(shown, make()).first;
    return it->second;
}

/// A text in the language shown and in English, made together: the English is what files keep
/// (profiles, the history database, `--json`), the other what a person reads. Made from a source
/// text marked where it is written with QT_TRANSLATE_NOOP(context, "…").
struct Text
{
    QString shown;   ///< in the language installed
    QString english; ///< the source text, for files

    /// `source` of `context` (its literal marked with QT_TRANSLATE_NOOP(context, …)).
    static Text of(const char* context, const char* source);
    /// The same in both: a name, a number, or a text that is never translated.
    static Text same(const QString& text) { return {text, text}; }

    /// QString::arg on both.
    template <typename... Args> Text arg(const Args&... args) const
    {
        return {shown.arg(args...), english.arg(args...)};
    }
    /// A text in both languages as the lowest placeholder of both.
    Text arg(const Text& a) const { return {shown.arg(a.shown), english.arg(a.english)}; }
    Text& operator+=(const Text& t)
    {
        shown += t.shown;
        english += t.english;
        return *this;
    }
    Text operator+(const Text& t) const { return Text(*this) += t; }
    bool isEmpty() const { return english.isEmpty(); }
};

/// Texts joined by `separator` in both languages.
Text join(const std::vector<Text>& texts, const QString& separator);

/// `source` of `context` (marked with QT_TRANSLATE_NOOP) in English when `english`, else in the
/// language shown: for texts made again for a file.
QString text(const char* context, const char* source, bool english);

/// A text a file kept in English, in the language shown: when `english` is one of `sources` (each
/// marked with QT_TRANSLATE_NOOP(context, …)), with its %1 … filled in, that source's translation
/// with the same values; otherwise `english` as it is (an older wording, or a text never
/// translated).
QString shownFromEnglish(const char* context, const QString& english,
                         std::initializer_list<const char*> sources);

/// Removes `--lang VALUE` / `--lang=VALUE` from `args` (wherever it is) and returns VALUE, or a
/// null string when there is none. *missing is set when --lang came without a value.
QString takeOption(QStringList& args, bool* missing = nullptr);

} // namespace magbench::language
