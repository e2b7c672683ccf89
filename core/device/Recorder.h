#pragma once

#include "Protocol.h"

#include <QElapsedTimer>
#include <QFile>
#include <QString>

namespace magbench {

/// Writes a session as it arrives: decoded samples to a CSV (t,x,y,z in nT, then the raw numbers)
/// that `magbench-cli calibrate` reads, and every received byte to FILE.bytes. Flushed at least
/// once a second, so a crash or a pulled cable loses at most the last second.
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

    void addBytes(QByteArrayView bytes);
    void addSample(double t, const DecodedSample& s);
    /// Writes out what is buffered now.
    void flush();
    void close();

    long long samples() const { return m_samples; }

private:
    void flushIfDue();

    QFile m_csv;
    QFile m_bytes;
    QByteArray m_pending;
    QElapsedTimer m_sinceFlush;
    long long m_samples = 0;
};

} // namespace magbench
