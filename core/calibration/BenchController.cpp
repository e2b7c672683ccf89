#include "BenchController.h"

#include <QTimer>

namespace magbench {

BenchController::BenchController(const CollectionOptions& options, QObject* parent)
    : QObject(parent), m_options(options), m_collection(options)
{
    m_pool.setMaxThreadCount(1);
    connect(&m_session, &DeviceSession::samplesAdded, this, &BenchController::onSamples);
    connect(&m_session, &DeviceSession::stateChanged, this,
            [this](LinkState state, const QString& message) {
                Q_EMIT stateChanged(state, message);
                if (state == LinkState::Failed && m_wantConnected && !m_retry->isActive()) {
                    m_retry->start();
                    Q_EMIT reconnecting(tr("%1 Reconnecting; the %2 samples so far are kept.")
                                            .arg(message)
                                            .arg(m_session.samples().size()));
                }
            });
    m_retry = new QTimer(this);
    m_retry->setSingleShot(true);
    m_retry->setInterval(1000);
    connect(m_retry, &QTimer::timeout, this, &BenchController::reconnect);
    auto* eyes = new QTimer(this); // the simulated operator looks at the hint ten times a second
    connect(eyes, &QTimer::timeout, this, [this] {
        if (m_device) {
            if (const auto next = m_collection.nextDirection())
                m_device->setOperatorTarget(*next);
        }
    });
    eyes->start(100);
}

VirtualDeviceConfig BenchController::simulatedBench(double rateHz, double speed, std::uint64_t seed)
{
    VirtualDeviceConfig c;
    c.motion = DeviceMotion::Guided;
    c.rateHz = rateHz;
    c.motionTimeScale = speed;
    c.sensor.seed = seed;
    c.sensor.params = PaperParams::random(seed);
    c.sensor.noiseNt = 30.0;
    c.sensor.field = {50000.0, 60.0 * M_PI / 180.0, 0.0};
    return c;
}

BenchController::~BenchController()
{
    m_session.stop();
    stopDevice();
    m_pool.waitForDone();
}

bool BenchController::connectPort(const SessionOptions& options, QString* error)
{
    stopDevice();
    m_simulated.reset();
    m_taken = 0;
    m_wantConnected = m_session.start(options, error);
    return m_wantConnected;
}

void BenchController::reconnect()
{
    if (!m_wantConnected)
        return;
    if (m_simulated) {
        // The simulated device comes back on a new pty, as a replugged adapter may.
        stopDevice();
        m_device = std::make_unique<VirtualDevice>(*m_simulated);
        if (!m_device->isOpen()) {
            m_device.reset();
            m_retry->start();
            return;
        }
        m_stopDevice.store(false);
        m_deviceThread = std::thread([this] { m_device->run(m_stopDevice); });
        m_session.reconnect(m_device->path());
        return;
    }
    m_session.reconnect();
}

bool BenchController::connectSimulated(const VirtualDeviceConfig& config, QString* error)
{
    stopDevice();
    m_device = std::make_unique<VirtualDevice>(config);
    if (!m_device->isOpen()) {
        if (error)
            *error = m_device->errorString();
        m_device.reset();
        return false;
    }
    m_stopDevice.store(false);
    m_deviceThread = std::thread([this] { m_device->run(m_stopDevice); });
    SessionOptions o;
    o.serial.port = m_device->path();
    m_taken = 0;
    m_simulated = config;
    m_wantConnected = m_session.start(o, error);
    return m_wantConnected;
}

void BenchController::disconnectDevice()
{
    m_wantConnected = false;
    m_retry->stop();
    m_session.stop();
    stopDevice();
}

void BenchController::stopDevice()
{
    m_stopDevice.store(true);
    if (m_deviceThread.joinable())
        m_deviceThread.join();
    m_device.reset();
}

bool BenchController::finishNow()
{
    if (m_collection.accepted() < 20)
        return false;
    m_finished = true;
    const bool ok = m_collection.refit().ok;
    Q_EMIT fitUpdated();
    return ok;
}

void BenchController::restartCollection()
{
    m_collection = CollectionSession(m_options);
    m_taken = m_session.samples().size();
    m_lastStep = -1;
    m_finished = false;
}

void BenchController::onSamples()
{
    const auto& samples = m_session.samples();
    if (m_finished) { // the job is done: the calibration stands until a restart
        m_taken = samples.size();
        return;
    }
    for (; m_taken < samples.size(); ++m_taken)
        m_collection.addSample(samples[m_taken].t, samples[m_taken].sample.nt);
    if (m_collection.stepIndex() != m_lastStep) {
        m_lastStep = m_collection.stepIndex();
        Q_EMIT stepChanged(m_lastStep);
    }
    if (m_collection.refitDue() && !m_refitRunning)
        startRefit();
}

void BenchController::startRefit()
{
    // The fit is a pure function of a copy of the samples; it runs off this thread and its
    // result comes back as a value.
    m_refitRunning = true;
    auto samples = m_collection.acceptedSamples();
    const CalibrationOptions options = m_options.calibration;
    // The destructor waits for the pool, and Qt drops calls queued to a deleted object, so the
    // worker may name `this`.
    m_pool.start([this, samples = std::move(samples), options] {
        auto result = std::make_shared<const CalibrationResult>(calibrate(samples, options));
        QMetaObject::invokeMethod(this, [this, result] {
            m_refitRunning = false;
            m_collection.setFit(*result);
            Q_EMIT fitUpdated();
            if (m_collection.finished() && !m_finished) {
                m_finished = true;
                Q_EMIT finished();
            }
        });
    });
}

} // namespace magbench
