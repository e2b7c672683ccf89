#pragma once

#include "DeviceResponder.h"
#include "VehicleParameters.h"
#include "device/Mavlink.h"

#include <Eigen/Core>

#include <QByteArray>

#include <cstdint>
#include <functional>
#include <map>
#include <random>
#include <vector>

namespace magbench {

/// A vehicle that misbehaves, for tests of a ground station's parameter writes.
enum class VehicleFault {
    None,
    Rounds,  ///< stores and answers a float rounded to 3 decimals
    Refuses, ///< answers PARAM_SET with the old value and keeps it
    Silent,  ///< never answers PARAM_SET, but stores
    Flood,   ///< also sends ATTITUDE and GPS_RAW_INT at 50 Hz each
};

/// Settings of the simulated flight controller.
struct VehicleConfig
{
    Autopilot autopilot = Autopilot::ArduPilot;
    VehicleFault fault = VehicleFault::None;
    VehicleStart start = VehicleStart::Factory;
    // VirtualDevice fills these three from its own settings (rateHz, sensor.noiseNt, seed).
    double imuRateHz = 50.0; ///< SCALED_IMU and SCALED_IMU2 at start (and their "default")
    double noiseNt = 0.0;    ///< compass 2's own Gaussian noise per axis (nT)
    std::uint64_t seed = 1;
    /// PX4 takes a new offset, scale or off-diagonal vector only when it differs from the one
    /// in use by more than this (PX4's own 0.01; 0: every change).
    double px4MinChange = 0.01;
    /// Called (on the device's thread) each time a PARAM_SET stored a value: name, value held.
    std::function<void(const QByteArray& name, double value)> onParameterStored;
};

/// A simulated ArduPilot or PX4 autopilot on MAVLink v2 (system 1, component 1), as a
/// DeviceResponder: HEARTBEAT at 1 Hz, a STATUSTEXT banner at start, the parameters of two
/// compasses (VehicleParameters) through PARAM_REQUEST_LIST / _READ / PARAM_SET, message rates
/// through COMMAND_LONG MAV_CMD_SET_MESSAGE_INTERVAL and REQUEST_DATA_STREAM, and each sample as
/// SCALED_IMU (compass 1: the simulator's output) and SCALED_IMU2 (compass 2: the same true
/// field through a distortion of its own), magnetometers in mgauss, each corrected by the
/// vehicle's own parameters as its firmware does. Answers only frames addressed to it (target
/// system 1 or 0, target component 1 or 0).
class MavlinkVehicle : public DeviceResponder
{
public:
    static constexpr std::uint8_t kSystemId = 1;
    static constexpr std::uint8_t kComponentId = 1;
    static constexpr int kPassMs = 10;

    explicit MavlinkVehicle(const VehicleConfig& config);

    QByteArray onHostBytes(QByteArrayView bytes, StreamControl& control) override;
    int passMs() const override { return kPassMs; }
    /// 10 ms of the vehicle's clock: HEARTBEAT, the banner, ATTITUDE/GPS_RAW_INT when due.
    QByteArray onPass(StreamControl& control) override;
    /// SCALED_IMU and SCALED_IMU2 (each when its rate has it due).
    QByteArray sampleBytes(const SimSample& sample, StreamControl& control) override;

    const VehicleConfig& config() const { return m_config; }
    /// A parameter's value as held (integers as integers); none for a name it does not have.
    std::optional<double> parameter(const QByteArray& name) const;
    /// Every parameter's name, in the order of its index.
    std::vector<QByteArray> parameterNames() const;
    const VehicleParameters& parameters() const { return m_params; }

    /// A PARAM_SET addressed to it, as received.
    struct ParamSetSeen
    {
        QByteArray name;
        float value = 0.0f; ///< the float as sent
        std::uint8_t type = 0;
        bool stored = false; ///< it changed what the vehicle holds
    };
    const std::vector<ParamSetSeen>& paramSetsReceived() const { return m_sets; }
    /// The rate a message is sent at now (Hz; 0: not sent).
    double messageRateHz(std::uint32_t messageId) const;

    /// Compass 2's own distortion (nT, body frame): raw₂ = matrix · B + offset + noise.
    static Eigen::Matrix3d secondCompassMatrix();
    static Eigen::Vector3d secondCompassOffsetNt();
    /// The firmware's banner: "ArduCopter V4.5.7 (…)" or "PX4 v1.15.0".
    QByteArray banner() const;

private:
    using Frame = mavlink::Frame;
    template <class M> QByteArray send(const M& message);
    QByteArray sendPayload(std::uint32_t id, const QByteArray& payload);
    bool addressedToUs(std::uint8_t system, std::uint8_t component) const;
    QByteArray handle(const Frame& frame, StreamControl& control);
    QByteArray paramValue(int index, bool asSetReply);
    QByteArray onParamSet(const mavlink::ParamSet& set);
    QByteArray onCommand(const mavlink::CommandLong& command, const Frame& frame,
                         StreamControl& control);
    void setImuRate(std::uint32_t id, double hz, StreamControl& control);
    /// The sample clock runs at the fastest IMU message's rate (none: no samples).
    void applyRates(StreamControl& control);
    QByteArray bannerFrames();
    QByteArray statusText(const QByteArray& text, std::uint8_t severity = 6);
    QByteArray heartbeat();
    QByteArray attitudeFrame();
    QByteArray gpsFrame();
    QByteArray imuFrame(std::uint32_t id, const Eigen::Vector3d& fieldNt);

    VehicleConfig m_config;
    VehicleParameters m_params;
    mavlink::Parser m_parser;
    std::vector<Frame> m_frames;
    std::vector<ParamSetSeen> m_sets;
    std::uint8_t m_sequence = 0;
    long long m_timeMs = 0; ///< since boot (the passes run so far)
    bool m_bannerSent = false;
    /// The messages sent on the vehicle's clock: interval (ms; 0 off) and when next due.
    struct Timed
    {
        long long intervalMs = 0, dueMs = 0;
    };
    std::map<std::uint32_t, Timed> m_timed;
    /// SCALED_IMU / SCALED_IMU2: rate (Hz; 0 off) and the share of a sample tick accumulated.
    struct ImuStream
    {
        double rateHz = 0.0, phase = 0.0;
    };
    std::map<std::uint32_t, ImuStream> m_imu;
    Eigen::Matrix3d m_attitude = Eigen::Matrix3d::Identity();
    std::mt19937_64 m_rng;
};

} // namespace magbench
