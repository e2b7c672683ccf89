#include "VirtualDevice.h"

#include "DeviceResponder.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

namespace magbench {
namespace {

using Clock = std::chrono::steady_clock;

std::int64_t nowNs()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
        .count();
}

Trajectory cycleOf(DeviceMotion m, std::uint64_t seed)
{
    switch (m) {
    case DeviceMotion::Sphere:
        return trajectory::sphere(5000, seed);
    case DeviceMotion::Sweep:
        return trajectory::sweep(1.0, 1.0);
    case DeviceMotion::Shake:
        return trajectory::shake(1.0, 2.0, 2);
    case DeviceMotion::Yaw:
        return trajectory::yaw(360);
    case DeviceMotion::Tumble:
    case DeviceMotion::Guided:
        break;
    }
    return {};
}

std::unique_ptr<DeviceResponder> responderOf(const VirtualDeviceConfig& config)
{
    if (!config.vehicle)
        return DeviceResponder::make(config.protocol, config.firmware);
    VehicleConfig v = *config.vehicle;
    v.imuRateHz = config.rateHz;
    v.noiseNt = config.sensor.noiseNt;
    v.seed = config.sensor.seed;
    return std::make_unique<MavlinkVehicle>(v);
}

} // namespace

VirtualDevice::VirtualDevice(const VirtualDeviceConfig& config)
    : m_config(config), m_model(config.sensor.params, config.sensor.projection),
      m_tumble(config.sensor.seed, config.turnRateDegPerS),
      m_cycle(cycleOf(config.motion, config.sensor.seed)), m_responder(responderOf(config)),
      m_rng(config.sensor.seed ^ 0x5eed)
{
    if (m_config.vehicle)
        m_config.protocol = Protocol::Mavlink;
}

VirtualDevice::~VirtualDevice() = default;

SimSample VirtualDevice::nextSample(double dt)
{
    SimSample s;
    if (!m_config.replay.empty()) {
        s.outputNt = m_config.replay[m_index++ % m_config.replay.size()];
        return s;
    }
    Eigen::Matrix3d r;
    if (m_config.motion == DeviceMotion::Tumble)
        r = m_tumble.step(dt);
    else if (m_config.motion == DeviceMotion::Guided)
        r = guidedStep(dt);
    else
        r = m_cycle[m_index++ % m_cycle.size()];
    const Eigen::Vector3d b = r * m_config.sensor.field.worldVector();
    Eigen::Vector3d y = m_model.output(b);
    if (m_config.sensor.noiseNt > 0.0) {
        std::normal_distribution<double> n(0.0, m_config.sensor.noiseNt);
        for (int a = 0; a < 3; ++a)
            y[a] += n(m_rng);
    }
    s.outputNt = y;
    s.trueNt = b;
    s.attitude = r;
    return s;
}

void VirtualDevice::setOperatorTarget(const Eigen::Vector3d& direction)
{
    std::lock_guard lock(m_sentMutex);
    m_target = direction.normalized();
}

Eigen::Matrix3d VirtualDevice::guidedStep(double dt)
{
    std::optional<Eigen::Vector3d> target;
    {
        std::lock_guard lock(m_sentMutex);
        target = m_target;
    }
    const double step = m_config.turnRateDegPerS * M_PI / 180.0 * dt;
    const Eigen::Vector3d d = (m_guided * m_config.sensor.field.worldVector()).normalized();
    Eigen::Vector3d axis;
    if (target && std::acos(std::clamp(d.dot(*target), -1.0, 1.0)) > 2.0 * step &&
        d.cross(*target).norm() > 1e-9) {
        // Turn so that the field moves towards the asked-for direction in the sensor's frame.
        axis = d.cross(*target).normalized();
    } else {
        // There, or nothing asked: keep turning about a slowly wandering axis, as a hand does.
        std::normal_distribution<double> n;
        m_wander = (m_wander + 0.05 * Eigen::Vector3d(n(m_rng), n(m_rng), n(m_rng))).normalized();
        axis = m_wander;
    }
    m_guided = Eigen::AngleAxisd(step, axis).toRotationMatrix() * m_guided;
    m_guided = Eigen::Quaterniond(m_guided).normalized().toRotationMatrix(); // no drift
    return m_guided;
}

QByteArray VirtualDevice::scrambled(const QByteArray& bytes)
{
    // What a UART clocked at the wrong rate makes of a byte stream: other bytes, fewer or more.
    QByteArray out;
    std::uniform_int_distribution<int> b(0, 255);
    for (qsizetype i = 0; i < bytes.size(); i += 2)
        out.append(static_cast<char>(b(m_rng) | 0x80));
    return out;
}

