#pragma once

#include <QCommandLineOption>
#include <QCoreApplication>
#include <QList>
#include <QRegularExpression>
#include <QString>
#include <QStringList>

#include <algorithm>

/// --help laid out by the columns a terminal shows, for the languages other than English: a
/// Chinese character takes two columns, and a Chinese sentence breaks between any two of its
/// characters. QCommandLineParser counts characters and breaks at spaces only (a Chinese
/// description runs to twice the width, and a line without a space loses its last character);
/// English keeps QCommandLineParser's own text, byte for byte. Shared by magbench-cli and
/// magbench; header-only.
namespace helptext {

/// The columns `text` takes on a terminal: two for each East Asian wide character.
inline int displayWidth(const QString& text)
{
    int width = 0;
    for (const QChar c : text) {
        const char16_t u = c.unicode();
        const bool wide = (u >= 0x1100 && u <= 0x115F) || (u >= 0x2E80 && u <= 0xA4CF) ||
                          (u >= 0xAC00 && u <= 0xD7A3) || (u >= 0xF900 && u <= 0xFAFF) ||
                          (u >= 0xFE30 && u <= 0xFE4F) || (u >= 0xFF00 && u <= 0xFF60) ||
                          (u >= 0xFFE0 && u <= 0xFFE6);
        if (!c.isLowSurrogate())
            width += wide ? 2 : 1;
    }
    return width;
}

/// `text` padded with spaces to `width` columns (on the left when `right`), never cut.
inline QString padded(const QString& text, int width, bool right = false)
{
    const QString fill(std::max(0, width - displayWidth(text)), QLatin1Char(' '));
    return right ? fill + text : text + fill;
}

/// Qt's own words, as its catalogue (qtbase) translates them.
inline QString qtText(const char* text)
{
    static const char* const context = "QCommandLineParser";
    return QCoreApplication::translate(context, text);
}

/// `text` in lines of at most `width` columns: broken at spaces (which go) and between wide
/// characters, never before a closing or after an opening mark; "\n" breaks where it stands.
inline QStringList wrap(const QString& text, int width)
{
    static const QString noBreakBefore = QStringLiteral("，。、；：？！）」』》〉”’,.;:?!)]}%");
    static const QString noBreakAfter = QStringLiteral("（「『《〈“‘([{");
    QStringList lines;
    for (const QString& paragraph : text.split(QLatin1Char('\n'))) {
        QString line;
        int lineWidth = 0;
        int i = 0;
        const int n = int(paragraph.size());
        // Each piece is a word with the spaces after it, or one wide character with what
        // must stay beside it.
        while (i < n) {
            int j = i;
            if (displayWidth(paragraph.at(j)) == 2) {
                ++j;
            } else {
                while (j < n && paragraph.at(j) != QLatin1Char(' ') &&
                       displayWidth(paragraph.at(j)) != 2)
                    ++j;
            }
            while (j < n && (noBreakBefore.contains(paragraph.at(j)) ||
                             (j > i && noBreakAfter.contains(paragraph.at(j - 1)))))
                ++j;
            while (j < n && paragraph.at(j) == QLatin1Char(' '))
                ++j;
            const QString piece = paragraph.mid(i, j - i);
            const int pieceWidth = displayWidth(QString(piece).remove(QRegularExpression(" +$")));
            if (!line.isEmpty() && lineWidth + pieceWidth > width) {
                lines << QString(line).remove(QRegularExpression(" +$"));
                line.clear();
                lineWidth = 0;
            }
            line += piece;
            lineWidth = displayWidth(line);
            i = j;
        }
        lines << QString(line).remove(QRegularExpression(" +$"));
    }
    return lines;
}

/// One option's or argument's names beside its description, wrapped in the columns left.
inline QString entry(const QString& names, int nameWidth, const QString& description)
{
    const QString indent = QStringLiteral("  ");
    const int width = std::max(20, 79 - (int(indent.size()) + nameWidth + 1));
    QString text;
    const QStringList lines = wrap(description, width);
    const bool ownLine = displayWidth(names) > nameWidth;
    if (ownLine)
        text += indent + names + QLatin1Char('\n');
    for (int i = 0; i < lines.size(); ++i) {
        text += indent + padded(i == 0 && !ownLine ? names : QString(), nameWidth) +
                QLatin1Char(' ') + lines[i];
        text = QString(text).remove(QRegularExpression(" +$")) + QLatin1Char('\n');
    }
    return text;
}

struct Argument
{
    QString name, description, syntax;
};

/// The help of `program`, as QCommandLineParser lays it out: usage, description, options and
/// arguments.
inline QString help(const QString& program, const QString& description,
                    const QList<QCommandLineOption>& options, const QList<Argument>& arguments)
{
    const QChar nl = QLatin1Char('\n');
    QString usage = program;
    if (!options.isEmpty())
        usage += QLatin1Char(' ') + qtText("[options]");
    for (const Argument& a : arguments)
        usage += QLatin1Char(' ') + (a.syntax.isEmpty() ? a.name : a.syntax);
    QString text = qtText("Usage: %1").arg(usage) + nl;
    if (!description.isEmpty())
        text += wrap(description, 79).join(nl) + nl;
    text += nl;
    if (!options.isEmpty())
        text += qtText("Options:") + nl;
    QStringList names;
    int longest = 0;
    for (const QCommandLineOption& o : options) {
        if (o.flags() & QCommandLineOption::HiddenFromHelp)
            continue;
        QStringList dashed;
        for (const QString& name : o.names())
            dashed << (name.size() == 1 ? QStringLiteral("-") : QStringLiteral("--")) + name;
        QString s = dashed.join(QStringLiteral(", "));
        if (!o.valueName().isEmpty())
            s += QStringLiteral(" <") + o.valueName() + QLatin1Char('>');
        names << s;
        longest = std::max(longest, displayWidth(s));
    }
    const int nameWidth = std::min(50, longest + 1);
    int k = 0;
    for (const QCommandLineOption& o : options) {
        if (o.flags() & QCommandLineOption::HiddenFromHelp)
            continue;
        text += entry(names[k++], nameWidth, o.description());
    }
    if (!arguments.isEmpty()) {
        if (!options.isEmpty())
            text += nl;
        text += qtText("Arguments:") + nl;
        int argWidth = 0;
        for (const Argument& a : arguments)
            argWidth = std::max(argWidth, displayWidth(a.name));
        for (const Argument& a : arguments)
            text += entry(a.name, std::min(50, argWidth + 1), a.description);
    }
    return text;
}

/// The options QCommandLineParser::addHelpOption() adds, as its help shows them.
inline QList<QCommandLineOption> helpOptions()
{
    return {QCommandLineOption({QStringLiteral("h"), QStringLiteral("help")},
                               qtText("Displays help on commandline options.")), // notr: Qt's
            QCommandLineOption(QStringLiteral("help-all"),
                               qtText("Displays help including Qt specific options."))}; // notr
}

/// The option QCommandLineParser::addVersionOption() adds.
inline QCommandLineOption versionOption()
{
    return QCommandLineOption({QStringLiteral("v"), QStringLiteral("version")},
                              qtText("Displays version information.")); // notr: Qt's
}

} // namespace helptext
