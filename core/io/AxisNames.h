#pragma once

#include <QByteArrayView>

#include <array>
#include <optional>
#include <vector>

namespace magbench {

/// The one rule by which a header names a magnetometer's axes, for a recording's CSV header and
/// for a serial text stream's header or labels alike: "x,y,z", "mx,my,mz", "Mag_X", "B1z_nT",
/// "magn.x [uT]", quoted or not. Accelerometer and gyro names ("ax", "gx") name none.
namespace axisnames {

/// The columns of x, y and z among the names; when several triples are named, the most
/// magnetometer-like ("mx" before "x") wins.
std::optional<std::array<int, 3>> columns(const std::vector<QByteArrayView>& names);

/// A name without the double quotes around it and the blanks inside them.
QByteArrayView unquoted(QByteArrayView name);

/// What the rule accepts, for messages (QCoreApplication::translate("recordings", kAccepted)).
constexpr const char* kAccepted = QT_TRANSLATE_NOOP(
    "recordings", "x,y,z, mx,my,mz, magx,…, bx,…, b1x,…, fieldx,… (optionally with a unit: x_nT, "
                  "mx [uT])");

} // namespace axisnames
} // namespace magbench