void VirtualDevice::noteStored()
{
    const int stored = m_responder->calibrationsStored();
    if (stored == m_stored.load())
        return;
    m_stored.store(stored);
    if (m_config.onCalibrationStored)
        m_config.onCalibrationStored(m_responder->held(), stored);
}

void VirtualDevice::run(const std::atomic<bool>& stop)
{
    StreamControl control;
    control.protocol = m_config.protocol;
    control.rateHz = m_config.rateHz;
    control.lostCalibrationPackets = m_config.lostCalibrationPackets;
    auto next = Clock::now();
    // The firmware's loop passes (for the echo models that have them), beside the samples.
    const auto pass = std::chrono::milliseconds(m_responder->passMs());
    auto nextPass = next + pass;
    while (!stop.load() && m_pty.isOpen()) {
        const auto period = std::chrono::nanoseconds(
            static_cast<std::int64_t>(1e9 / std::max(0.001, control.rateHz)));
        // Wait for the next sample's time, answering the host and running the loop meanwhile.
        for (;;) {
            const auto wake = pass.count() > 0 ? std::min(next, nextPass) : next;
            const auto left =
                std::chrono::duration_cast<std::chrono::microseconds>(wake - Clock::now());
            const QByteArray host = m_pty.read(std::max<long long>(0, left.count()));
            QByteArray reply;
            if (!host.isEmpty())
                reply = m_responder->onHostBytes(host, control);
            for (int n = 0; pass.count() > 0 && Clock::now() >= nextPass; ++n) {
                reply += m_responder->onPass(control);
                nextPass += pass;
                if (n > 100) // after a stall: on from now, not a burst of passes
                    nextPass = Clock::now() + pass;
            }
            noteStored();
            if (!reply.isEmpty())
                m_pty.writeAll(reply);
            if (stop.load() || !m_pty.isOpen())
                return;
            if (Clock::now() >= next)
                break;
        }
        next += period;
        if (!control.streaming && control.polls == 0)
            continue;
        if (!control.streaming)
            --control.polls;
        const double dt = m_config.motionTimeScale / control.rateHz;
        const QByteArray frame = m_responder->sampleBytes(nextSample(dt), control);
        if (frame.isEmpty() && m_config.vehicle)
            continue; // nothing due this tick (a vehicle's slower messages)
        const bool clockedRight =
            m_config.deviceBaud == 0 || m_pty.clientBaud() == m_config.deviceBaud;
        const std::int64_t writtenNs = nowNs(); // before: the reader may be faster than us
        if (!m_pty.writeAll(clockedRight ? frame : scrambled(frame))) {
            if (!m_pty.isOpen())
                return;
            // Nobody reads (no program has the port open yet, or it was closed): as a real
            // device, it streams on into nothing, for whoever opens the port next.
            m_pty.discardUnread();
            continue;
        }
        const long long sent = ++m_sent;
        if (m_config.keepSent) {
            std::lock_guard lock(m_sentMutex);
            m_sentBytes.append(frame);
            m_sendTimes.push_back(writtenNs);
        }
        if (m_config.garbageEvery > 0 && sent % m_config.garbageEvery == 0) {
            // Line noise: random bytes, never a line end (so it cannot fake a frame end), closed
            // by a line end on the text protocols, as a glitch on a real line would be.
            QByteArray junk;
            std::uniform_int_distribution<int> b(0, 255);
            while (junk.size() < 37) {
                const char c = static_cast<char>(b(m_rng));
                if (c != '\r' && c != '\n')
                    junk.append(c);
            }
            if (control.protocol != Protocol::Hmr2300Binary)
                junk.append("\r\n");
            m_pty.writeAll(junk);
        }
        if (m_config.maxSamples > 0 && sent >= m_config.maxSamples)
            return;
        // After a stall, catch up without a burst larger than a tenth of a second.
        if (Clock::now() - next > std::chrono::milliseconds(100))
            next = Clock::now();
    }
}

QByteArray VirtualDevice::sentSampleBytes() const
{
    std::lock_guard lock(m_sentMutex);
    return m_sentBytes;
}

std::vector<std::int64_t> VirtualDevice::sendTimesNs() const
{
    std::lock_guard lock(m_sentMutex);
    return m_sendTimes;
}

} // namespace magbench
