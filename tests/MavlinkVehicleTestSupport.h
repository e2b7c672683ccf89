#pragma once
// What tst_mavlink_vehicle drives the simulated flight controller with: a ground station's end
// of a MavlinkVehicle, frames built by the codec, a calibration written as parameters, and the
// spread of |B| the vehicle sends.
#include "device/Mavlink.h"
#include "model/PaperModel.h"
#include "sim/EarthField.h"
#include "sim/MavlinkVehicle.h"
#include "sim/Trajectory.h"

#include <Eigen/Eigenvalues>

#include <QString>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace vehicletest {

using namespace magbench;
namespace mav = magbench::mavlink;

constexpr std::uint8_t kGcsSystem = 255, kGcsComponent = 190;
constexpr std::uint8_t kInt8 = 2;

/// A ground station's end of a vehicle driven directly.
struct Bench
{
    explicit Bench(const VehicleConfig& c) : vehicle(c) { control.protocol = Protocol::Mavlink; }
    MavlinkVehicle vehicle;
    StreamControl control;
    mav::Parser parser;

    std::vector<mav::Frame> frames(const QByteArray& bytes)
    {
        std::vector<mav::Frame> f;
        parser.feed(bytes, f);
        return f;
    }
    template <class M> std::vector<mav::Frame> send(const M& m)
    {
        const QByteArray bytes = mav::encodeFrame(mav::frameOf(m, kGcsSystem, kGcsComponent));
        return frames(vehicle.onHostBytes(bytes, control));
    }
    std::vector<mav::Frame> passes(int n)
    {
        QByteArray out;
        for (int i = 0; i < n; ++i)
            out += vehicle.onPass(control);
        return frames(out);
    }
    /// One pass of the firmware's loop: PX4 takes the parameters changed since the last.
    void cycle() { passes(1); }
};

inline VehicleConfig config(Autopilot a, VehicleFault f = VehicleFault::None,
                            VehicleStart s = VehicleStart::Factory)
{
    VehicleConfig c;
    c.autopilot = a;
    c.fault = f;
    c.start = s;
    return c;
}

inline std::vector<mav::ParamValue> paramValues(const std::vector<mav::Frame>& frames)
{
    std::vector<mav::ParamValue> v;
    for (const auto& f : frames) {
        if (f.messageId == mav::kParamValue)
            v.push_back(mav::ParamValue::parse(f.payload));
    }
    return v;
}

inline int countOf(const std::vector<mav::Frame>& frames, std::uint32_t id)
{
    return static_cast<int>(std::count_if(frames.begin(), frames.end(),
                                          [id](const mav::Frame& f) { return f.messageId == id; }));
}

inline mav::ParamSet paramSet(const QByteArray& name, float value,
                              std::uint8_t type = mav::kParamTypeReal32, std::uint8_t target = 1)
{
    mav::ParamSet s;
    s.targetSystem = target;
    s.targetComponent = 1;
    s.paramId = name;
    s.paramValue = value;
    s.paramType = type;
    return s;
}

inline mav::ParamRequestRead paramRead(const QByteArray& name, int index = -1)
{
    mav::ParamRequestRead r;
    r.targetSystem = 1;
    r.targetComponent = 1;
    r.paramId = name;
    r.paramIndex = static_cast<std::int16_t>(index);
    return r;
}

inline mav::CommandLong setInterval(double messageId, double intervalUs)
{
    mav::CommandLong c;
    c.targetSystem = 1;
    c.targetComponent = 1;
    c.command = mav::kCmdSetMessageInterval;
    c.params[0] = static_cast<float>(messageId);
    c.params[1] = static_cast<float>(intervalUs);
    return c;
}

/// A calibration B = A·(raw − h) (nT) written as the autopilot's parameters of `compass`, each
/// PARAM_SET answered with the value sent (with `cycleEach`, a firmware loop pass after each);
/// empty when all went so.
inline QString writeCalibration(Bench& b, int compass, const Eigen::Matrix3d& a,
                                const Eigen::Vector3d& h, bool cycleEach = false)
{
    std::vector<std::pair<QByteArray, double>> values;
    const char* axes = "XYZ";
    const Eigen::Vector3d off(a(0, 1), a(0, 2), a(1, 2));
    if (b.vehicle.config().autopilot == Autopilot::ArduPilot) {
        const QByteArray n = compass == 0 ? "" : "2";
        for (int i = 0; i < 3; ++i) {
            values.push_back({"COMPASS_OFS" + n + '_' + axes[i], -h[i] / 100.0});
            values.push_back({"COMPASS_DIA" + n + '_' + axes[i], a(i, i)});
            values.push_back({"COMPASS_ODI" + n + '_' + axes[i], off[i]});
        }
        values.push_back({"COMPASS_SCALE" + n, 0.0});
    } else {
        const QByteArray p = "CAL_MAG" + QByteArray::number(compass) + '_';
        for (int i = 0; i < 3; ++i) {
            values.push_back({p + axes[i] + "OFF", h[i] / 1e5});
            values.push_back({p + axes[i] + "SCALE", a(i, i)});
            values.push_back({p + axes[i] + "ODIAG", off[i]});
        }
    }
    for (const auto& [name, value] : values) {
        const auto reply = paramValues(b.send(paramSet(name, static_cast<float>(value))));
        if (reply.size() != 1 || reply[0].paramId != name ||
            reply[0].paramValue != static_cast<float>(value))
            return "no PARAM_VALUE " + QString::fromLatin1(name) + " = " + QString::number(value);
        if (cycleEach)
            b.cycle();
    }
    return {};
}

/// |B| as the vehicle sends it (SCALED_IMU, SCALED_IMU2) over orientations of the sphere.
struct Spread
{
    double mean[2] = {0, 0}, sd[2] = {0, 0};
    int n[2] = {0, 0};
};
inline Spread spread(Bench& b, const PaperModel& model, double noiseNt, std::uint64_t seed)
{
    const EarthField field = EarthField::paper();
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, noiseNt);
    std::vector<double> m[2];
    for (const Eigen::Matrix3d& r : trajectory::sphere(1500, seed)) {
        SimSample s;
        s.trueNt = r * field.worldVector();
        s.attitude = r;
        s.outputNt = model.output(*s.trueNt) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
        for (const auto& f : b.frames(b.vehicle.sampleBytes(s, b.control))) {
            if (f.messageId != mav::kScaledImu && f.messageId != mav::kScaledImu2)
                continue;
            const auto imu = mav::ScaledImu::parse(f.messageId, f.payload);
            const Eigen::Vector3d nt(imu.mag[0] * 100.0, imu.mag[1] * 100.0, imu.mag[2] * 100.0);
            m[f.messageId == mav::kScaledImu ? 0 : 1].push_back(nt.norm());
        }
    }
    Spread out;
    for (int c = 0; c < 2; ++c) {
        out.n[c] = static_cast<int>(m[c].size());
        double sum = 0, sq = 0;
        for (double v : m[c])
            sum += v;
        out.mean[c] = sum / std::max<std::size_t>(1, m[c].size());
        for (double v : m[c])
            sq += (v - out.mean[c]) * (v - out.mean[c]);
        out.sd[c] = std::sqrt(sq / std::max<std::size_t>(1, m[c].size()));
    }
    return out;
}

inline Eigen::Matrix3d symmetricSqrt(const Eigen::Matrix3d& m)
{
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).operatorSqrt();
}

} // namespace vehicletest
