#pragma once

#include <QString>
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
};

/// Adds the Qt SQL connection `name`, opens the database of `spec` (empty: `defaultPath`) and
/// creates the schema when missing. On failure the connection is removed again.
std::optional<Opened> open(const QString& name, const QString& spec, const QString& defaultPath,
                           QString* error);
/// Closes and removes the connection `name`, if there is one.
void remove(const QString& name);

/// A database error as a message: locked, read-only, not a database, or the driver's own text.
QString describe(const QSqlError& e);
/// Prepares and runs one statement with its bound values; on failure "what: why".
bool run(QSqlQuery& q, const QString& sql, const QVariantList& values, const QString& what,
         QString* error);

} // namespace historyconnection
} // namespace magbench
