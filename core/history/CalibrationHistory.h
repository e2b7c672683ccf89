#pragma once

#include "profile/CalibrationProfile.h"

#include <QDateTime>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace magbench {

/// One sensor in the history: how often it was calibrated and when last.
struct HistorySensor
{
    QString sensorId;
    int calibrations = 0;
    QDateTime last; ///< UTC
};

/// One stored calibration, without its profile.
struct HistoryEntry
{
    qint64 id = 0;
    QString sensorId;
    QDateTime created; ///< UTC
    QString operatorName;
    QString model;
    std::optional<bool> passed; ///< empty when the profile carried no verdict
    double residualRmsNt = 0.0; ///< NaN when unknown
};

/// A parameter present in both of two calibrations. NaN wherever an input is unknown.
struct ParameterChange
{
    QString name;
    double a = 0.0, sigmaA = 0.0, b = 0.0, sigmaB = 0.0;
    double change = 0.0;       ///< b − a
    double changeSigmas = 0.0; ///< (b − a) / sqrt(σa² + σb²); NaN when that σ is unknown or 0
};

/// One calibration's value of a parameter, for drift over time.
struct DriftPoint
{
    qint64 id = 0;
    QDateTime created;               ///< UTC
    double value = 0.0, sigma = 0.0; ///< NaN when unknown
};

/// The calibration history database (Qt SQL): SQLite by default, the same statements on
/// PostgreSQL. Not thread-safe: use an instance only from the thread that opened it.
///
/// Database specs:
///  - a file path (or empty for defaultPath()): SQLite, the file is created when missing;
///  - `postgresql://[user[:password]@][host][:port]/dbname[?key=value&…]`: PostgreSQL.
///    `host` may also be given as the query key `host=/socket/dir` for a unix socket; every
///    other query key is passed to libpq as a connection option (sslmode, connect_timeout, …;
///    connect_timeout defaults to 5 s).
class CalibrationHistory
{
public:
    CalibrationHistory();
    ~CalibrationHistory();
    CalibrationHistory(const CalibrationHistory&) = delete;
    CalibrationHistory& operator=(const CalibrationHistory&) = delete;

    /// AppDataLocation/history.sqlite.
    static QString defaultPath();

    /// Opens (and, when missing, creates) the database of a spec; closes any open one first.
    bool open(const QString& spec, QString* error);
    bool isOpen() const;
    void close();
    /// What was opened, readable and without a password.
    QString description() const { return m_description; }
    /// The same in English, for files and --json.
    QString descriptionEnglish() const { return m_descriptionEnglish; }

    /// Stores a profile and its parameters in one transaction; the new calibration's id.
    std::optional<qint64> add(const CalibrationProfile& profile, QString* error);
    /// Every sensor, by id.
    std::optional<std::vector<HistorySensor>> sensors(QString* error) const;
    /// A sensor's calibrations, oldest first.
    std::optional<std::vector<HistoryEntry>> list(const QString& sensorId, QString* error) const;
    /// A stored profile, as it was added (parameters in their original order).
    std::optional<CalibrationProfile> profile(qint64 id, QString* error) const;
    /// Parameters present in both calibrations, in the order of the first.
    std::optional<std::vector<ParameterChange>> compare(qint64 idA, qint64 idB,
                                                        QString* error) const;
    /// One parameter of a sensor over time, oldest first.
    std::optional<std::vector<DriftPoint>>
    drift(const QString& sensorId, const QString& parameterName, QString* error) const;
    /// The parameter names a sensor's calibrations carry, sorted.
    std::optional<QStringList> parameterNames(const QString& sensorId, QString* error) const;

private:
    QString m_connection; ///< the QSqlDatabase connection name, unique per instance
    QString m_description, m_descriptionEnglish;
};

} // namespace magbench
