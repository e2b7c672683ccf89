#pragma once

#include "CalibrationSession.h"
#include "device/DeviceSession.h"
#include "history/SessionStore.h"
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

    /// Where the samples of the session come from.
    enum class Source { None, Port, Simulated };

    /// The options of the sessions started from now on (the bench's reference field, gates…).
    void setOptions(const CollectionOptions& options);
    /// Keeps every live session from now on in this store (a folder each: every byte and every
    /// sample as they arrive), pruned to limitBytes (0: no limit) as each session starts. An
    /// empty root keeps nothing.
    void setSessionStore(const QString& root, qint64 limitBytes);
    const std::optional<SessionStore>& sessionStore() const { return m_store; }
    /// The rows of the session's flight recording so far, written out to the file first (so
    /// that reading it back finds them all).
    long long recordedNow()
    {
        m_session.flushRecording();
        return m_session.recordedSamples();
    }
    /// The session on show was saved as `profilePath` under `sensorId`: the session knows it,
    /// and so does its folder's manifest. False with a message when the manifest cannot be
    /// written (the session counts as saved all the same: the profile is there).
    bool noteSaved(const QString& profilePath, const QString& sensorId, QString* error);
    /// What the last pruning did (the store over its limit with unsaved sessions is said).
    const PruneResult& lastPrune() const { return m_pruned; }
    /// Connects to a port: a new session (collection, coverage, motion, fits, verdict). A port
    /// that is not there or not ours is refused before anything changes: false with the reason,
    /// and the session on show stays as it was.
    bool connectPort(const SessionOptions& options, QString* error);
    /// Starts the built-in simulated magnetometer on a pty and connects to it through the real
    /// serial stack: a new session, fitted to the simulator's own field (for this session only).
    bool connectSimulated(const VirtualDeviceConfig& config, QString* error);
    /// Closes the port; also stops waiting for a lost one to come back.
    void disconnectDevice();
    /// Finishes on request: fits what was accepted now and stops collecting, the gates as they
    /// stand. False when there is not enough to fit (fewer than 20 samples).
    bool finishNow();
    /// Stops feeding the collection (a recording is on show instead) until the next session.
    void pauseCollection() { m_paused = true; }
    bool paused() const { return m_paused; }
    /// A new session on the same source (the samples received so far stay in the device
    /// session; the collection starts from nothing, its flight recording in a new folder).
    void restartCollection();
    /// A calibrated recording goes on show: the new session, with nothing of the live one
    /// (whose recording stays kept), and the collection paused until the next session.
    void showRecording(std::shared_ptr<const RecordingCalibration> run,
                       std::shared_ptr<const LiveTraces> traces, const QString& path,
                       const QString& referenceSource);

    /// The options of the session on show (its reference field and where it came from).
    const CollectionOptions& options() const { return m_sessionOptions; }
    Source source() const { return m_source; }
    /// The collection has ended: every gate passed, or it was finished on request.
    bool stopped() const { return m_work.finished(); }
    bool finishedOnRequest() const { return m_work.finishedOnRequest(); }
    /// A lost link is being waited for (it was open, then went away).
    bool reconnectingNow() const { return m_retry->isActive() || m_waiting; }
    DeviceSession& session() { return m_session; }
    const CollectionSession& collection() const { return m_work.collection(); }
    /// The session on show: what it is of, its flight recording, what left it.
    CalibrationSession& work() { return m_work; }
    const CalibrationSession& work() const { return m_work; }
    VirtualDevice* simulatedDevice() { return m_device.get(); }
    bool refitRunning() const { return m_refitRunning; }

Q_SIGNALS:
    /// A new session began: nothing of the last one's collection, fit or verdict stands.
    void sessionStarted();
    void stateChanged(magbench::LinkState state, const QString& message);
    /// A lost device is being reconnected; the samples and the collection so far are kept.
    void reconnecting(const QString& message);
    void stepChanged(int index);
    /// A background refit finished and the collection took it.
    void fitUpdated();
    /// Every gate passes.
    void finished();
    /// The session's raw data cannot be kept (the sessions folder cannot be written): said
    /// once, at its start; the samples are collected on.
    void notRecorded(const QString& message);

private:
    void onSamples();
    void startRefit();
    void stopDevice();
    void reconnect();
    void beginSession(Source source, const CollectionOptions& options, const QString& port);
    /// A new folder of the store for a session of `source`; empty when there is no store, or
    /// with *error when it cannot be made.
    QString newRecording(const QString& source, QString* error);
    /// The folder newRecording() made for a session that did not start: removed, nothing kept.
    void dropRecording(const QString& csvPath);

    CollectionOptions m_options;        ///< the bench's, for new sessions
    CollectionOptions m_sessionOptions; ///< the session's (the simulator brings its own field)
    Source m_source = Source::None;
    DeviceSession m_session;
    CalibrationSession m_work;
    std::optional<SessionStore> m_store;
    qint64 m_storeLimit = 0;
    PruneResult m_pruned;
    std::unique_ptr<VirtualDevice> m_device;
    std::atomic<bool> m_stopDevice{false};
    std::thread m_deviceThread;
    std::size_t m_taken = 0;
    int m_lastStep = -1;
    bool m_refitRunning = false;
    bool m_paused = false;
    bool m_opened = false;  ///< the session's port opened at least once
    bool m_waiting = false; ///< a lost port is being waited for
    int m_attempts = 0;     ///< reconnection attempts since the port was lost
    int m_generation = 0;   ///< counts the sessions: a refit of an earlier one is dropped
    QThreadPool m_pool;
    bool m_wantConnected = false; ///< a lost link is reopened until the user disconnects
    std::optional<VirtualDeviceConfig> m_simulated;
    QTimer* m_retry = nullptr;
};

} // namespace magbench
