#pragma once

#include "Protocol.h"
#include "Recorder.h"
#include "SerialLink.h"

#include <QObject>

#include <deque>
#include <memory>
#include <optional>
#include <vector>

namespace magbench {

/// A sample with the time it arrived (s since the session started).
struct TimedSample
{
    double t = 0.0;
    DecodedSample sample;
    qint64 receivedNs = 0; ///< steady clock, for latency measurements
};

/// What a session connects to and how it decodes.
struct SessionOptions
{
    SerialSettings serial;
    std::optional<Protocol> protocol; ///< empty: detect from the first bytes
    TextFormat text;
    QString recordPath; ///< empty: no recording
};

/// One connection to a magnetometer: link → (detection) → decoder → samples and recording.
/// Lives in the caller's thread; the port itself runs in the link's thread.
class DeviceSession : public QObject
{
    Q_OBJECT

public:
    explicit DeviceSession(QObject* parent = nullptr);
    ~DeviceSession() override;

    /// Starts; false with a message when the recording cannot be opened (nothing is started).
    bool start(const SessionOptions& options, QString* error);
    void stop();
    /// Opens the link again (on another path if given), keeping every sample received so far.
    void reconnect(const QString& port = {});

    SerialLink& link() { return m_link; }
    std::optional<Protocol> protocol() const;
    /// Every sample since start(). A deque: growing it never copies what is there, so an hour
    /// at 1 000 samples/s never stalls the thread on a reallocation.
    const std::deque<TimedSample>& samples() const { return m_samples; }
    /// Counts the starts: samples() of a new start are a new stream (a reconnect is not one).
    int generation() const { return m_generation; }
    const std::vector<DeviceEvent>& events() const { return m_events; }
    RejectCounts rejects() const;
    long long bytesReceived() const { return m_bytes; }
    QString detectionReason() const { return m_detection; }

Q_SIGNALS:
    void stateChanged(magbench::LinkState state, const QString& message);
    void samplesAdded(int count);
    void eventReceived(const magbench::DeviceEvent& event);
    /// The format was detected (or given) and decoding began.
    void protocolChosen(magbench::Protocol protocol, const QString& reason);
    /// Said once: bytes arrive, but nothing decodes (wrong baud rate or format).
    void undecodable(const QString& message);

private:
    void onBytes(const QByteArray& bytes, qint64 receivedNs);
    void decode(QByteArrayView bytes, qint64 receivedNs);

    SerialLink m_link;
    SessionOptions m_options;
    std::unique_ptr<Decoder> m_decoder;
    Recorder m_recorder;
    QByteArray m_undetected; ///< bytes held until the format is known
    std::deque<TimedSample> m_samples;
    std::vector<DeviceEvent> m_events;
    std::vector<DecodedSample> m_scratch;
    std::vector<DeviceEvent> m_scratchEvents;
    RejectCounts m_detectionRejects;
    qint64 m_startNs = 0;
    int m_generation = 0;
    long long m_bytes = 0;
    QString m_detection;
    bool m_warnedUndecodable = false;
    bool m_checkFirstLine = true; ///< a text stream may have been joined mid-line
    QByteArray m_firstLines;
    RejectCounts m_sessionRejects; ///< what the session itself threw away
};

} // namespace magbench
