#pragma once

#include <QString>
#include <QStringList>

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

/// Removes `--lang VALUE` / `--lang=VALUE` from `args` (wherever it is) and returns VALUE, or a
/// null string when there is none. *missing is set when --lang came without a value.
QString takeOption(QStringList& args, bool* missing = nullptr);

} // namespace magbench::language
