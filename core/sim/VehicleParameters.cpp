#include "VehicleParameters.h"

#include "device/Mavlink.h"

#include <algorithm>
#include <cmath>

namespace magbench {
namespace {

constexpr std::uint8_t kInt8 = 2;  // MAV_PARAM_TYPE_INT8
constexpr std::uint8_t kInt16 = 4; // MAV_PARAM_TYPE_INT16
constexpr std::uint8_t kInt32 = mavlink::kParamTypeInt32;
constexpr std::uint8_t kReal32 = mavlink::kParamTypeReal32;

// ArduPilot's COMPASS_MIN/MAX_SCALE_FACTOR (CompassCalibrator.h; other versions: 0.85 … 1.4).
constexpr double kArduPilotMaxScale = 1.5;
constexpr double kArduPilotMinScale = 1.0 / kArduPilotMaxScale;
/// What an earlier calibration left, per compass: offsets (ArduPilot mG added, PX4 gauss
/// subtracted: the same physical correction), diagonal and off-diagonals.
struct Stale
{
    Eigen::Vector3d offsetMg, diag, offdiag;
};
const Stale kStale[VehicleParameters::kCompasses] = {
    {{-120.0, 45.0, 30.0}, {1.02, 0.985, 1.01}, {0.012, -0.008, 0.005}},
    {{60.0, -35.0, -80.0}, {0.99, 1.015, 1.0}, {-0.006, 0.004, 0.01}},
};

std::pair<double, double> rangeOf(std::uint8_t type)
{
    switch (type) {
    case kInt8:
        return {-128.0, 127.0};
    case kInt16:
        return {-32768.0, 32767.0};
    default:
        return {-2147483648.0, 2147483647.0};
    }
}

QByteArray axisName(const char* prefix, char axis, const char* suffix)
{
    return QByteArray(prefix) + axis + suffix;
}

} // namespace

VehicleParameters::VehicleParameters(Autopilot autopilot, VehicleStart start, double px4MinChange)
    : m_autopilot(autopilot), m_px4MinChange(px4MinChange)
{
    if (autopilot == Autopilot::ArduPilot) {
        addArduPilot(start);
    } else {
        addPx4(start);
        // PX4's parameter list is sorted by name.
        std::sort(m_params.begin(), m_params.end(),
                  [](const VehicleParam& a, const VehicleParam& b) { return a.name < b.name; });
        for (int c = 0; c < kCompasses; ++c)
            px4Update(c); // at boot: Reset(), then the slot of its device id
    }
}

void VehicleParameters::add(const char* name, std::uint8_t type, double value)
{
    if (type == kReal32)
        value = static_cast<float>(value);
    m_params.push_back({QByteArray(name), type, value});
}

void VehicleParameters::addArduPilot(VehicleStart start)
{
    // A handful of the vehicle's others, then AP_Compass's var_info (group order). The firmware
    // holds the parameters of three compasses whatever is fitted: the third is absent (device
    // id 0), at its defaults.
    add("SYSID_THISMAV", kInt16, 1);    // notr
    add("SYSID_MYGCS", kInt16, 255);    // notr
    add("FRAME_CLASS", kInt8, 1);       // notr
    add("FRAME_TYPE", kInt8, 1);        // notr
    add("AHRS_ORIENTATION", kInt8, 0);  // notr
    add("LOG_BITMASK", kInt32, 176126); // notr
    auto stale = [&](int c) { return start == VehicleStart::Stale && c < kCompasses; };
    const char* const number[kArduPilotSlots] = {"", "2", "3"};
    for (int c = 0; c < kArduPilotSlots; ++c) {
        const QByteArray ofs = QByteArray("COMPASS_OFS") + number[c] + '_'; // notr
        for (int a = 0; a < 3; ++a)
            add((ofs + "XYZ"[a]).constData(), kReal32, stale(c) ? kStale[c].offsetMg[a] : 0.0);
        if (c == 0) {
            add("COMPASS_DEC", kReal32, 0);    // notr
            add("COMPASS_LEARN", kInt8, 0);    // notr
            add("COMPASS_USE", kInt8, 1);      // notr
            add("COMPASS_AUTODEC", kInt8, 1);  // notr
            add("COMPASS_MOTCT", kInt8, 0);    // notr
            add("COMPASS_MOT_X", kReal32, 0);  // notr
            add("COMPASS_MOT_Y", kReal32, 0);  // notr
            add("COMPASS_MOT_Z", kReal32, 0);  // notr
            add("COMPASS_ORIENT", kInt8, 0);   // notr
            add("COMPASS_EXTERNAL", kInt8, 0); // notr
        }
    }
    add("COMPASS_DEV_ID", kInt32, deviceId(Autopilot::ArduPilot, 0));  // notr
    add("COMPASS_DEV_ID2", kInt32, deviceId(Autopilot::ArduPilot, 1)); // notr
    add("COMPASS_USE2", kInt8, 1);                                     // notr
    add("COMPASS_ORIENT2", kInt8, 0);                                  // notr
    add("COMPASS_EXTERN2", kInt8, 0);                                  // notr
    add("COMPASS_DEV_ID3", kInt32, 0);                                 // notr
    add("COMPASS_USE3", kInt8, 1);                                     // notr
    add("COMPASS_ORIENT3", kInt8, 0);                                  // notr
    add("COMPASS_EXTERN3", kInt8, 0);                                  // notr
    for (int c = 0; c < kArduPilotSlots; ++c) {
        const QByteArray dia = QByteArray("COMPASS_DIA") + number[c] + '_'; // notr
        const QByteArray odi = QByteArray("COMPASS_ODI") + number[c] + '_'; // notr
        for (int a = 0; a < 3; ++a)
            add((dia + "XYZ"[a]).constData(), kReal32, stale(c) ? kStale[c].diag[a] : 1.0);
        for (int a = 0; a < 3; ++a)
            add((odi + "XYZ"[a]).constData(), kReal32, stale(c) ? kStale[c].offdiag[a] : 0.0);
    }
    add("COMPASS_OFFS_MAX", kInt16, 1800); // notr
    add("COMPASS_SCALE", kReal32, 0);      // notr
    add("COMPASS_SCALE2", kReal32, 0);     // notr
    add("COMPASS_SCALE3", kReal32, 0);     // notr
    add("COMPASS_ENABLE", kInt8, 1);       // notr
    add("COMPASS_CAL_FIT", kReal32, 16);   // notr
}

void VehicleParameters::addPx4(VehicleStart start)
{
    add("MAV_SYS_ID", kInt32, 1);       // notr
    add("MAV_COMP_ID", kInt32, 1);      // notr
    add("MAV_TYPE", kInt32, 2);         // notr
    add("SYS_AUTOSTART", kInt32, 4001); // notr
    add("SYS_AUTOCONFIG", kInt32, 0);   // notr
    add("SENS_MAG_MODE", kInt32, 1);    // notr
    add("CAL_MAG_SIDES", kInt32, 63);   // notr
    add("CAL_MAG_ROT_AUTO", kInt32, 1); // notr
    add("CAL_MAG_COMP_TYP", kInt32, 0); // notr
    // Four calibration slots, whatever is fitted: slots 2 and 3 unused (ID 0), at defaults.
    for (int c = 0; c < kPx4Slots; ++c) {
        const bool stale = start == VehicleStart::Stale && c < kCompasses;
        const QByteArray p = "CAL_MAG" + QByteArray::number(c) + '_'; // notr
        add((p + "ID").constData(), kInt32, c < kCompasses ? deviceId(Autopilot::Px4, c) : 0);
        add((p + "PRIO").constData(), kInt32, -1);
        add((p + "ROT").constData(), kInt32, -1);
        for (int a = 0; a < 3; ++a) {
            const char axis = "XYZ"[a];
            // The same physical correction as ArduPilot's stale one: OFF = −OFS, in gauss.
            add(axisName(p, axis, "OFF").constData(), kReal32,
                stale ? -kStale[c].offsetMg[a] / 1000.0 : 0.0);
            add(axisName(p, axis, "SCALE").constData(), kReal32, stale ? kStale[c].diag[a] : 1.0);
            add(axisName(p, axis, "ODIAG").constData(), kReal32,
                stale ? kStale[c].offdiag[a] : 0.0);
            add(axisName(p, axis, "COMP").constData(), kReal32, 0.0);
        }
    }
}

int VehicleParameters::indexOf(const QByteArray& name) const
{
    for (int i = 0; i < count(); ++i) {
        if (m_params[i].name == name)
            return i;
    }
    return -1;
}

std::optional<double> VehicleParameters::value(const QByteArray& name) const
{
    const int i = indexOf(name);
    if (i < 0)
        return std::nullopt;
    return m_params[i].value;
}

double VehicleParameters::get(const QByteArray& name) const
{
    return value(name).value_or(0.0);
}

float VehicleParameters::wireValue(int index) const
{
    const VehicleParam& p = m_params[index];
    if (m_autopilot == Autopilot::Px4 && p.type == kInt32)
        return mavlink::floatOfBits(static_cast<std::uint32_t>(static_cast<std::int32_t>(p.value)));
    return static_cast<float>(p.value);
}

bool VehicleParameters::set(int index, float wire, std::uint8_t wireType, bool round3)
{
    VehicleParam& p = m_params[index];
    double v = 0.0;
    if (m_autopilot == Autopilot::ArduPilot) {
        // GCS_MAVLINK::handle_param_set: NaN and infinity are dropped, the type sent is not
        // looked at; AP_Param::set_float rounds an integer by ±0.01 and clamps it.
        if (!std::isfinite(wire))
            return false;
        v = wire;
        if (p.type != kReal32) {
            const auto [lo, hi] = rangeOf(p.type);
            v = std::trunc(std::clamp(v + (v < 0 ? -0.01 : 0.01), lo, hi));
        }
    } else {
        // PX4 MavlinkParametersManager: the type sent must be the parameter's, the value is
        // copied bytewise.
        if (wireType != p.type)
            return false;
        v = p.type == kInt32
                ? static_cast<double>(static_cast<std::int32_t>(mavlink::floatBits(wire)))
                : static_cast<double>(wire);
    }
    if (p.type == kReal32) {
        if (round3 && std::isfinite(v))
            v = std::round(v * 1000.0) / 1000.0;
        v = static_cast<float>(v);
    }
    p.value = v;
    m_px4Changed = m_autopilot == Autopilot::Px4;
    return true;
}

void VehicleParameters::sensorCycle()
{
    if (!m_px4Changed)
        return;
    m_px4Changed = false;
    for (int c = 0; c < kCompasses; ++c)
        px4Update(c); // parameter_update: every Magnetometer's ParametersUpdate()
}

std::uint32_t VehicleParameters::deviceId(Autopilot autopilot, int compass)
{
    if (autopilot == Autopilot::ArduPilot)
        return compass == 0 ? 97539u : 131874u;
    return compass == 0 ? 396825u : 462361u;
}

void VehicleParameters::px4Update(int compass)
{
    Px4Applied& a = m_px4[compass];
    const auto id = static_cast<std::int32_t>(deviceId(Autopilot::Px4, compass));
    int slot = -1;
    for (int n = 0; n < kPx4Slots && slot < 0; ++n) {             // FindCalibrationIndex
        if (get("CAL_MAG" + QByteArray::number(n) + "_ID") == id) // notr
            slot = n;
    }
    if (slot < 0) { // no calibration for this device id: Reset()
        a = Px4Applied{};
        return;
    }
    a.slot = slot;
    const QByteArray p = "CAL_MAG" + QByteArray::number(slot) + '_'; // notr
    auto vec = [&](const char* suffix) {
        return Eigen::Vector3d(get(axisName(p, 'X', suffix)), get(axisName(p, 'Y', suffix)),
                               get(axisName(p, 'Z', suffix)));
    };
    const Eigen::Vector3d offset = vec("OFF"), diag = vec("SCALE"), offdiag = vec("ODIAG");
    if ((a.offset - offset).norm() > m_px4MinChange && offset.allFinite())
        a.offset = offset;
    if ((a.scale.diagonal() - diag).norm() > m_px4MinChange && diag.allFinite() &&
        diag.minCoeff() > 0.0)
        a.scale.diagonal() = diag;
    const Eigen::Vector3d held(a.scale(0, 1), a.scale(0, 2), a.scale(1, 2));
    if ((held - offdiag).norm() > m_px4MinChange && offdiag.allFinite()) {
        a.scale(0, 1) = a.scale(1, 0) = offdiag[0];
        a.scale(0, 2) = a.scale(2, 0) = offdiag[1];
        a.scale(1, 2) = a.scale(2, 1) = offdiag[2];
    }
}

Eigen::Vector3d VehicleParameters::corrected(int compass, const Eigen::Vector3d& rawNt) const
{
    if (m_autopilot == Autopilot::Px4) {
        // Magnetometer::Correct: _rotation · (_scale · (data − _offset)), data in gauss; the
        // rotation is identity here (sensor frame = body frame).
        const Px4Applied& a = m_px4[compass];
        return a.scale * (rawNt / 1e5 - a.offset) * 1e5;
    }
    // AP_Compass_Backend::correct_field, in mGauss.
    const char* n = compass == 0 ? "" : "2";
    auto vec = [&](const char* group) {
        const QByteArray p = QByteArray("COMPASS_") + group + n + '_'; // notr
        return Eigen::Vector3d(get(p + 'X'), get(p + 'Y'), get(p + 'Z'));
    };
    Eigen::Vector3d dia = vec("DIA");
    const Eigen::Vector3d ofs = vec("OFS"), odi = vec("ODI");
    if (dia.isZero(0.0))
        dia.setOnes();
    Eigen::Vector3d mag = rawNt / 100.0 + ofs;
    const double scale = get(QByteArray("COMPASS_SCALE") + n); // notr
    if (scale >= kArduPilotMinScale && scale <= kArduPilotMaxScale)
        mag *= scale;
    Eigen::Matrix3d m;
    m << dia[0], odi[0], odi[1], //
        odi[0], dia[1], odi[2],  //
        odi[1], odi[2], dia[2];
    return m * mag * 100.0;
}

} // namespace magbench
