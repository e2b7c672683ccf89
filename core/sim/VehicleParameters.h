#pragma once

#include "device/AutopilotParams.h" // enum class Autopilot

#include <Eigen/Core>

#include <QByteArray>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace magbench {

/// What the vehicle holds when it starts.
enum class VehicleStart {
    Factory, ///< the firmware's defaults: no calibration
    Stale,   ///< an earlier calibration: non-zero offsets, a matrix slightly off identity
};

/// One parameter as the vehicle holds it.
struct VehicleParam
{
    QByteArray name;
    std::uint8_t type = 9; ///< MAV_PARAM_TYPE: 2 INT8, 4 INT16, 6 INT32, 9 REAL32
    double value = 0.0;    ///< a float's value (REAL32) or an integer's
};

/// A simulated autopilot's parameter store and its compass library: the real parameter names,
/// types and defaults (shared/docs/protocols.md §3) with two compasses fitted (the firmware's
/// parameters for the others are there, at defaults, device id 0), how PARAM_SET and
/// PARAM_VALUE carry each type on the wire, and the correction the firmware applies with what
/// it holds. Sensor frame = body frame (no COMPASS_ORIENT / CAL_MAGn_ROT rotation is applied).
///
/// ArduPilot: out_mG = M · s · (raw_mG + OFS), DIA = 0 (all three) read as 1, SCALE applied
/// only within [1/1.5, 1.5]; a change is in effect at once. PX4: out_G = S · (raw_G − OFF),
/// with the calibration slot whose CAL_MAGn_ID is the compass's device id (none: uncorrected);
/// changed parameters are read at the next sensor cycle (sensorCycle(): every change since the
/// last one together, as PX4's sensors module polls parameter_update), and each of offset,
/// scale and off-diagonals is taken over only when it differs from the one in use by more than
/// `px4MinChange` (0.01, as PX4's Magnetometer::set_offset/set_scale/set_offdiagonal do);
/// scales ≤ 0 are refused.
class VehicleParameters
{
public:
    static constexpr int kCompasses = 2;      ///< fitted
    static constexpr int kArduPilotSlots = 3; ///< COMPASS_*, COMPASS_*2, COMPASS_*3
    static constexpr int kPx4Slots = 4;       ///< CAL_MAG0_* … CAL_MAG3_*

    VehicleParameters(Autopilot autopilot, VehicleStart start, double px4MinChange = 0.01);

    Autopilot autopilot() const { return m_autopilot; }
    int count() const { return static_cast<int>(m_params.size()); }
    const VehicleParam& at(int index) const { return m_params[index]; }
    /// -1 when it has no parameter of that name.
    int indexOf(const QByteArray& name) const;
    std::optional<double> value(const QByteArray& name) const;

    /// The float a PARAM_VALUE carries for parameter `index`: ArduPilot sends every integer as
    /// a float number (numeric cast), PX4 sends an INT32's bytes in the float (bytewise).
    float wireValue(int index) const;
    /// Stores a PARAM_SET's value as the firmware takes it. ArduPilot: NaN/inf ignored, the
    /// type sent ignored, integers rounded (±0.01 then truncated) and clamped to their type.
    /// PX4: ignored unless the type sent is the parameter's (INT32 bytewise). With `round3`,
    /// a float is stored rounded to 3 decimals (a fault). False when nothing was stored.
    bool set(int index, float wire, std::uint8_t wireType, bool round3 = false);

    /// The device id of compass `compass` (0, 1): ArduPilot 97539 / 131874, PX4 396825 /
    /// 462361.
    static std::uint32_t deviceId(Autopilot autopilot, int compass);
    /// The firmware's sensor cycle: PX4 takes the parameters changed since the last one.
    void sensorCycle();
    /// What the firmware sends for compass `compass`'s raw field (nT, body frame): its own
    /// calibration, as in effect now, applied (nT).
    Eigen::Vector3d corrected(int compass, const Eigen::Vector3d& rawNt) const;

private:
    struct Px4Applied ///< what one PX4 Magnetometer object has taken from its CAL_MAGn slot
    {
        int slot = -1;
        Eigen::Vector3d offset = Eigen::Vector3d::Zero(); // gauss
        Eigen::Matrix3d scale = Eigen::Matrix3d::Identity();
    };
    void add(const char* name, std::uint8_t type, double value);
    void addArduPilot(VehicleStart start);
    void addPx4(VehicleStart start);
    double get(const QByteArray& name) const;
    void px4Update(int compass); ///< Magnetometer::ParametersUpdate

    Autopilot m_autopilot;
    double m_px4MinChange;
    bool m_px4Changed = false;
    std::vector<VehicleParam> m_params;
    std::array<Px4Applied, kCompasses> m_px4;
};

} // namespace magbench
