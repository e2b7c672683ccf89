#pragma once

#include "Protocol.h"
#include "Recorder.h"
#include "SerialLink.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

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
    /// Try the usual rates (kAutoBaudRates) until the format is recognised, instead of
    /// serial.baud alone.
    bool autoBaud = false;
    std::optional<Protocol> protocol; ///< empty: detect from the first bytes
    TextFormat text;
    /// Which MAVLink message is the sample stream (Protocol::Mavlink only).
    MavlinkSource mavlink;
    /// A text stream's units are guessed from its first samples (text.ntPerUnit is then 1).
    bool guessTextUnits = false;
    QString recordPath; ///< empty: no recording
};

/// One connection to a magnetometer: link → (detection) → decoder → samples and recording.
/// Lives in the caller's thread; the port itself runs in the link's thread. It says what it
/// found ("HMR2300 ASCII at 9 600 baud") and what is wrong (bytes that do not decode, with their
/// rate), never just nothing.
class DeviceSession : public QObject
{
    Q_OBJECT

public:
    /// The rates baud "auto" tries, the most common first.
    static constexpr int kAutoBaudRates[] = {115200, 9600,   57600,  38400,
                                             19200,  230400, 460800, 921600};
    /// The recording's error, once writing failed; empty while everything is written.
    QString recordingError() const
    {
        if (!m_recordingFailed)
            return {};
        return m_recordingFailure.isEmpty() ? m_recorder.error() : m_recordingFailure;
    }
    /// The flight recording's file (being written, or to be created when the port opens);
    /// empty without one.
    QString recordingPath() const
    {
        return m_recorder.isOpen() ? m_recorder.path() : m_recordPending;
    }
    /// Hands what the recording holds to the system now (before it is read back).
    void flushRecording() { m_recorder.flush(); }
    /// A note in the recording (a "# " comment line, which every reader of recordings skips):
    /// what a sample stream does not say itself, such as the vehicle and compass it came from.
    /// Line breaks and control characters become spaces. Written when the recording is open
    /// (with the next flush), else when it opens; a rotated recording gets them again.
    void addRecordingNote(const QString& note);
    /// The decoder in use (nullptr while the format is being detected).
    Decoder* decoder() { return m_decoder.get(); }
    const Decoder* decoder() const { return m_decoder.get(); }
    /// Samples written to the recording so far (its rows).
    long long recordedSamples() const { return m_recorder.samples(); }
    /// A new session on the same connection: the recording so far is closed complete, and the
    /// samples from now on go to `csvPath` (created at once when the port is open, else when
    /// it opens). False with a message, the old file closed, when it cannot be created.
    bool rotateRecording(const QString& csvPath, QString* error);
    /// A whole number with its thousands apart, as the link's messages say them: "115 200".
    static QString grouped(long long n);
    /// Bytes arriving without a sample for this long are said to be undecodable.
    static constexpr int kUndecodableMs = 2000;

    explicit DeviceSession(QObject* parent = nullptr);
    ~DeviceSession() override;

    /// Starts; false with a message when the recording cannot be written (nothing is started,
    /// nothing is created). The recording's files are created once the port is open.
    bool start(const SessionOptions& options, QString* error);
    void stop();
    /// Opens the link again (on another path if given), keeping every sample received so far.
    void reconnect(const QString& port = {});

