#pragma once

// What the history suites share: the row's database (SQLite in a temporary folder, or the
// PostgreSQL server the CTest fixture started), the rows of both backends, and a statement run
// on the server outside any transaction.

#include <QFile>
#include <QObject>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>
#include <QUrlQuery>

#include <random>

class HistoryTestBase : public QObject
{
protected:
    QTemporaryDir m_dir;
    QString m_run; ///< in every sensor id: a reused PostgreSQL database keeps older runs' rows

    /// The spec of a row's database; empty with *why when there is none.
    QString spec(const QString& backend, QString* why) const
    {
        if (backend == "sqlite")
            return m_dir.filePath(QStringLiteral("%1.sqlite").arg(QTest::currentTestFunction()));
        if (qEnvironmentVariableIsSet("MAGBENCH_TEST_PG"))
            return qEnvironmentVariable("MAGBENCH_TEST_PG").trimmed();
        const QString file = qEnvironmentVariable("MAGBENCH_TEST_PG_SPEC_FILE");
        if (file.isEmpty()) {
            *why = "no PostgreSQL to test against: set MAGBENCH_TEST_PG to "
                   "postgresql://user@host:port/dbname (or to \"none\" to skip on purpose), or "
                   "run through ctest, whose pg_start fixture starts a server";
            return {};
        }
        QFile f(file);
        if (!f.open(QIODevice::ReadOnly)) {
            *why = QStringLiteral("%1 cannot be read (%2): did the pg_start fixture fail?")
                       .arg(file, f.errorString());
            return {};
        }
        return QString::fromUtf8(f.readAll()).trimmed();
    }

    static void backends()
    {
        QTest::addColumn<QString>("backend");
        QTest::newRow("sqlite") << "sqlite";
        QTest::newRow("postgresql") << "postgresql";
    }

/// Opens the row's database in `history` and sets `dbSpec`, or fails/skips the test.
#define OPEN_BACKEND(history, dbSpec)                                                              \
    QFETCH(QString, backend);                                                                      \
    QString why_;                                                                                  \
    const QString dbSpec = spec(backend, &why_);                                                   \
    if (dbSpec == "none")                                                                          \
        QSKIP("MAGBENCH_TEST_PG=none: PostgreSQL not tested");                                     \
    QVERIFY2(!dbSpec.isEmpty(), qPrintable(why_));                                                 \
    QVERIFY2(history.open(dbSpec, &why_), qPrintable(why_));

    /// Runs one statement on the PostgreSQL server of `server` (its own connection, outside any
    /// transaction: CREATE DATABASE cannot run in one).
    static bool adminExec(const QString& server, const QString& sql, QString* why)
    {
        const QUrl url(server);
        bool ok = false;
        {
            QSqlDatabase db = QSqlDatabase::addDatabase("QPSQL", "raw-admin");
            QString host = url.host();
            const QUrlQuery query(url);
            if (query.hasQueryItem("host"))
                host = query.queryItemValue("host", QUrl::FullyDecoded);
            db.setHostName(host);
            if (url.port() > 0)
                db.setPort(url.port());
            db.setUserName(url.userName());
            db.setPassword(url.password());
            db.setDatabaseName(url.path().mid(1));
            if (!db.open()) {
                *why = db.lastError().text();
            } else {
                QSqlQuery q(db);
                ok = q.exec(sql);
                if (!ok)
                    *why = QStringLiteral("%1: %2").arg(sql, q.lastError().text());
                db.close();
            }
        }
        QSqlDatabase::removeDatabase("raw-admin");
        return ok;
    }
};

namespace historytest {

/// SQLite's own quick_check of a file: "ok", or what it finds.
inline QString quickCheck(const QString& path)
{
    QString result;
    {
        QSqlDatabase raw = QSqlDatabase::addDatabase("QSQLITE", "raw-check");
        raw.setDatabaseName(path);
        if (!raw.open())
            return raw.lastError().text();
        QSqlQuery q(raw);
        if (!q.exec("PRAGMA quick_check"))
            result = q.lastError().text();
        while (result.isEmpty() && q.next())
            result += q.value(0).toString();
        raw.close();
    }
    QSqlDatabase::removeDatabase("raw-check");
    return result;
}

/// 200 random bytes past page 1 (the schema), at places a fixed seed chooses, until quick_check
/// finds the damage; empty when it did, else what went wrong.
inline QString damage(const QString& db)
{
    std::mt19937 rng(23);
    for (int attempt = 0; attempt < 50; ++attempt) {
        QFile f(db);
        if (!f.open(QIODevice::ReadWrite))
            return f.errorString();
        const QByteArray header = f.read(100);
        const int pageSize =
            (static_cast<unsigned char>(header[16]) << 8) | static_cast<unsigned char>(header[17]);
        if (!(pageSize >= 512 && f.size() > 4 * pageSize))
            return QStringLiteral("too small to damage past page 1");
        std::uniform_int_distribution<qint64> at(pageSize, f.size() - 200);
        QByteArray bytes(200, '\0');
        for (char& b : bytes)
            b = static_cast<char>(rng() & 0xff);
        if (!f.seek(at(rng)) || f.write(bytes) != 200)
            return f.errorString();
        f.close();
        if (quickCheck(db) != QLatin1String("ok"))
            return {};
    }
    return QStringLiteral("quick_check still says ok");
}

} // namespace historytest
