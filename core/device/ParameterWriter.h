#pragma once

#include "device/VehicleLink.h"
#include "export/FirmwareExport.h"

#include <QElapsedTimer>
#include <QMetaType>
#include <QObject>
#include <QTimer>

#include <optional>
#include <vector>

namespace magbench {

/// One parameter of a write: what the vehicle held, what was sent, what it said back.
struct VehicleParameterChange
{
    QString name;
    std::uint8_t type = 9;
    std::optional<double> before; ///< as read before anything was sent
    double sent = 0.0;
    std::optional<double> readBack; ///< the latest PARAM_VALUE of it after sending
    bool confirmed = false;         ///< the latest read-back is what was sent, to its bits
    int sends = 0;                  ///< PARAM_SETs of the new value
    bool restored = false;          ///< put back to `before`, confirmed by read-back
};

/// How a parameter write ended.
struct ParameterWriteResult
{
    /// Every parameter's latest read-back, after all were sent, is what was sent, to its bits.
    bool confirmed = false;
    /// Nothing was sent (a parameter the vehicle does not have, a value that is not finite).
    bool refused = false;
    /// A write that did not confirm: every parameter it changed is back as it was (confirmed).
    bool restored = false;
    std::vector<VehicleParameterChange> changes;
    QString message; ///< for the technician
};

/// Writes calibration parameters into an autopilot over MAVLink and proves them by read-back:
///
/// 1. It reads every parameter first (PARAM_REQUEST_READ): the old values are kept (the
///    vehicle's as found), and a parameter the vehicle does not have refuses the whole write
///    before anything is sent.
/// 2. It sends each by PARAM_SET and waits for the PARAM_VALUE the vehicle answers: same name,
///    same float to its bits; sent again at most `resends` times when none or another comes
///    within the timeout.
/// 3. When all were answered it reads each back once more: confirmed only when every latest
///    read-back is what was sent.
/// 4. Otherwise it puts back every parameter it sent (the old values, each confirmed the same
///    way) and says which ones it could not.
class ParameterWriter : public QObject
{
    Q_OBJECT

public:
    static constexpr int kDefaultTimeoutMs = 1500;

    explicit ParameterWriter(VehicleLink& vehicle, QObject* parent = nullptr);

    /// Starts; `finished` follows once. Does nothing while one runs.
    void write(const std::vector<FirmwareParameter>& parameters, int timeoutMs = kDefaultTimeoutMs,
               int resends = 2);
    bool running() const { return m_phase != Phase::Idle; }

Q_SIGNALS:
    void progress(const QString& message);
    void finished(const magbench::ParameterWriteResult& result);

private:
    enum class Phase { Idle, Reading, Writing, Verifying, Restoring };

    void onParameter(const QString& name, const VehicleParameter& value);
    void onTimeout();
    void ask(); ///< the current step's request for parameter m_index
    void next();
    void startPhase(Phase phase);
    void finish();
    bool matches(const VehicleParameter& v, double wanted, std::uint8_t type) const;
    double wanted() const;
    QString valueText(double v, std::uint8_t type) const;

    VehicleLink& m_vehicle;
    std::vector<VehicleParameterChange> m_changes;
    Phase m_phase = Phase::Idle;
    std::size_t m_index = 0;
    int m_tries = 0, m_resends = 2, m_timeoutMs = kDefaultTimeoutMs;
    QTimer m_timer;
    ParameterWriteResult m_result;
    bool m_failed = false; ///< the write did not confirm: restore what was sent
    QString m_failure;
};

} // namespace magbench

Q_DECLARE_METATYPE(magbench::ParameterWriteResult)
