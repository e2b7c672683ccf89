#pragma once

#include "device/CalibrationPacket.h"
#include "device/Protocol.h"

#include <QByteArray>
#include <QByteArrayView>

#include <Eigen/Core>

#include <memory>
#include <optional>

namespace magbench {

/// One sample of the simulated sensor, for a responder that makes its own sample frames.
struct SimSample
{
    /// The sensor's output: the simulator's distorted field with its noise (nT), what a plain
    /// device streams.
    Eigen::Vector3d outputNt = Eigen::Vector3d::Zero();
    /// The field the sensor sees, in its frame, without errors or noise (nT); none when
    /// replaying a recording.
    std::optional<Eigen::Vector3d> trueNt;
    /// The rotation from the world frame (north-east-down) to the sensor's; none when replaying.
    std::optional<Eigen::Matrix3d> attitude;
};

/// What the host's commands may change in a simulated device's stream.
struct StreamControl
{
    Protocol protocol = Protocol::MotionCal; ///< HMR2300 switches ASCII ↔ binary
    bool streaming = true;                   ///< HMR2300: *ddC starts, ESC stops
    double rateHz = 100.0;                   ///< HMR2300: *ddR=nnn
    int polls = 0;                           ///< HMR2300: *ddP asks for one sample each
    int lostCalibrationPackets = 0;          ///< packets still to be lost (a line fault)
};

/// How a simulated MotionCal firmware takes the calibration packet and echoes what it holds.
/// The real ones (docs/export-formats.md, "Write-back timing") read one byte per pass of their
/// loop() and print Cal1: at pass 50 and Cal2: at pass 100 of a cycle of about 100 passes.
enum class EchoModel {
    Immediate, ///< takes every byte at once, echoes a stored packet at once, nothing periodic
    Nxp,       ///< PJRC NXPMotionSense CalibrateSensors: a stored packet is echoed at once (both
               ///< lines, in the pass that stored it), and the cycle starts over
    Adafruit,  ///< the Adafruit AHRS/SensorLab calibration sketch: the cycle runs on
    Silent,    ///< reads and stores as Adafruit does, and never echoes
};

/// A firmware that echoes what it likes: the faults a write-back must never call confirmed.
enum class EchoFault {
    None,
    Reboot,  ///< echoes the new Cal1: (with a loop: the new pair), "reboots" (never stored)
             ///< and echoes the old values on
    Stale,   ///< echoes the new Cal1:, an old Cal1:, then the new Cal2: (it holds old Cal1 half)
    Split,   ///< stores only the Cal1 half of the 1st, 3rd … packet, only the Cal2 half of the
             ///< 2nd, 4th … (the other half back to what it held before the first)
    Late,    ///< stores at once, echoes `echoDelayMs` later
    Partial, ///< stores, and from then on prints Cal1: only
};

/// The firmware's loop, for the models that have one.
struct FirmwareLoop
{
    EchoModel model = EchoModel::Immediate;
    int passMs = 20;   ///< one loop() pass: delay(10) plus the sensor reads and USB printing
    int startPass = 0; ///< where in its 100-pass echo cycle the firmware starts
    EchoFault fault = EchoFault::None;
    int echoDelayMs = 7000; ///< EchoFault::Late
    /// What a fresh device holds: zero offsets, 50 µT, identity; with `imuOffsets` the
    /// accelerometer and gyro offsets a real unit's earlier calibration left (non-zero).
    bool imuOffsets = false;
};

/// The firmware's side of the conversation: takes what the host sends, answers as the real
/// firmware would.
class DeviceResponder
{
public:
    virtual ~DeviceResponder() = default;
    /// Host bytes in (split anywhere), reply bytes out.
    virtual QByteArray onHostBytes(QByteArrayView bytes, StreamControl& control) = 0;
    /// The firmware's loop pass, in ms; 0: it has none (everything happens in onHostBytes).
    virtual int passMs() const { return 0; }
    /// One pass of the firmware's loop: what it prints.
    virtual QByteArray onPass(StreamControl&) { return {}; }
    /// Calibration packets stored so far (each a rewrite of the device's memory).
    virtual int calibrationsStored() const { return 0; }
    /// The calibration the device holds (a fresh device: zero offsets, 50 µT, identity).
    virtual CalibrationPacket held() const { return {}; }
    /// The bytes of one sample as the firmware sends it; by default the protocol's own frame
    /// of the sensor's output (encodeSample of rawFromNt). Empty: nothing is sent this time.
    virtual QByteArray sampleBytes(const SimSample& sample, StreamControl& control);

    /// The responder of a protocol's firmware (one that ignores everything for plain CSV).
    static std::unique_ptr<DeviceResponder> make(Protocol protocol, const FirmwareLoop& loop = {});
};

} // namespace magbench
