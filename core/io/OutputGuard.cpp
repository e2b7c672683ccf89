#include "OutputGuard.h"

#include "Limits.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

#include <sys/stat.h>

namespace magbench {
namespace {

constexpr qint64 kMaxProfileBytes = limits::kMaxProfileBytes;

struct Identity
{
    bool exists = false;
    dev_t dev = 0;
    ino_t ino = 0;
    mode_t mode = 0;
};

Identity identity(const QString& path)
{
    struct stat s
    {
    };
    if (path.isEmpty() || ::stat(QFile::encodeName(path).constData(), &s) != 0)
        return {};
    return {true, s.st_dev, s.st_ino, s.st_mode};
}

bool sameFile(const Identity& a, const Identity& b)
{
    return a.exists && b.exists && a.dev == b.dev && a.ino == b.ino;
}

/// The same path once made absolute and clean (for files that do not exist yet).
bool samePath(const QString& a, const QString& b)
{
    return !a.isEmpty() && !b.isEmpty() &&
           QDir::cleanPath(QFileInfo(a).absoluteFilePath()) ==
               QDir::cleanPath(QFileInfo(b).absoluteFilePath());
}

/// The recording a profile names, when `path` is a profile that names one.
QString recordingOf(const QString& path)
{
    if (!isProfileFile(path))
        return {};
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    const QString rec =
        QJsonDocument::fromJson(f.read(kMaxProfileBytes)).object().value("recording").toString();
    if (rec.isEmpty())
        return {};
    // A relative recording is relative to the profile's folder.
    return QFileInfo(rec).isAbsolute() ? rec : QFileInfo(path).dir().filePath(rec);
}

} // namespace

QString inputRefusal(const QString& path)
{
    const Identity in = identity(path);
    if (!in.exists || S_ISREG(in.mode) || S_ISDIR(in.mode))
        return {}; // the reader says "no such file" / "a folder" in its own words
    return QCoreApplication::translate(
               "output",
               "%1 is not a regular file (a pipe, device or socket): it is not read, as it may "
               "never end or never begin; save the stream to a file first (magbench-cli record)")
        .arg(path);
}

QString unusedPath(const QString& path)
{
    if (!QFileInfo::exists(path))
        return path;
    const QFileInfo info(path);
    const QString ext = info.suffix().isEmpty() ? QString() : QLatin1Char('.') + info.suffix();
    const QString stem = path.left(path.size() - ext.size());
    QString next;
    for (int n = 2; QFileInfo::exists(next = QStringLiteral("%1_%2%3").arg(stem).arg(n).arg(ext));
         ++n) {
    }
    return next;
}

bool isSqliteFile(const QString& path)
{
    QFile f(path);
    if (!QFileInfo(path).isFile() || !f.open(QIODevice::ReadOnly))
        return false;
    return f.read(16) == QByteArrayView("SQLite format 3\0", 16); // notr
}

bool isProfileFile(const QString& path)
{
    const QFileInfo info(path);
    if (!info.isFile() || info.size() > kMaxProfileBytes)
        return false;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return false;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll());
    return doc.isObject() &&
           doc.object().value("format").toString() == QLatin1String("magbench-profile"); // notr
}

QString outputRefusal(const OutputRequest& r)
{
    const QString named = r.flag.isEmpty() ? r.path : r.flag + QLatin1Char(' ') + r.path;
    if (r.path.isEmpty())
        return QCoreApplication::translate("output", "no file was named to write");
    const Identity out = identity(r.path);
    for (const QString& in : r.inputs) {
        if (sameFile(out, identity(in)) || (!out.exists && samePath(r.path, in)))
            return QCoreApplication::translate(
                       "output", "%1 is the input %2: it would be replaced; give another file")
                .arg(named, in);
    }
    for (const QString& in : r.inputs) {
        const QString rec = recordingOf(in);
        if (!rec.isEmpty() && (sameFile(out, identity(rec)) || samePath(r.path, rec)))
            return QCoreApplication::translate(
                       "output",
                       "%1 is the recording the profile %2 was made from: it would be replaced; "
                       "give another file")
                .arg(named, in);
    }
    for (const QString& db : r.databases) {
        if (sameFile(out, identity(db)) || samePath(r.path, db))
            return QCoreApplication::translate(
                       "output",
                       "%1 is the calibration history database %2: it would be replaced; give "
                       "another file")
                .arg(named, db);
    }
    if (!out.exists)
        return {};
    if (S_ISDIR(out.mode))
        return QCoreApplication::translate("output", "%1 is a folder: give a file name").arg(named);
    if (isSqliteFile(r.path))
        return QCoreApplication::translate(
                   "output", "%1 is a database (SQLite): it would be replaced; give another file")
            .arg(named);
    if (!r.mayReplaceProfile && isProfileFile(r.path))
        return QCoreApplication::translate(
                   "output",
                   "%1 is an existing calibration profile: it is not replaced; give another file, "
                   "or --force to replace it")
            .arg(named);
    return {};
}

} // namespace magbench
