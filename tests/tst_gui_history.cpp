#include "HistoryPanel.h"

#include "history/CalibrationHistory.h"
#include "profile/CalibrationProfile.h"

#include <QFile>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>

#include <random>

using namespace magbench;

/// The window's history tab on a damaged SQLite file: it says so, above what it still shows.
class TestGuiHistory : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

    /// PRAGMA quick_check through a connection of its own: "ok", or what it found.
    static QString quickCheck(const QString& path)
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

private Q_SLOTS:
    void aDamagedHistorySaysSo()
    {
        QVERIFY(m_dir.isValid());
        const QString db = m_dir.filePath("history.sqlite");
        QString error;
        {
            CalibrationHistory h;
            QVERIFY2(h.open(db, &error), qPrintable(error));
            CalibrationProfile p;
            p.model = "offset";
            p.referenceFieldNt = 50000.0;
            p.parameterNames = {"qx_nT", "qy_nT", "qz_nT"};
            p.sigma = {0.5, 0.5, 0.5};
            for (int i = 0; i < 120; ++i) {
                p.sensorId = i % 2 ? "SN-A" : "SN-B";
                p.created = QDateTime(QDate(2025, 1, 1), QTime(8, 0), Qt::UTC).addDays(i);
                p.parameters = {100.0 + i, -20.0, 30.0};
                QVERIFY2(h.add(p, &error), qPrintable(error));
            }
            HistoryPanel panel(h);
            panel.refresh("SN-A");
            QCOMPARE(panel.calibrationRows(), 60);
            QVERIFY2(!panel.whereText().contains("damaged"), qPrintable(panel.whereText()));
        }

        // 200 random bytes past page 1, from a fixed seed, until SQLite finds the damage.
        std::mt19937 rng(23);
        bool damaged = false;
        for (int attempt = 0; attempt < 50 && !damaged; ++attempt) {
            QFile f(db);
            QVERIFY(f.open(QIODevice::ReadWrite));
            const QByteArray header = f.read(100);
            const int pageSize = (static_cast<unsigned char>(header[16]) << 8) |
                                 static_cast<unsigned char>(header[17]);
            QVERIFY(pageSize >= 512 && f.size() > 4 * pageSize);
            std::uniform_int_distribution<qint64> at(pageSize, f.size() - 200);
            QByteArray bytes(200, '\0');
            for (char& b : bytes)
                b = static_cast<char>(rng() & 0xff);
            QVERIFY(f.seek(at(rng)));
            QCOMPARE(f.write(bytes), qint64(200));
            f.close();
            damaged = quickCheck(db) != "ok";
        }
        QVERIFY2(damaged, "quick_check still says ok");

        CalibrationHistory h;
        QVERIFY2(h.open(db, &error), qPrintable(error)); // opened, to show what can be read
        QVERIFY(h.damaged());
        HistoryPanel panel(h);
        panel.refresh("SN-A");
        QVERIFY2(panel.whereText().contains("damaged") &&
                     panel.whereText().contains("history.sqlite") &&
                     panel.whereText().contains("history backup"),
                 qPrintable(panel.whereText()));
    }
};

QTEST_MAIN(TestGuiHistory)
#include "tst_gui_history.moc"
