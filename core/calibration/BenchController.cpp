#include "BenchController.h"

#include "field/ReferenceField.h"

#include <QTimer>

namespace magbench {

BenchController::BenchController(const CollectionOptions& options, QObject* parent)
    : QObject(parent), m_options(options), m_sessionOptions(options), m_collection(options)
{
    m_pool.setMaxThreadCount(1);
    connect(&m_session, &DeviceSession::samplesAdded, this, &BenchController::onSamples);
    connect(&m_session, &DeviceSession::stateChanged, this,
            [this](LinkState state, const QString& message) {
                if (portOpen(state)) {
                    m_opened = true;
                    m_waiting = false;
                    m_attempts = 0;
                }
                Q_EMIT stateChanged(state, message);
                // A port that never opened is not waited for: it is not there, or not ours.
                // One that was open and went away is, until the operator says stop.
                if (state == LinkState::Failed && m_wantConnected && !m_opened)
                    m_wantConnected = false;
                if (state == LinkState::Failed && m_wantConnected && !m_retry->isActive()) {
                    m_waiting = true;
                    m_retry->start();
                    Q_EMIT reconnecting(
                        tr("%1 Reconnecting to %2 (attempt %3): the %4 samples so far are kept. "
                           "Disconnect to stop waiting.")
                            .arg(message, m_source == Source::Simulated
                                              ? tr("the simulated magnetometer")
                                              : m_session.options().serial.port)
                            .arg(++m_attempts)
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
    // Its firmware echoes as NXPMotionSense does, at a brisk loop: a Cal1:/Cal2: pair every
    // half second, a written calibration echoed as soon as its 68 bytes are read (0.34 s).
    c.firmware = {EchoModel::Nxp, 5, 0};
    return c;
}

BenchController::~BenchController()
{
    m_session.stop();
    stopDevice();
    m_pool.waitForDone();
}

void BenchController::setOptions(const CollectionOptions& options)
{
    m_options = options;
}

void BenchController::beginSession(Source source, const CollectionOptions& options)
{
    m_retry->stop();
    m_source = source;
    m_sessionOptions = options;
    m_collection = CollectionSession(options);
    m_taken = 0;
    m_lastStep = -1;
    m_finished = false;
    m_finishedOnRequest = false;
    m_paused = false;
    m_opened = false;
    m_waiting = false;
    m_attempts = 0;
    ++m_generation;
    Q_EMIT sessionStarted();
}

bool BenchController::connectPort(const SessionOptions& options, QString* error)
{
    m_session.stop();
    stopDevice();
    m_simulated.reset();
    beginSession(Source::Port, m_options);
    m_wantConnected = m_session.start(options, error);
    if (!m_wantConnected)
        m_source = Source::None;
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
    m_session.stop();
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
    m_simulated = config;
    // The simulator's field is known exactly, and is this session's alone: the bench's own
    // reference stays as the operator set it.
    CollectionOptions simulated = m_options;
    simulated.calibration.fit.fieldNt = config.sensor.field.magnitude;
    // In English, as the profile keeps it (shownReferenceSource() when shown).
    simulated.calibration.referenceSource = simulatedReferenceSource();
    beginSession(Source::Simulated, simulated);
    m_wantConnected = m_session.start(o, error);
    return m_wantConnected;
}

void BenchController::disconnectDevice()
{
    const bool waiting = m_waiting || m_retry->isActive();
    m_wantConnected = false;
    m_waiting = false;
    m_retry->stop();
    m_session.stop();
    stopDevice();
    // An open port says "closed" itself; a lost one being waited for has nothing left to say it.
    if (waiting)
        Q_EMIT stateChanged(LinkState::Closed, tr("Stopped waiting for the port."));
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
    m_finishedOnRequest = true;
    const bool ok = m_collection.refit().ok;
    Q_EMIT fitUpdated();
    return ok;
}

void BenchController::restartCollection()
{
    const bool opened = m_opened, waiting = m_waiting;
    // The bench's options as they are now, but the simulator keeps its own field.
    CollectionOptions options = m_options;
    if (m_source == Source::Simulated)
        options.calibration = m_sessionOptions.calibration;
    beginSession(m_source, options);
    m_opened = opened;
    m_waiting = waiting;
    if (waiting)
        m_retry->start(); // the lost port is still waited for
    m_taken = m_session.sampleCount();
}

void BenchController::onSamples()
{
    const auto& samples = m_session.samples();
    if (m_finished || m_paused) { // the job is done: the calibration stands until a restart
        m_taken = m_session.sampleCount();
        return;
    }
    // Each sample as it comes (by its number since the start: the session keeps only the last).
    const std::size_t first = m_session.firstKept();
    for (m_taken = std::max(m_taken, first); m_taken < m_session.sampleCount(); ++m_taken)
        m_collection.addSample(samples[m_taken - first].t, samples[m_taken - first].sample.nt);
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
    const CalibrationOptions options = m_sessionOptions.calibration;
    // The destructor waits for the pool, and Qt drops calls queued to a deleted object, so the
    // worker may name `this`.
    m_pool.start([this, samples = std::move(samples), options, generation = m_generation] {
        auto result = std::make_shared<const CalibrationResult>(calibrate(samples, options));
        QMetaObject::invokeMethod(this, [this, result, generation] {
            m_refitRunning = false;
            if (generation != m_generation)
                return; // the fit of a session that is gone: nothing of it may show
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
