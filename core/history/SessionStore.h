#pragma once

#include <QDateTime>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace magbench {

/// One session kept in the store: a folder with the flight recorder's files (session.csv, every
/// decoded sample in nT as `magbench-cli record` writes them, and session.csv.bytes, every byte
/// from the port) and its manifest (session.json: when, from where, what was saved of it).
struct StoredSession
{
    QString folder;
    QString csvPath;
    QDateTime started;
    QString source;   ///< "simulated", or the port
    QString sensorId; ///< the sensor id it was saved under; empty while unsaved
    QStringList savedProfiles;
    qint64 bytes = 0; ///< on disk, all its files
    bool saved() const { return !savedProfiles.isEmpty(); }
};

/// What pruning the store to its size limit did.
struct PruneResult
{
    QStringList removed;      ///< folders removed (oldest saved sessions first)
    qint64 totalBytes = 0;    ///< the store's size after
    int unsavedOverLimit = 0; ///< unsaved sessions kept although the store is over its limit
};

/// The sessions folder: every live session's raw data, kept like a flight recorder. New
/// sessions get a folder of their own named by the time they started; a size limit removes the
/// oldest *saved* sessions first and never an unsaved one (those are the operator's to remove,
/// File → Sessions…).
class SessionStore
{
public:
    explicit SessionStore(QString root = defaultRoot());
    /// GenericDataLocation/magbench/sessions, where the history is kept too.
    static QString defaultRoot();
    const QString& root() const { return m_root; }

    static constexpr const char* kCsvName = "session.csv";
    static constexpr const char* kManifestName = "session.json";

    /// A new session's folder, created with its manifest; the recording's path (FOLDER/
    /// session.csv, not yet created: the device session creates it when the port opens). Empty
    /// with a message when the folder cannot be made.
    QString create(const QString& source, const QDateTime& started, QString* error) const;
    /// The sessions in the store, newest first. Folders without a manifest are left out.
    std::vector<StoredSession> list() const;
    /// The session a recording belongs to; empty when it is not one of the store's.
    std::optional<StoredSession> find(const QString& csvPath) const;
    /// Notes in its manifest that the session was saved as this profile, under this sensor.
    bool markSaved(const QString& csvPath, const QString& profilePath, const QString& sensorId,
                   QString* error) const;
    /// Removes the oldest saved sessions until the store is within limitBytes (0: no limit);
    /// `keep` (the session being recorded) is never removed, nor is an unsaved one.
    PruneResult prune(qint64 limitBytes, const QString& keep = {}) const;
    /// Removes one session's folder (the caller has asked); false with a message.
    bool remove(const StoredSession& session, QString* error) const;

private:
    QString m_root;
};

/// The SHA-256 of a file's first `size` bytes (all of it when size < 0), hex; empty with a
/// message when it cannot be read or is shorter. A recording still growing is named by its
/// checksum up to a length: `head -c SIZE FILE | sha256sum` gives the same.
QString fileSha256(const QString& path, qint64 size, QString* error);

} // namespace magbench
