#include "BenchController.h"

#include "field/ReferenceField.h"

#include <QDateTime>
#include <QTimer>

namespace magbench {

BenchController::BenchController(const CollectionOptions& options, QObject* parent)
    : QObject(parent), m_options(options), m_sessionOptions(options)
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
            if (const auto next = m_work.collection().nextDirection())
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

void BenchController::setSessionStore(const QString& root, qint64 limitBytes)
{
    if (root.isEmpty())
        m_store.reset();
    else
        m_store.emplace(root);
    m_storeLimit = limitBytes;
}

QString BenchController::newRecording(const QString& source, QString* error)
{
    m_pruned = {};
    if (!m_store)
        return {};
    const QString path = m_store->create(source, QDateTime::currentDateTime(), error);
    // The folder over its limit loses its oldest saved sessions, never this one or an unsaved.
    if (!path.isEmpty())
        m_pruned = m_store->prune(m_storeLimit, path);
    return path;
}

void BenchController::dropRecording(const QString& csvPath)
{
    QString ignored; // an empty folder of our own: nothing to tell
    if (const auto stored = m_store && !csvPath.isEmpty() ? m_store->find(csvPath) : std::nullopt)
        m_store->remove(*stored, &ignored);
}

bool BenchController::noteSaved(const QString& profilePath, const QString& sensorId, QString* error)
{
    m_work.markSaved(profilePath, sensorId);
    const QString csv = m_work.recordingPath();
    return !m_store || !m_store->find(csv) || m_store->markSaved(csv, profilePath, sensorId, error);
}

void BenchController::beginSession(Source source, const CollectionOptions& options,
                                   const QString& port)
{
    m_retry->stop();
    m_source = source;
    m_sessionOptions = options;
    m_work =
        CalibrationSession::live(source == Source::Simulated ? CalibrationSession::Source::Simulated
                                                             : CalibrationSession::Source::Port,
                                 port, options, m_session.recordingPath());
    m_taken = 0;
    m_lastStep = -1;
    m_paused = false;
    m_opened = false;
    m_waiting = false;
    m_attempts = 0;
    ++m_generation;
    Q_EMIT sessionStarted();
}

bool BenchController::connectPort(const SessionOptions& options, QString* error)
{
    // Nothing changes for a port that is not there: the session on show stays.
    if (!SerialLink::precheck(options.serial.port, error))
        return false;
    SessionOptions o = options;
    QString why;
    if (o.recordPath.isEmpty())
        o.recordPath = newRecording(options.serial.port, &why);
    m_session.stop();
    stopDevice();
    m_simulated.reset();
    m_wantConnected = m_session.start(o, error);
    if (!m_wantConnected) {
        m_source = Source::None;
        if (o.recordPath != options.recordPath)
            dropRecording(o.recordPath);
        return false;
    }
    beginSession(Source::Port, m_options, options.serial.port);
    if (!why.isEmpty())
        Q_EMIT notRecorded(why);
    return true;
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
    auto device = std::make_unique<VirtualDevice>(config);
    if (!device->isOpen()) {
        if (error)
            *error = device->errorString();
        return false;
    }
    m_session.stop();
    stopDevice();
    m_device = std::move(device);
    m_stopDevice.store(false);
    m_deviceThread = std::thread([this] { m_device->run(m_stopDevice); });
    SessionOptions o;
    o.serial.port = m_device->path();
    QString why;
    o.recordPath = newRecording(QStringLiteral("simulated"), &why);
    m_simulated = config;
    // The simulator's field is known exactly, and is this session's alone: the bench's own
    // reference stays as the operator set it.
    CollectionOptions simulated = m_options;
    simulated.calibration.fit.fieldNt = config.sensor.field.magnitude;
    // In English, as the profile keeps it (shownReferenceSource() when shown).
    simulated.calibration.referenceSource = simulatedReferenceSource();
    m_wantConnected = m_session.start(o, error);
    if (!m_wantConnected) {
        stopDevice();
        m_simulated.reset();
        dropRecording(o.recordPath);
        return false;
    }
    beginSession(Source::Simulated, simulated, o.serial.port);
    if (!why.isEmpty())
        Q_EMIT notRecorded(why);
    return true;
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
    if (m_work.origin() != CalibrationSession::Origin::Live || m_work.collection().accepted() < 20)
        return false;
    const bool ok = m_work.collection().refit().ok;
    m_work.calibrationChanged();
    m_work.finish(true, m_session.recordedSamples());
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
    // A session of its own on disk, too: the last one's recording is closed complete.
    QString why;
    if (m_source != Source::None) {
        const QString path =
            newRecording(m_source == Source::Simulated ? QStringLiteral("simulated")
                                                       : m_session.options().serial.port,
                         &why);
        QString error;
        if (!m_session.rotateRecording(path, &error) && why.isEmpty())
            why = error;
    }
    beginSession(m_source, options, m_work.port());
    m_opened = opened;
    m_waiting = waiting;
    if (waiting)
        m_retry->start(); // the lost port is still waited for
    m_taken = m_session.sampleCount();
    if (!why.isEmpty())
        Q_EMIT notRecorded(why);
}

void BenchController::showRecording(std::shared_ptr<const RecordingCalibration> run,
                                    std::shared_ptr<const LiveTraces> traces, const QString& path,
                                    const QString& referenceSource)
{
    m_paused = true;
    m_pruned = {};
    m_work =
        CalibrationSession::ofRecording(std::move(run), std::move(traces), path, referenceSource);
    ++m_generation; // a refit of the live session under way is dropped
    Q_EMIT sessionStarted();
}

void BenchController::onSamples()
{
    const auto& samples = m_session.samples();
    if (m_work.finished() || m_paused) { // the job is done: the calibration stands until a restart
        m_taken = m_session.sampleCount();
        return;
    }
    // Each sample as it comes (by its number since the start: the session keeps only the last).
    const std::size_t first = m_session.firstKept();
    for (m_taken = std::max(m_taken, first); m_taken < m_session.sampleCount(); ++m_taken)
        m_work.collection().addSample(samples[m_taken - first].t,
                                      samples[m_taken - first].sample.nt);
    if (m_work.collection().stepIndex() != m_lastStep) {
        m_lastStep = m_work.collection().stepIndex();
        Q_EMIT stepChanged(m_lastStep);
    }
    if (m_work.collection().refitDue() && !m_refitRunning)
        startRefit();
}

void BenchController::startRefit()
{
    // The fit is a pure function of a copy of the samples; it runs off this thread and its
    // result comes back as a value.
    m_refitRunning = true;
    auto samples = m_work.collection().acceptedSamples();
    const CalibrationOptions options = m_sessionOptions.calibration;
    // The destructor waits for the pool, and Qt drops calls queued to a deleted object, so the
    // worker may name `this`.
    m_pool.start([this, samples = std::move(samples), options, generation = m_generation] {
        auto result = std::make_shared<const CalibrationResult>(calibrate(samples, options));
        QMetaObject::invokeMethod(this, [this, result, generation] {
            m_refitRunning = false;
            // The fit of a session that is gone, or of one that stopped since (finished on
            // request with more samples): nothing of it may show.
            if (generation != m_generation || m_work.finished())
                return;
            m_work.collection().setFit(*result);
            m_work.calibrationChanged();
            const bool passed = m_work.collection().finished() && !m_work.finished();
            if (passed)
                m_work.finish(false, m_session.recordedSamples());
            Q_EMIT fitUpdated();
            if (passed)
                Q_EMIT finished();
        });
    });
}

} // namespace magbench
