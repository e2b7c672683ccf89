#pragma once

#include "CollectionSession.h"
#include "device/DeviceSession.h"
#include "sim/VirtualDevice.h"

#include <QObject>
#include <QThreadPool>
#include <QTimer>

#include <atomic>
#include <memory>
#include <thread>

namespace magbench {

/// The bench job without a window: a device session (a real port, or the built-in simulated
/// magnetometer on a pty), the guided collection fed from it, and refits in a worker thread.
/// The window and the headless demo both drive one; it owns the threads, they only show.
class BenchController : public QObject
{
    Q_OBJECT

public:
    explicit BenchController(const CollectionOptions& options = {}, QObject* parent = nullptr);
    ~BenchController() override;

    /// The built-in bench: a guided operator turning a sensor with errors drawn from `seed`, 30 nT
    /// of noise, in a 50 000 nT field at 60° inclination (the reference the collection is given).
    static VirtualDeviceConfig simulatedBench(double rateHz = 200.0, double speed = 2.0,
                                              std::uint64_t seed = 7);

    /// Connects to a port.
    bool connectPort(const SessionOptions& options, QString* error);
    /// Starts the built-in simulated magnetometer on a pty and connects to it through the real
    /// serial stack. `guided`: its operator follows the guidance.
    bool connectSimulated(const VirtualDeviceConfig& config, QString* error);
    void disconnectDevice();
    /// Finishes on request: fits what was accepted now and stops collecting, the gates as they
    /// stand. False when there is not enough to fit (fewer than 20 samples).
    bool finishNow();
    /// Starts the collection afresh (the samples received so far are kept in the session).
    void restartCollection();

    const CollectionOptions& options() const { return m_options; }
    DeviceSession& session() { return m_session; }
    const CollectionSession& collection() const { return m_collection; }
    VirtualDevice* simulatedDevice() { return m_device.get(); }
    bool refitRunning() const { return m_refitRunning; }

Q_SIGNALS:
    void stateChanged(magbench::LinkState state, const QString& message);
    /// A lost device is being reconnected; the samples and the collection so far are kept.
    void reconnecting(const QString& message);
    void stepChanged(int index);
    /// A background refit finished and the collection took it.
    void fitUpdated();
    /// Every gate passes.
    void finished();

private:
    void onSamples();
    void startRefit();
    void stopDevice();
    void reconnect();

    CollectionOptions m_options;
    DeviceSession m_session;
    CollectionSession m_collection;
    std::unique_ptr<VirtualDevice> m_device;
    std::atomic<bool> m_stopDevice{false};
    std::thread m_deviceThread;
    std::size_t m_taken = 0;
    int m_lastStep = -1;
    bool m_refitRunning = false;
    bool m_finished = false;
    QThreadPool m_pool;
    bool m_wantConnected = false; ///< a lost link is reopened until the user disconnects
    std::optional<VirtualDeviceConfig> m_simulated;
    QTimer* m_retry = nullptr;
};

} // namespace magbench