    SerialLink& link() { return m_link; }
    const SerialLink& link() const { return m_link; }
    const SessionOptions& options() const { return m_options; }
    std::optional<Protocol> protocol() const;
    /// Samples kept for those who take them as they come (the collection, the window's plots):
    /// at 1 000 samples/s about four minutes, 16 MB. None of them needs the whole session here.
    static constexpr std::size_t kKeptSamples = std::size_t(1) << 18;
    /// The last kKeptSamples samples since start() (all of them, in a shorter session). A
    /// deque: growing it never copies what is there.
    const std::deque<TimedSample>& samples() const { return m_samples; }
    /// How many samples since start(), kept or not: sample number i (from 0) is
    /// samples()[i - firstKept()] while i ≥ firstKept().
    std::size_t sampleCount() const { return m_dropped + m_samples.size(); }
    std::size_t firstKept() const { return m_dropped; }
    /// Counts the starts: samples() of a new start are a new stream (a reconnect is not one).
    int generation() const { return m_generation; }
    /// The last events (command replies, Cal1:/Cal2: echoes) since start(): at most
    /// kKeptEvents, since a firmware may echo many times a second all day.
    const std::vector<DeviceEvent>& events() const { return m_events; }
    static constexpr std::size_t kKeptEvents = 512;
    RejectCounts rejects() const;
    long long bytesReceived() const { return m_bytes; }
    QString detectionReason() const { return m_detection; }
    /// The baud rate in use (the one found, with autoBaud).
    int baud() const { return m_options.serial.baud; }
    /// What was found, in a technician's words: "HMR2300 ASCII at 9 600 baud"; while looking,
    /// what is being tried.
    QString formatSummary() const;
    /// Samples decode at this rate (with autoBaud: the rate is found).
    bool formatFound() const { return m_found; }
    /// Bytes arrive but none decode, as of the last check (the message of undecodable()).
    QString undecodableMessage() const { return m_undecodable; }

Q_SIGNALS:
    void stateChanged(magbench::LinkState state, const QString& message);
    void samplesAdded(int count);
    void eventReceived(const magbench::DeviceEvent& event);
    /// The format was detected (or given) and decoding began.
    void protocolChosen(magbench::Protocol protocol, const QString& reason);
    /// Samples decode: formatSummary() says in what and at which rate.
    void formatFoundChanged(const QString& summary);
    /// Bytes arrive, but for kUndecodableMs not one sample decoded: said every second while it
    /// lasts, with the byte rate and what to check (wrong baud rate or format).
    void undecodable(const QString& message);
    /// Baud "auto" moves on to the next rate.
    void probing(const QString& message);
    /// Writing the recording failed (a full disk, the file gone): said once, at once; the
    /// samples go on being received and kept in memory.
    void recordingFailed(const QString& message);

private:
    void onBytes(const QByteArray& bytes, qint64 receivedNs);
    void decode(QByteArrayView bytes, qint64 receivedNs);
    void emitSamples(qint64 receivedNs);
    void checkHealth();
    void tryNextBaud();
    void resetDecoding();
    QString bytesNote(double bytesPerSecond) const;
    void checkRecorder();

    SerialLink m_link;
    SessionOptions m_options;
    std::unique_ptr<Decoder> m_decoder;
    Recorder m_recorder;
    QByteArray m_undetected; ///< bytes held until the format is known
    std::deque<TimedSample> m_samples;
    std::size_t m_dropped = 0; ///< samples since start() no longer kept
    std::vector<DeviceEvent> m_events;
    std::vector<DecodedSample> m_scratch;
    std::vector<DeviceEvent> m_scratchEvents;
    std::vector<DecodedSample> m_unitsHeld; ///< text samples held until their units are guessed
    std::optional<double> m_textScale;      ///< nT per unit of a text stream, once guessed
    QString m_unitsNote;
    qint64 m_startNs = 0;
    int m_generation = 0;
    long long m_bytes = 0;
    QString m_detection;
    bool m_checkFirstLine = true; ///< a text stream may have been joined mid-line
    QByteArray m_firstLines;
    RejectCounts m_sessionRejects; ///< what the session itself threw away

    // Link health, checked twice a second while the port is open.
    QTimer m_health;
    struct Tick
    {
        qint64 ms;
        long long bytes, samples;
    };
    std::deque<Tick> m_ticks; ///< the last kUndecodableMs of counts
    QElapsedTimer m_clock;
    qint64 m_lastSaidMs = -1000000;
    QString m_undecodable;
    bool m_found = false;
    QString m_recordPending; ///< the recording to create once the port opens
    QStringList m_notes;     ///< recording notes since start(): every recording file gets them
    QTimer m_flush;          ///< writes the recording out while the stream is stalled, too
    bool m_recordingFailed = false;
    QString m_recordingFailure; ///< why the recording could not even be created
    int m_baudIndex = 0, m_baudRounds = 0;
    bool m_switchingBaud = false;
    bool m_weakGuess = false;  ///< the decoder is a guess the detection was not sure of
    qint64 m_rateSinceMs = 0;  ///< when the port opened at this rate
    long long m_rateBytes = 0; ///< bytes at this rate
    long long m_rateSamples = 0;
};

} // namespace magbench
