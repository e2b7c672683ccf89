#pragma once

#include <QSqlDatabase>
#include <QString>
#include <QStringList>
#include <QVariantList>

#include <optional>

class QSqlError;
class QSqlQuery;

namespace magbench {

/// Opening a calibration history from its spec (SQLite file or PostgreSQL URL, see
/// CalibrationHistory), its schema, and its errors in words a technician understands.
namespace historyconnection {

constexpr int kSchemaVersion = 1; ///< of the tables this MagBench writes

/// What was opened.
struct Opened
{
    bool postgres = false;
    QString description; ///< "SQLite database …" / "PostgreSQL database … on …", no password
    QString descriptionEnglish; ///< the same in English, for --json
    /// What SQLite's quick check found wrong with the file, empty when it is sound (and always
    /// for PostgreSQL). A damaged file is opened, so that what can be read is read, but its
    /// schema is not touched.
    QString damage;
    QString file; ///< the SQLite file, absolute; empty for PostgreSQL
};

/// Adds the Qt SQL connection `name`, opens the database of `spec` (empty: `defaultPath`),
/// checks an SQLite file's integrity and, when it is sound, creates (under a lock shared by
/// every MagBench) the schema when missing. On failure the connection is removed again.
std::optional<Opened> open(const QString& name, const QString& spec, const QString& defaultPath,
                           QString* error);
/// Closes and removes the connection `name`, if there is one.
void remove(const QString& name);

/// What SQLite's `PRAGMA quick_check` (or, not `quick`, the slower `integrity_check`) finds
/// wrong, at most 20 problems; empty when the file is sound, or when the check cannot run for
/// another reason than damage (a lock).
QStringList integrityProblems(QSqlDatabase db, bool quick);
/// Whether an error says the database file is damaged (SQLITE_CORRUPT, SQLITE_NOTADB).
bool isDamage(const QSqlError& e);
/// Begins a transaction that holds the write lock: SQLite's BEGIN IMMEDIATE (waiting out
/// another writer up to the busy timeout), or on PostgreSQL a transaction holding the advisory
/// lock `lock` (pg_advisory_xact_lock). False with a message; then no transaction is open.
bool beginLocked(QSqlDatabase db, bool postgres, qint64 lock, QString* error);
/// The advisory lock every MagBench holds while storing a calibration.
qint64 storeLock();

/// A database error as a message: locked, read-only, not a database, or the driver's own text.
QString describe(const QSqlError& e);
/// Prepares and runs one statement with its bound values; on failure "what: why".
bool run(QSqlQuery& q, const QString& sql, const QVariantList& values, const QString& what,
         QString* error);

} // namespace historyconnection
} // namespace magbench
