#pragma once

#include <QByteArray>
#include <QString>

namespace magbench {

/// Writes the file whole or not at all (QSaveFile): a write cut off half way (a full disk, a
/// size limit) leaves the previous file, if any, as it was. Qt 6.4's QSaveFile commits a
/// short write of its buffer as if it were whole, so the bytes go out unbuffered and are counted.
/// False with "PATH: cannot be written (why)".
bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error);

} // namespace magbench
