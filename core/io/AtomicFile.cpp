#include "AtomicFile.h"

#include <QSaveFile>

namespace magbench {

bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error)
{
    auto fail = [&](const QString& why) {
        if (error)
            *error = QStringLiteral("%1: cannot be written (%2)").arg(path, why);
        return false;
    };
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Unbuffered))
        return fail(file.errorString());
    const qint64 written = file.write(bytes);
    if (written != bytes.size()) {
        // The reason first: cancelling replaces it with "Writing canceled by application".
        const QString why =
            written < 0
                ? file.errorString()
                : QStringLiteral("the disk took %1 of %2 bytes").arg(written).arg(bytes.size());
        file.cancelWriting();
        file.commit(); // cancelled: only the temporary file goes
        return fail(why + QStringLiteral("; any previous file is unchanged"));
    }
    if (!file.commit())
        return fail(file.errorString());
    return true;
}

} // namespace magbench
