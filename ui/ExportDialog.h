#pragma once

#include "export/FirmwareExport.h"

#include <QDialog>

#include <map>

class QButtonGroup;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace magbench {

/// Export as a choice: the targets (MotionCal / Adafruit packet, ArduPilot .param, PX4 .params,
/// C header, MagBench profile), each with a line on where its file goes; the ArduPilot compass
/// and the PX4 magnetometer instance; a proposed file name with the target's extension and a
/// Browse button. It only chooses: the window writes, with its own checks.
class ExportDialog : public QDialog
{
    Q_OBJECT

public:
    /// stem: the proposed file's path without the target ("DIR/SN-8_2026-12-18"); the target
    /// and its extension are added ("…_ardupilot-compass1.param").
    explicit ExportDialog(const QString& stem, QWidget* parent = nullptr);

    ExportFormat format() const;
    void setFormat(ExportFormat format);
    /// The instance of the target chosen (ArduPilot 1..3, PX4 0..3), none for the others.
    ExportOptions options() const;
    /// The device id typed: decimal or 0x hexadecimal, 0 … 4294967295; nullopt when empty or
    /// not such a number.
    std::optional<std::uint32_t> deviceId() const;
    /// Sets the instance of the target chosen (ArduPilot or PX4).
    void setInstance(int instance);
    /// The compass's device id to fill in (the profile's vehicle compass), or none.
    void setDeviceId(std::optional<std::uint32_t> id);
    /// The file to write, with the target's extension when none was typed.
    QString path() const;
    void setPath(const QString& path);

    /// The file's extension for a target: "bin", "param", "params", "h", "json".
    static QString extension(ExportFormat format);
    /// The target in words: "ArduPilot compass 2", "PX4 magnetometer 1 (CAL_MAG1)" …
    static QString targetName(ExportFormat format, const ExportOptions& options);
    /// Where the file goes: "load it in Mission Planner → Config → Full Parameter List …".
    static QString destination(ExportFormat format);
    /// The sentence after an export: "Written p.param for ArduPilot compass 1; load it in …".
    static QString writtenSentence(const QString& path, ExportFormat format,
                                   const ExportOptions& options);

public Q_SLOTS:
    void accept() override;

private:
    void targetChanged();
    void browse();
    /// The proposed name for the target chosen, unless one was typed; the extension follows.
    void propose();

    QString m_stem;
    QButtonGroup* m_targets;
    std::map<ExportFormat, QLabel*> m_hints;
    QSpinBox* m_arduInstance;
    QSpinBox* m_px4Instance;
    QLineEdit* m_deviceId; ///< PX4's CAL_MAGn_ID, ArduPilot's COMPASS_DEV_ID line
    QLineEdit* m_path;
    bool m_typed = false; ///< the operator typed or browsed a name of their own
};

} // namespace magbench
