#include "SessionStore.h"

#include "io/AtomicFile.h"
#include "io/OutputGuard.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>

#include <algorithm>

namespace magbench {
namespace {

qint64 folderBytes(const QString& folder)
{
    qint64 total = 0;
    QDirIterator it(folder, QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        it.next();
        total += it.fileInfo().size();
    }
    return total;
}

std::optional<QJsonObject> readManifest(const QString& folder)
{
    const QString path = QDir(folder).filePath(SessionStore::kManifestName);
    QFile f(path);
    if (!inputRefusal(path).isEmpty() || !f.open(QIODevice::ReadOnly) || f.size() > 1 << 20)
        return std::nullopt;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll());
    if (!doc.isObject())
        return std::nullopt;
    return doc.object();
}

StoredSession fromManifest(const QString& folder, const QJsonObject& o)
{
    StoredSession s;
    s.folder = folder;
    s.csvPath = QDir(folder).filePath(SessionStore::kCsvName);
    s.started = QDateTime::fromString(o.value("started").toString(), Qt::ISODateWithMs);
    s.source = o.value("source").toString();
    s.sensorId = o.value("sensor_id").toString();
    for (const QJsonValue& v : o.value("saved_profiles").toArray())
        s.savedProfiles << v.toString();
    s.bytes = folderBytes(folder);
    return s;
}

} // namespace

SessionStore::SessionStore(QString root) : m_root(std::move(root)) {}

QString SessionStore::defaultRoot()
{
    return QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation) +
           QStringLiteral("/magbench/sessions");
}

QString SessionStore::create(const QString& source, const QDateTime& started, QString* error) const
{
    const QString stamp = started.toUTC().toString("yyyy-MM-dd'T'HH-mm-ss-zzz'Z'");
    QDir root(m_root);
    if (!root.mkpath(QStringLiteral("."))) {
        *error = QCoreApplication::translate("sessions", "%1: the sessions folder cannot be made")
                     .arg(m_root);
        return {};
    }
    // Two sessions in one millisecond (a test, a quick restart) get a suffix.
    QString name = stamp;
    for (int n = 2; root.exists(name); ++n)
        name = QStringLiteral("%1-%2").arg(stamp).arg(n);
    if (!root.mkdir(name)) {
        *error =
            QCoreApplication::translate("sessions", "%1: a session folder cannot be made there")
                .arg(root.filePath(name));
        return {};
    }
    const QString folder = root.filePath(name);
    const QJsonObject manifest{{"format", "magbench-session"},
                               {"version", 1},
                               {"started", started.toUTC().toString(Qt::ISODateWithMs)},
                               {"source", source},
                               {"saved_profiles", QJsonArray()}};
    if (!writeFileAtomically(QDir(folder).filePath(kManifestName), QJsonDocument(manifest).toJson(),
                             error)) {
        root.rmdir(name);
        return {};
    }
    return QDir(folder).filePath(kCsvName);
}

std::vector<StoredSession> SessionStore::list() const
{
    std::vector<StoredSession> out;
    const QDir root(m_root);
    for (const QString& name : root.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name)) {
        const QString folder = root.filePath(name);
        if (const auto manifest = readManifest(folder))
            out.push_back(fromManifest(folder, *manifest));
    }
    std::sort(out.begin(), out.end(), [](const StoredSession& a, const StoredSession& b) {
        return a.started != b.started ? a.started > b.started : a.folder > b.folder;
    });
    return out;
}

std::optional<StoredSession> SessionStore::find(const QString& csvPath) const
{
    const QFileInfo csv(csvPath);
    if (csv.fileName() != QLatin1String(kCsvName))
        return std::nullopt;
    const QString folder = csv.absolutePath();
    if (QFileInfo(folder).absolutePath() != QFileInfo(m_root).absoluteFilePath())
        return std::nullopt;
    const auto manifest = readManifest(folder);
    if (!manifest)
        return std::nullopt;
    return fromManifest(folder, *manifest);
}

bool SessionStore::markSaved(const QString& csvPath, const QString& profilePath,
                             const QString& sensorId, QString* error) const
{
    const QString folder = QFileInfo(csvPath).absolutePath();
    auto manifest = readManifest(folder);
    if (!manifest) {
        *error =
            QCoreApplication::translate("sessions", "%1: not a session of the store (no manifest)")
                .arg(csvPath);
        return false;
    }
    QJsonArray saved = manifest->value("saved_profiles").toArray();
    const QString absolute = QFileInfo(profilePath).absoluteFilePath();
    if (!saved.contains(absolute))
        saved.append(absolute);
    manifest->insert("saved_profiles", saved);
    manifest->insert("sensor_id", sensorId);
    return writeFileAtomically(QDir(folder).filePath(kManifestName),
                               QJsonDocument(*manifest).toJson(), error);
}

PruneResult SessionStore::prune(qint64 limitBytes, const QString& keep) const
{
    PruneResult r;
    std::vector<StoredSession> sessions = list();
    for (const StoredSession& s : sessions)
        r.totalBytes += s.bytes;
    if (limitBytes <= 0 || r.totalBytes <= limitBytes)
        return r;
    const QString kept = keep.isEmpty() ? QString() : QFileInfo(keep).absolutePath();
    // Oldest first.
    for (auto it = sessions.rbegin(); it != sessions.rend() && r.totalBytes > limitBytes; ++it) {
        if (!it->saved() || QFileInfo(it->folder).absoluteFilePath() == kept)
            continue;
        if (QDir(it->folder).removeRecursively()) {
            r.removed << it->folder;
            r.totalBytes -= it->bytes;
        }
    }
    if (r.totalBytes > limitBytes) {
        for (const StoredSession& s : sessions)
            r.unsavedOverLimit +=
                !s.saved() && QFileInfo(s.folder).absoluteFilePath() != kept ? 1 : 0;
    }
    return r;
}

bool SessionStore::remove(const StoredSession& session, QString* error) const
{
    // Only a folder of the store with a manifest: never anything else a path may name.
    if (QFileInfo(session.folder).absolutePath() != QFileInfo(m_root).absoluteFilePath() ||
        !readManifest(session.folder)) {
        *error = QCoreApplication::translate("sessions", "%1: not a session of the store")
                     .arg(session.folder);
        return false;
    }
    if (!QDir(session.folder).removeRecursively()) {
        *error =
            QCoreApplication::translate("sessions", "%1: cannot be removed").arg(session.folder);
        return false;
    }
    return true;
}

QString fileSha256(const QString& path, qint64 size, QString* error)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        *error = QCoreApplication::translate("sessions", "%1: cannot be read (%2)")
                     .arg(path, f.errorString());
        return {};
    }
    QCryptographicHash hash(QCryptographicHash::Sha256);
    qint64 left = size < 0 ? f.size() : size;
    if (f.size() < left) {
        *error = QCoreApplication::translate("sessions", "%1: shorter than the %2 bytes it had")
                     .arg(path)
                     .arg(left);
        return {};
    }
    while (left > 0) {
        const QByteArray piece = f.read(std::min<qint64>(left, 1 << 20));
        if (piece.isEmpty()) {
            *error = QCoreApplication::translate("sessions", "%1: cannot be read (%2)")
                         .arg(path, f.errorString());
            return {};
        }
        hash.addData(piece);
        left -= piece.size();
    }
    return QString::fromLatin1(hash.result().toHex());
}

} // namespace magbench
