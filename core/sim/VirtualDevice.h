#pragma once

#include "DeviceResponder.h"
#include "MavlinkVehicle.h"
#include "PseudoTerminal.h"
#include "Simulator.h"
#include "TumbleMotion.h"
#include "device/Protocol.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace magbench {

/// How the simulated magnetometer moves.
enum class DeviceMotion {
    Tumble, ///< a hand turning it at random
    Sphere, ///< random orientations over the whole sphere, one per sample
    Sweep,  ///< the paper's sweep about z, repeated
    Shake,  ///< the paper's dynamic shake between 1° and 2°
    Yaw,    ///< a turn about z only
    Guided, ///< an operator who turns towards the direction the guidance asks for
};

/// Settings of the simulated magnetometer.
struct VirtualDeviceConfig
{
    Protocol protocol = Protocol::MotionCal;
    double rateHz = 100.0;
    DeviceMotion motion = DeviceMotion::Tumble;
    SimulatorConfig sensor; ///< field, error parameters, noise, seed
    /// Stream these samples (raw output in nT) over and over instead of simulating.
    std::vector<Eigen::Vector3d> replay;
    /// Stop after this many samples (0: until stopped).
    long long maxSamples = 0;
    /// Faults: a burst of random bytes after every n-th sample (0: none).
    int garbageEvery = 0;
    /// Faults: the first n calibration packets are lost on the line (no echo), as noise would.
    int lostCalibrationPackets = 0;
    /// The baud rate the device's UART runs at; a client at another rate reads garbage, as on
    /// a real line. 0: any rate works (the usual for a pty).
    int deviceBaud = 0;
    /// Keep a copy of everything sent as samples (for tests comparing both ends).
    bool keepSent = false;
    /// Simulated seconds of motion per real second: a demo can turn faster than a hand.
    double motionTimeScale = 1.0;
    /// How fast the operator turns (Tumble and Guided), degrees per simulated second.
    double turnRateDegPerS = 60.0;
    /// MotionCal firmware: how the calibration packet is read and echoed.
    FirmwareLoop firmware;
    /// Called (on the device's thread) each time a calibration packet is stored.
    std::function<void(const CalibrationPacket& stored, int count)> onCalibrationStored;
    /// A simulated flight controller (MavlinkVehicle) instead of a bare sensor: the protocol is
    /// then Protocol::Mavlink, and the vehicle's imuRateHz, noiseNt and seed are taken from
    /// rateHz, sensor.noiseNt and sensor.seed.
    std::optional<VehicleConfig> vehicle;
};

/// The built-in simulated magnetometer on a pseudo-terminal: streams the simulator's samples as
/// the device's firmware would, at the given rate, and answers like the firmware (HMR2300
/// commands; the MotionCal calibration packet with its Cal1:/Cal2: echo; a MAVLink autopilot's
/// parameters and message rates).
class VirtualDevice
{
public:
    explicit VirtualDevice(const VirtualDeviceConfig& config);
    ~VirtualDevice();

    bool isOpen() const { return m_pty.isOpen(); }
    QString errorString() const { return m_pty.errorString(); }
    /// The path a client opens.
    QString path() const { return m_pty.slavePath(); }

    /// Streams until `stop` is set or maxSamples are sent; call from a thread of its own.
    void run(const std::atomic<bool>& stop);
    /// Ends the device side, as a pulled cable does.
    void disconnect() { m_pty.close(); }

    /// Guided motion: the field direction (sensor frame) the operator should turn towards.
    void setOperatorTarget(const Eigen::Vector3d& direction);

    long long samplesSent() const { return m_sent.load(); }
    /// Calibration packets the firmware stored (each a rewrite of its memory).
    int calibrationsStored() const { return m_stored.load(); }
    /// Bytes of every sample sent, in order (with keepSent).
    QByteArray sentSampleBytes() const;
    /// Steady-clock time (ns) each sample was written (with keepSent).
    std::vector<std::int64_t> sendTimesNs() const;

private:
    SimSample nextSample(double dt);
    Eigen::Matrix3d guidedStep(double dt);
    QByteArray scrambled(const QByteArray& bytes);
    void noteStored();

    VirtualDeviceConfig m_config;
    PseudoTerminal m_pty;
    PaperModel m_model;
    TumbleMotion m_tumble;
    Trajectory m_cycle; ///< the finite trajectories, repeated
    std::size_t m_index = 0;
    std::unique_ptr<DeviceResponder> m_responder;
    std::mt19937_64 m_rng;
    std::atomic<long long> m_sent{0};
    std::atomic<int> m_stored{0};
    mutable std::mutex m_sentMutex;
    QByteArray m_sentBytes;
    std::vector<std::int64_t> m_sendTimes;
    Eigen::Matrix3d m_guided = Eigen::Matrix3d::Identity();
    std::optional<Eigen::Vector3d> m_target;
    Eigen::Vector3d m_wander = Eigen::Vector3d::UnitX();
};

} // namespace magbench
