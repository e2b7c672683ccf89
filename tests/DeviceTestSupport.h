#pragma once

#include "sim/VirtualDevice.h"

#include <atomic>
#include <thread>

namespace testsupport {

/// The simulated magnetometer on a pty of its own, streaming from a thread until it goes out of
/// scope (which is a pulled cable to whoever has its port open).
struct RunningDevice
{
    explicit RunningDevice(const magbench::VirtualDeviceConfig& c) : device(c)
    {
        thread = std::thread([this] { device.run(stop); });
    }
    ~RunningDevice()
    {
        stop.store(true);
        thread.join();
    }
    magbench::VirtualDevice device;
    std::atomic<bool> stop{false};
    std::thread thread;
};

} // namespace testsupport
