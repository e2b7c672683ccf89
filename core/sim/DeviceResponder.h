#pragma once

#include "device/Protocol.h"

#include <QByteArray>
#include <QByteArrayView>

#include <memory>

namespace magbench {

/// What the host's commands may change in a simulated device's stream.
struct StreamControl
{
    Protocol protocol = Protocol::MotionCal; ///< HMR2300 switches ASCII ↔ binary
    bool streaming = true;                   ///< HMR2300: *ddC starts, ESC stops
    double rateHz = 100.0;                   ///< HMR2300: *ddR=nnn
    int polls = 0;                           ///< HMR2300: *ddP asks for one sample each
    int lostCalibrationPackets = 0;          ///< packets still to be lost (a line fault)
};

/// The firmware's side of the conversation: takes what the host sends, answers as the real
/// firmware would.
class DeviceResponder
{
public:
    virtual ~DeviceResponder() = default;
    /// Host bytes in (split anywhere), reply bytes out.
    virtual QByteArray onHostBytes(QByteArrayView bytes, StreamControl& control) = 0;

    /// The responder of a protocol's firmware (one that ignores everything for plain CSV).
    static std::unique_ptr<DeviceResponder> make(Protocol protocol);
};

} // namespace magbench
