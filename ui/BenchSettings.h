#pragma once

#include "calibration/LineShift.h"
#include "calibration/UncertaintyBudget.h"
#include "analysis/QualityGates.h"
#include "field/ReferenceField.h"
#include "history/BenchHistory.h"

#include <QDialog>

#include <optional>

class QButtonGroup;
class QCheckBox;
class QComboBox;
class QDateEdit;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace magbench {

/// What the operator sets once for a bench and MagBench remembers (QSettings "bench/…"): the
/// reference field the calibrations are fitted to, the units of text streams and recordings, and
/// whether a PASS is sounded.
struct BenchSettings
{
    BenchReference reference;
    /// "auto", "nT", "uT", "gauss" or "counts:NT_PER_COUNT" (units::parse).
    QString units = QStringLiteral("auto");
    bool sound = true;
    /// Where every live session's raw data is kept (SessionStore), and the most it may hold
    /// before the oldest saved sessions go (MB; 0: no limit).
    QString sessionsDir;
    int sessionsLimitMb = 2000;
    /// Line mode (View → Line mode): where its profiles go ("bench/line/profileDir"; default
    /// AppDataLocation/profiles), and what else a PASS does ("bench/line/certificate",
    /// "…/certificateDir", "…/writeDevice").
    QString lineProfileDir;
    LinePolicy linePolicy;
    /// How a certificate judges the residual against its limit ("bench/decisionRule": simple or
    /// guarded acceptance, UncertaintyBudget.h).
    DecisionRule decisionRule = DecisionRule::Simple;
    /// The history every calibration is filed in ("history/spec": empty for this computer's,
    /// or a shared postgresql:// URL) and the bench's name ("bench/name"), which magbench-cli
    /// reads too (BenchHistorySettings).
    BenchHistorySettings history;
    /// The magnetometer calibrated on this bench ("bench/sensorType": a catalogue id, empty for
    /// the generic gates) and the range of one whose range is the user's ("bench/sensorRangeNt",
    /// a fluxgate): the gates follow from its datasheet (SensorTypes.h).
    QString sensorType;
    double sensorRangeNt = 0.0;
    /// MagBench's own MAVLink system id as a ground station on a flight controller's link
    /// ("bench/mavlinkSystemId", 1…255; 255 as ground stations use by default).
    int mavlinkSystemId = 255;

    static BenchSettings load();
    void save() const;
    /// The reference as a field and its source for the profile; empty with a message when the
    /// WMM cannot be evaluated there, or a value is out of its range (named, with the range:
    /// nothing is clamped), or a known field lies outside the field-magnitude gate (every
    /// calibration to it would fail).
    std::optional<ReferenceField> resolve(QString* error) const;
    /// One line for the window: "reference 48 793 nT (WMM2025 at …) · units auto".
    QString describe() const;
    /// The gates of the sensor type from `generic`, and what they are in words (*basis); the
    /// generic gates, named so, without a type (or with one that needs a range not given).
    GateThresholds gates(const GateThresholds& generic, QString* basis) const;
};

/// The bench settings, edited: the reference (fitted from the data, a value in nT or µT, or the
/// WMM2025 at a place and date, its magnitude shown as it is typed), the input units and the
/// sound. OK is refused, with the reason beside it, while the reference cannot be evaluated.
class BenchSettingsDialog : public QDialog
{
    Q_OBJECT

public:
    explicit BenchSettingsDialog(const BenchSettings& settings, QWidget* parent = nullptr);
    BenchSettings settings() const;
    /// What the reference comes to as it stands ("48 793.1 nT", or why not).
    QString referenceText() const;

    void accept() override;

private:
    void update();

    QButtonGroup* m_kind;
    QDoubleSpinBox* m_value;
    QComboBox* m_valueUnit;
    QDoubleSpinBox* m_lat;
    QDoubleSpinBox* m_lon;
    QDoubleSpinBox* m_alt;
    QDateEdit* m_date;
    QCheckBox* m_today;
    QLabel* m_resolved;
    QComboBox* m_units;
    QDoubleSpinBox* m_perCount;
    QCheckBox* m_sound;
    QLineEdit* m_sessionsDir;
    QSpinBox* m_sessionsLimit;
    QLineEdit* m_lineProfileDir = nullptr;
    QCheckBox* m_lineCertificate = nullptr;
    QLineEdit* m_lineCertificateDir = nullptr;
    QCheckBox* m_lineWrite = nullptr;
    QComboBox* m_decisionRule = nullptr;
    class HistorySettingsBox* m_history = nullptr;
    QComboBox* m_sensorType = nullptr;
    QDoubleSpinBox* m_sensorRange = nullptr;
    QSpinBox* m_mavlinkSystemId = nullptr;
};

} // namespace magbench
