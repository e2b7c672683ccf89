#pragma once

#include <QByteArray>
#include <QString>

namespace magbench {

/// Text from outside (a sensor id, an operator's name, a profile's notes, a file's bytes) made
/// safe for the place it goes: one function per target, so that it can never end a comment, start
/// a new line in a line-based file, or move a terminal's cursor. Applied where text leaves for
/// another program; JSON and SQL have their own (QJsonDocument escapes, queries are bound).
namespace safetext {

/// A C0 control byte or DEL, in bytes of any ASCII-compatible encoding.
constexpr bool isControlByte(unsigned char b)
{
    return b < 0x20 || b == 0x7f;
}
/// True for a character that starts or ends lines or controls a terminal: C0 controls, DEL, the
/// C1 controls, and the Unicode line and paragraph separators.
bool isControl(QChar c);
/// Whether the text holds any such character (for refusing it at entry).
bool hasControl(const QString& text);

/// Inside a C block comment: controls become spaces, "*/" cannot close it nor "/*" open one,
/// "??" cannot form a trigraph.
QString cComment(const QString& text);
/// After the '#' of a line-based parameter file (.param, .params): controls become spaces, so
/// the text stays on its line.
QString lineComment(const QString& text);
/// For a terminal: every control byte shown as \xNN (UTF-8 bytes of C1 controls included), the
/// line end and tab kept.
QByteArray terminal(const QByteArray& utf8);

} // namespace safetext
} // namespace magbench
