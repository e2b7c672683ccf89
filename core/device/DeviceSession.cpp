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
    m_events.clear();
    m_undetected.clear();
    m_bytes = 0;
    m_warnedUndecodable = false;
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
    return m_decoder ? m_decoder->rejects() : RejectCounts{};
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

void DeviceSession::decode(QByteArrayView bytes, qint64 receivedNs)
{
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
