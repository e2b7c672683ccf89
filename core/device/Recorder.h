#pragma once

#include "Protocol.h"

#include <QElapsedTimer>
#include <QFile>
#include <QString>

namespace magbench {

/// Writes a session as it arrives: decoded samples to a CSV (t,x,y,z in nT, then the raw numbers)
/// that `magbench-cli calibrate` reads, and every received byte to FILE.bytes. What is received is
/// handed to the system within kFlushMs (the owner calls flushIfDue() on a timer, so a stalled
/// stream is written too), so a crash or a pulled cable loses at most that. The first write that
/// fails (a full disk, a file gone) is kept as error() and nothing more is written.
class Recorder
{
public:
    Recorder() = default;
    ~Recorder();

    /// Whether open() could create csvPath and its .bytes, without creating anything.
    static bool canCreate(const QString& csvPath, QString* error);
    bool open(const QString& csvPath, QString* error);
    bool isOpen() const { return m_csv.isOpen(); }
    QString path() const { return m_csv.fileName(); }

    static constexpr int kFlushMs = 150;

    void addBytes(QByteArrayView bytes);
    void addSample(double t, const DecodedSample& s);
    /// A "# " comment line (readers skip it); control characters become spaces.
    void addNote(const QString& note);
    /// Writes out what is buffered now; false when a write failed (now or before).
    bool flush();
    /// Writes out what is buffered when it has waited kFlushMs.
    void flushIfDue();
    void close();

    long long samples() const { return m_samples; }
    /// Why writing stopped, after the first failed write; empty while all is written.
    QString error() const { return m_error; }

private:
    void failed(const QFile& file);

    QFile m_csv;
    QFile m_bytes;
    QByteArray m_pending;
    QElapsedTimer m_sinceFlush;
    long long m_samples = 0;
    QString m_error;
};

} // namespace magbench
