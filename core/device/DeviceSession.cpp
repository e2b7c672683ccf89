#include "DeviceSession.h"

#include <chrono>

namespace magbench {
namespace {

constexpr qsizetype kDetectAfterBytes = 512;  ///< enough lines or frames of any format
constexpr qsizetype kGiveUpAfterBytes = 8192; ///< then take the best guess, however weak
constexpr long long kUndecodableBytes = 4096; ///< this much without a sample is worth a word

} // namespace

DeviceSession::DeviceSession(QObject* parent) : QObject(parent)
{
    qRegisterMetaType<magbench::DeviceEvent>("magbench::DeviceEvent");
    qRegisterMetaType<magbench::Protocol>("magbench::Protocol");
    connect(&m_link, &SerialLink::bytesReceived, this, &DeviceSession::onBytes);
    connect(&m_link, &SerialLink::stateChanged, this, [this](LinkState s, const QString& m) {
        if (s == LinkState::Failed || s == LinkState::Closed)
            m_recorder.flush();
        Q_EMIT stateChanged(s, m);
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
    ++m_generation;
    m_events.clear();
    m_undetected.clear();
    m_bytes = 0;
    m_warnedUndecodable = false;
    m_checkFirstLine = true;
    m_firstLines.clear();
    m_sessionRejects = {};
    m_decoder.reset();
    if (!options.recordPath.isEmpty() && !m_recorder.open(options.recordPath, error))
        return false;
    if (options.protocol) {
        m_decoder = makeDecoder(*options.protocol, options.text);
        m_detection = QStringLiteral("given");
        Q_EMIT protocolChosen(*options.protocol, m_detection);
    }
    m_startNs = std::chrono::duration_cast<std::chrono::nanoseconds>(
                    std::chrono::steady_clock::now().time_since_epoch())
                    .count();
    m_link.open(options.serial);
    return true;
}

void DeviceSession::reconnect(const QString& port)
{
    if (!port.isEmpty())
        m_options.serial.port = port;
    m_checkFirstLine = true; // joined mid-stream again
    m_link.open(m_options.serial);
}

void DeviceSession::stop()
{
    m_link.close();
    m_recorder.flush();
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

void DeviceSession::onBytes(const QByteArray& bytes, qint64 receivedNs)
{
    m_bytes += bytes.size();
    m_recorder.addBytes(bytes);
    if (m_decoder) {
        decode(bytes, receivedNs);
        return;
    }
    m_undetected.append(bytes);
    if (m_undetected.size() < kDetectAfterBytes)
        return;
    if (m_undetected.size() >= kGiveUpAfterBytes && !m_warnedUndecodable) {
        m_warnedUndecodable = true;
        Q_EMIT undecodable(QStringLiteral("%1 bytes received in no format MagBench knows: check "
                                          "the baud rate, or choose the format by hand")
                               .arg(m_bytes));
    }
    const Detection d = detectProtocol(m_undetected);
    if (d.confidence < 0.5 && m_undetected.size() < kGiveUpAfterBytes)
        return;
    m_detection = QStringLiteral("%1 (confidence %2)").arg(d.reason).arg(d.confidence, 0, 'f', 2);
    m_decoder = makeDecoder(d.protocol, m_options.text);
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
            m_sessionRejects.add(QStringLiteral("partial first line"), end1);
            held.remove(0, end1);
        }
        decode(held, receivedNs);
        return;
    }
    m_checkFirstLine = false;
    m_scratch.clear();
    m_scratchEvents.clear();
    m_decoder->feed(bytes, m_scratch, m_scratchEvents);
    const double t = static_cast<double>(receivedNs - m_startNs) * 1e-9;
    for (const auto& s : m_scratch) {
        m_samples.push_back({t, s, receivedNs});
        m_recorder.addSample(t, s);
    }
    for (const auto& e : m_scratchEvents) {
        m_events.push_back(e);
        Q_EMIT eventReceived(e);
    }
    if (!m_scratch.empty())
        Q_EMIT samplesAdded(static_cast<int>(m_scratch.size()));
    if (m_samples.empty() && m_bytes >= kUndecodableBytes && !m_warnedUndecodable) {
        m_warnedUndecodable = true;
        Q_EMIT undecodable(QStringLiteral("%1 bytes received but not one sample decoded as %2: "
                                          "check the baud rate and the wire format")
                               .arg(m_bytes)
                               .arg(protocol::name(m_decoder->protocol())));
    }
}

} // namespace magbench
