#include "DeviceSession.h"

#include "io/Units.h"

#include <chrono>
#include <cmath>

namespace magbench {
namespace {

constexpr qsizetype kDetectAfterBytes = 512;  ///< enough lines or frames of any format
constexpr qsizetype kGiveUpAfterBytes = 8192; ///< then take the best guess, however weak
constexpr int kUnitsFromSamples = 20;         ///< a text stream's units are guessed from these
constexpr int kFoundAfterSamples = 3;         ///< samples that decode: the format is right
constexpr qint64 kProbeMs = 1500;             ///< at least this long at a rate before the next
constexpr qint64 kProbeMaxMs = 5000;          ///< …and at most this long, however few the bytes

} // namespace

DeviceSession::DeviceSession(QObject* parent) : QObject(parent)
{
    qRegisterMetaType<magbench::DeviceEvent>("magbench::DeviceEvent");
    qRegisterMetaType<magbench::Protocol>("magbench::Protocol");
    connect(&m_link, &SerialLink::bytesReceived, this, &DeviceSession::onBytes);
    connect(&m_link, &SerialLink::stateChanged, this, [this](LinkState s, const QString& m) {
        if (m_switchingBaud && s == LinkState::Closed)
            return; // the port reopened at the next rate: not closed to anyone watching
        m_switchingBaud = false;
        if (s == LinkState::Failed || s == LinkState::Closed)
            m_recorder.flush();
        if (s == LinkState::Open) {
            m_rateSinceMs = m_clock.elapsed();
            if (!m_recordPending.isEmpty()) {
                // Created only now: a port that never opens leaves no empty files behind.
                QString error;
                const QString path = std::exchange(m_recordPending, {});
                // A recording that cannot be written is said at once; the samples go on being
                // received and kept (the CLI's record stops on it, the window collects on).
                if (m_recorder.open(path, &error)) {
                    for (const QString& note : m_notes)
                        m_recorder.addNote(note);
                    m_flush.start();
                } else {
                    m_recordingFailed = true;
                    m_recordingFailure = error;
                    Q_EMIT stateChanged(s, m);
                    Q_EMIT recordingFailed(error);
                    return;
                }
            }
        }
        Q_EMIT stateChanged(s, m);
    });
    m_health.setInterval(500);
    connect(&m_health, &QTimer::timeout, this, &DeviceSession::checkHealth);
    m_flush.setInterval(100);
    connect(&m_flush, &QTimer::timeout, this, [this] {
        m_recorder.flushIfDue();
        checkRecorder();
    });
}

DeviceSession::~DeviceSession()
{
    m_recorder.close();
}

bool DeviceSession::start(const SessionOptions& options, QString* error)
{
    m_options = options;
    m_samples.clear();
    m_dropped = 0;
    ++m_generation;
    m_events.clear();
    m_bytes = 0;
    m_sessionRejects = {};
    m_textScale.reset();
    m_unitsNote.clear();
    m_undecodable.clear();
    m_found = false;
    m_baudIndex = 0;
    m_baudRounds = 0;
    m_lastSaidMs = -1000000;
    m_recordPending.clear();
    m_notes.clear();
    m_recorder.close();
    m_flush.stop();
    m_recordingFailed = false;
    m_recordingFailure.clear();
    if (!options.recordPath.isEmpty()) {
        if (!Recorder::canCreate(options.recordPath, error))
            return false;
        m_recordPending = options.recordPath;
    }
    if (options.autoBaud)
        m_options.serial.baud = kAutoBaudRates[0];
    if (options.guessTextUnits)
        m_options.text.ntPerUnit = 1.0; // the guess scales the text's numbers
    resetDecoding();
    if (options.protocol) {
        m_detection = tr("given");
        Q_EMIT protocolChosen(*options.protocol, m_detection);
    }
    m_startNs = std::chrono::duration_cast<std::chrono::nanoseconds>(
                    std::chrono::steady_clock::now().time_since_epoch())
                    .count();
    m_clock.start();
    m_rateSinceMs = 0;
    m_link.open(m_options.serial);
    m_health.start();
    return true;
}

// 9600 as "9 600": the digits grouped as a technician reads them, in any locale.
QString DeviceSession::grouped(long long n)
{
    QString digits = QString::number(std::llabs(n));
    for (qsizetype i = digits.size() - 3; i > 0; i -= 3)
        digits.insert(i, QLatin1Char(' '));
    return n < 0 ? QStringLiteral("-") + digits : digits;
}

void DeviceSession::addRecordingNote(const QString& note)
{
    m_notes << note; // a rotated recording gets them too
    if (m_recorder.isOpen())
        m_recorder.addNote(note);
}

void DeviceSession::resetDecoding()
{
    m_undetected.clear();
    m_checkFirstLine = true;
    m_firstLines.clear();
    m_unitsHeld.clear();
    m_decoder = m_options.protocol
                    ? makeDecoder(*m_options.protocol, m_options.text, m_options.mavlink)
                    : nullptr;
    m_weakGuess = false;
    m_rateBytes = 0;
    m_rateSamples = 0;
    m_ticks.clear();
}

void DeviceSession::reconnect(const QString& port)
{
    if (!port.isEmpty())
        m_options.serial.port = port;
    m_checkFirstLine = true; // joined mid-stream again
    m_link.open(m_options.serial);
    m_health.start();
}

bool DeviceSession::rotateRecording(const QString& csvPath, QString* error)
{
    m_recorder.flush();
    checkRecorder();
    m_recorder.close();
    m_recordingFailed = false;
    m_recordingFailure.clear();
    if (csvPath.isEmpty() || !Recorder::canCreate(csvPath, error)) {
        m_recordPending.clear();
        return csvPath.isEmpty();
    }
    if (!portOpen(m_link.state())) {
        m_recordPending = csvPath;
        return true;
    }
    m_recordPending.clear();
    if (!m_recorder.open(csvPath, error)) {
        m_recordingFailed = true;
        m_recordingFailure = *error;
        Q_EMIT recordingFailed(*error);
        return false;
    }
    for (const QString& note : m_notes)
        m_recorder.addNote(note);
    m_flush.start();
    return true;
}

void DeviceSession::stop()
{
    m_health.stop();
    m_link.close();
    m_recorder.flush();
    checkRecorder();
}

void DeviceSession::checkRecorder()
{
    // Only the recording being written: a closed one's last error was said (or belongs to the
    // session before).
    if (m_recordingFailed || !m_recorder.isOpen() || m_recorder.error().isEmpty())
        return;
    m_recordingFailed = true;
    Q_EMIT recordingFailed(m_recorder.error());
}

std::optional<Protocol> DeviceSession::protocol() const
{
    if (!m_decoder)
        return std::nullopt;
    return m_decoder->protocol();
}

RejectCounts DeviceSession::rejects() const
{
    RejectCounts all = m_decoder ? m_decoder->rejects() : RejectCounts{};
    for (const auto& [reason, count] : m_sessionRejects.byReason)
        all.byReason[reason] += count;
    all.bytes += m_sessionRejects.bytes;
    return all;
}

QString DeviceSession::formatSummary() const
{
    const QString baud = tr("%1 baud").arg(grouped(m_options.serial.baud));
    if (m_found && m_decoder) {
        QString s = tr("%1 at %2").arg(protocol::displayName(m_decoder->protocol()), baud);
        if (!m_unitsNote.isEmpty())
            s += QStringLiteral(", ") + m_unitsNote;
        return s;
    }
    if (m_options.autoBaud)
        return tr("finding the baud rate: trying %1 (%2 of %3)")
            .arg(baud)
            .arg(m_baudIndex + 1)
            .arg(std::size(kAutoBaudRates));
    if (m_decoder)
        return tr("%1 at %2, no sample yet")
            .arg(protocol::displayName(m_decoder->protocol()), baud);
    return tr("detecting the format at %1").arg(baud);
}

QString DeviceSession::bytesNote(double bytesPerSecond) const
{
    const long long rate = bytesPerSecond >= 100.0 ? std::llround(bytesPerSecond / 10.0) * 10
                                                   : std::llround(bytesPerSecond);
    const QString what =
        m_decoder && !m_weakGuess
            ? tr("none decode as %1").arg(protocol::displayName(m_decoder->protocol()))
            : tr("in no format MagBench knows");
    return tr("Bytes arrive (%1 B/s at %2 baud) but %3 — check the baud rate and the format.")
        .arg(grouped(rate), grouped(m_options.serial.baud), what);
}

void DeviceSession::onBytes(const QByteArray& bytes, qint64 receivedNs)
{
    m_bytes += bytes.size();
    m_rateBytes += bytes.size();
    m_recorder.addBytes(bytes);
    checkRecorder();
    if (m_decoder) {
        decode(bytes, receivedNs);
        return;
    }
    m_undetected.append(bytes);
    if (m_undetected.size() < kDetectAfterBytes)
        return;
    const Detection d = detectProtocol(m_undetected);
    if (d.confidence < 0.5) {
        if (m_options.autoBaud) { // wrong rate, most likely: the next one is tried, no guess
            if (m_undetected.size() > kGiveUpAfterBytes)
                m_undetected.remove(0, m_undetected.size() - kGiveUpAfterBytes);
            return;
        }
        if (m_undetected.size() < kGiveUpAfterBytes)
            return;
    }
    m_detection = tr("%1 (confidence %2)").arg(d.reason).arg(d.confidence, 0, 'f', 2);
    m_weakGuess = d.confidence < 0.5;
    m_decoder = makeDecoder(d.protocol, m_options.text, m_options.mavlink);
    Q_EMIT protocolChosen(d.protocol, m_detection);
    const QByteArray held = std::exchange(m_undetected, {});
    decode(held, receivedNs);
}

namespace {

/// Fields of one text line, split as the CSV decoder splits them.
int fieldCount(QByteArrayView line)
{
    int fields = 0;
    bool inField = false;
    for (char c : line) {
        const bool sep = c == ',' || c == ';' || c == ' ' || c == '\t';
        if (!sep && !inField)
            ++fields;
        inField = !sep;
    }
    return fields;
}

/// The end of the first line (index of its first line-end byte), or -1.
qsizetype firstLineEnd(QByteArrayView b, qsizetype from = 0)
{
    for (qsizetype i = from; i < b.size(); ++i) {
        if (b[i] == '\n' || b[i] == '\r')
            return i;
    }
    return -1;
}

} // namespace

void DeviceSession::decode(QByteArrayView bytes, qint64 receivedNs)
{
    // A text stream joined mid-line starts with the tail of a line: with fewer fields than the
    // next one it is a fragment, not a sample, and is dropped (and counted).
    if (m_checkFirstLine && m_decoder->protocol() == Protocol::Csv) {
        m_firstLines.append(bytes.data(), bytes.size());
        const qsizetype end1 = firstLineEnd(m_firstLines);
        qsizetype start2 = end1 + 1;
        while (end1 >= 0 && start2 < m_firstLines.size() &&
               (m_firstLines[start2] == '\n' || m_firstLines[start2] == '\r'))
            ++start2;
        const qsizetype end2 = end1 < 0 ? -1 : firstLineEnd(m_firstLines, start2);
        if (end2 < 0 && m_firstLines.size() < kGiveUpAfterBytes)
            return;
        m_checkFirstLine = false;
        QByteArray held = std::exchange(m_firstLines, {});
        if (end2 >= 0 && fieldCount(QByteArrayView(held).first(end1)) <
                             fieldCount(QByteArrayView(held).sliced(start2, end2 - start2))) {
            m_sessionRejects.add(QStringLiteral(QT_TRANSLATE_NOOP("rejects", "partial first line")),
                                 end1);
            held.remove(0, end1);
        }
        decode(held, receivedNs);
        return;
    }
    m_checkFirstLine = false;
    m_scratch.clear();
    m_scratchEvents.clear();
    m_decoder->feed(bytes, m_scratch, m_scratchEvents);
    emitSamples(receivedNs);
    for (const auto& e : m_scratchEvents) {
        if (m_events.size() >= kKeptEvents) // the older half goes
            m_events.erase(m_events.begin(), m_events.begin() + kKeptEvents / 2);
        m_events.push_back(e);
        Q_EMIT eventReceived(e);
    }
}

void DeviceSession::emitSamples(qint64 receivedNs)
{
    if (m_options.guessTextUnits && m_decoder->protocol() == Protocol::Csv) {
        if (!m_textScale) {
            // The units of a text stream are the magnitude's decade: held until enough came.
            m_unitsHeld.insert(m_unitsHeld.end(), m_scratch.begin(), m_scratch.end());
            if (static_cast<int>(m_unitsHeld.size()) < kUnitsFromSamples)
                return;
            std::vector<Eigen::Vector3d> raw;
            for (const auto& s : m_unitsHeld)
                raw.push_back(s.raw);
            QString why;
            const auto units = units::guess(raw, &why);
            m_textScale = units ? units->ntPerUnit : 1.0;
            m_unitsNote =
                units ? tr("%1 (guessed)").arg(units->name) : tr("units taken as nT (%1)").arg(why);
            m_scratch = std::exchange(m_unitsHeld, {});
        }
        for (auto& s : m_scratch)
            s.nt = s.raw * *m_textScale;
    }
    if (m_scratch.empty())
        return;
    const double t = static_cast<double>(receivedNs - m_startNs) * 1e-9;
    for (const auto& s : m_scratch) {
        m_samples.push_back({t, s, receivedNs});
        if (m_samples.size() > kKeptSamples) {
            m_samples.pop_front();
            ++m_dropped;
        }
        m_recorder.addSample(t, s);
    }
    checkRecorder();
    m_rateSamples += static_cast<long long>(m_scratch.size());
    if (!m_found && m_rateSamples >= kFoundAfterSamples) {
        m_found = true;
        m_undecodable.clear();
        Q_EMIT formatFoundChanged(formatSummary());
    }
    Q_EMIT samplesAdded(static_cast<int>(m_scratch.size()));
}

void DeviceSession::checkHealth()
{
    const LinkState state = m_link.state();
    if (!portOpen(state)) {
        m_ticks.clear();
        return;
    }
    const qint64 now = m_clock.elapsed();
    const auto decoded = static_cast<long long>(sampleCount() + m_unitsHeld.size());
    m_ticks.push_back({now, m_bytes, decoded});
    while (m_ticks.size() > 1 && now - m_ticks[1].ms >= kUndecodableMs)
        m_ticks.pop_front();
    if (m_options.autoBaud && !m_found && m_rateBytes > 0 && m_rateSamples == 0 &&
        m_unitsHeld.empty()) {
        const qint64 atRate = now - m_rateSinceMs;
        if ((atRate >= kProbeMs && m_rateBytes >= kDetectAfterBytes) || atRate >= kProbeMaxMs) {
            tryNextBaud();
            return;
        }
    }
    const Tick& base = m_ticks.front();
    const qint64 span = now - base.ms;
    if (span < kUndecodableMs - 250)
        return; // not long enough to say
    if (m_bytes > base.bytes && decoded == base.samples) {
        m_undecodable = bytesNote(static_cast<double>(m_bytes - base.bytes) * 1000.0 /
                                  static_cast<double>(span));
        if (m_options.autoBaud && m_baudRounds > 0)
            m_undecodable += QLatin1Char(' ') +
                             tr("Every rate from 9 600 to 921 600 baud was tried; MagBench tries "
                                "them again.");
        if (now - m_lastSaidMs >= 1000) {
            m_lastSaidMs = now;
            Q_EMIT undecodable(m_undecodable);
        }
    } else if (decoded > base.samples) {
        m_undecodable.clear();
    }
}

void DeviceSession::tryNextBaud()
{
    const int previous = m_options.serial.baud;
    m_baudIndex = (m_baudIndex + 1) % static_cast<int>(std::size(kAutoBaudRates));
    if (m_baudIndex == 0)
        ++m_baudRounds;
    m_options.serial.baud = kAutoBaudRates[m_baudIndex];
    resetDecoding();
    m_switchingBaud = true;
    m_link.open(m_options.serial);
    Q_EMIT probing(tr("At %1 baud nothing decodes; trying %2 baud (%3 of %4).")
                       .arg(grouped(previous), grouped(m_options.serial.baud))
                       .arg(m_baudIndex + 1)
                       .arg(std::size(kAutoBaudRates)));
}

} // namespace magbench
