#include "ExportDialog.h"

#include "MutedColour.h"

#include <QButtonGroup>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

namespace magbench {
namespace {

const ExportFormat kTargets[] = {ExportFormat::MotionCal, ExportFormat::ArduPilot,
                                 ExportFormat::Px4, ExportFormat::CHeader, ExportFormat::Json};

QString title(ExportFormat f)
{
    switch (f) {
    case ExportFormat::MotionCal:
        return ExportDialog::tr("MotionCal / Adafruit calibration packet (.bin)");
    case ExportFormat::ArduPilot:
        return ExportDialog::tr("ArduPilot parameters (.param)");
    case ExportFormat::Px4:
        return ExportDialog::tr("PX4 parameters (.params)");
    case ExportFormat::CHeader:
        return ExportDialog::tr("C header for your own firmware (.h)");
    case ExportFormat::Json:
        return ExportDialog::tr("MagBench profile (.json)");
    }
    return {};
}

/// The target's part of a file name: "ardupilot-compass2", "px4-mag0", "header" …
QString tag(ExportFormat f, const ExportOptions& o)
{
    switch (f) {
    case ExportFormat::ArduPilot:
        return QStringLiteral("ardupilot-compass%1").arg(o.instance.value_or(1));
    case ExportFormat::Px4:
        return QStringLiteral("px4-mag%1").arg(o.instance.value_or(0));
    case ExportFormat::CHeader:
        return QStringLiteral("header");
    case ExportFormat::Json:
        return QStringLiteral("profile");
    case ExportFormat::MotionCal:
        break;
    }
    return QStringLiteral("motioncal");
}

QSpinBox* instanceBox(const char* name, int lo, int hi, const QString& tip)
{
    auto* s = new QSpinBox;
    s->setObjectName(QLatin1String(name));
    s->setRange(lo, hi);
    s->setToolTip(tip);
    return s;
}

} // namespace

ExportDialog::ExportDialog(const QString& stem, QWidget* parent)
    : QDialog(parent), m_stem(stem), m_targets(new QButtonGroup(this)),
      m_arduInstance(instanceBox("arduPilotInstance", 1, 3,
                                 tr("Which of ArduPilot's compasses: 1 writes COMPASS_OFS_X …, 2 "
                                    "COMPASS_OFS2_X …, 3 COMPASS_OFS3_X …"))),
      m_px4Instance(instanceBox("px4Instance", 0, 3,
                                tr("Which of PX4's magnetometer calibrations: n writes "
                                   "CAL_MAGn_XOFF …"))),
      m_deviceId(new QLineEdit), m_path(new QLineEdit)
{
    setObjectName("exportDialog");
    setWindowTitle(tr("Export for firmware"));
    // The hints between the palette's text and its background, on light and dark alike.
    const QColor muted = mutedColour(palette());
    auto* grid = new QGridLayout;
    grid->setColumnMinimumWidth(0, 22);
    grid->setColumnStretch(1, 1);
    grid->setVerticalSpacing(2);
    int row = 0;
    for (const ExportFormat f : kTargets) {
        auto* radio = new QRadioButton(title(f));
        radio->setObjectName(QStringLiteral("target-") + formatName(f));
        radio->setToolTip(destination(f));
        m_targets->addButton(radio, static_cast<int>(f));
        grid->addWidget(radio, row++, 0, 1, 2);
        // The line as the sentence after an export ends, said here on its own.
        QString where = destination(f);
        where[0] = where[0].toUpper();
        auto* hint = new QLabel(tr("%1.").arg(where));
        hint->setWordWrap(true);
        QPalette p = hint->palette();
        p.setColor(QPalette::WindowText, muted);
        hint->setPalette(p);
        m_hints[f] = hint;
        grid->addWidget(hint, row++, 1);
        QSpinBox* instance = f == ExportFormat::ArduPilot ? m_arduInstance
                             : f == ExportFormat::Px4     ? m_px4Instance
                                                          : nullptr;
        if (instance) {
            auto* line = new QHBoxLayout;
            line->addWidget(
                new QLabel(f == ExportFormat::ArduPilot ? tr("Compass") : tr("Magnetometer")));
            line->addWidget(instance);
            line->addWidget(new QLabel(f == ExportFormat::ArduPilot
                                           ? tr("(1: COMPASS_OFS_…, 2: COMPASS_OFS2_…, 3: "
                                                "COMPASS_OFS3_…)")
                                           : tr("(n: CAL_MAGn_…; PX4 matches it to the sensor "
                                                "by CAL_MAGn_ID)")),
                            1);
            grid->addLayout(line, row++, 1);
        }
        if (f == ExportFormat::Px4) {
            m_deviceId->setObjectName("deviceId");
            m_deviceId->setPlaceholderText(tr("e.g. 396825"));
            m_deviceId->setToolTip(tr("The compass's device id, as the vehicle's CAL_MAGn_ID (or "
                                      "COMPASS_DEV_ID) or QGroundControl shows it; decimal or "
                                      "0x hexadecimal. PX4 needs it; ArduPilot's file gets it as "
                                      "a COMPASS_DEV_ID line."));
            auto* line = new QHBoxLayout;
            line->addWidget(new QLabel(tr("Device id")));
            line->addWidget(m_deviceId);
            line->addWidget(new QLabel(tr("(PX4: needed; filled in from a vehicle's profile)")),
                            1);
            grid->addLayout(line, row++, 1);
        }
        grid->setRowMinimumHeight(row++, 6);
    }

    auto* browse = new QPushButton(tr("Browse…"));
    browse->setObjectName("browse");
    browse->setToolTip(tr("Choose the folder and the name of the file"));
    m_path->setObjectName("exportPath");
    m_path->setToolTip(tr("The file to write; the target's extension is added when none is "
                          "typed"));
    m_path->setMinimumWidth(420);
    auto* fileLine = new QHBoxLayout;
    fileLine->addWidget(m_path, 1);
    fileLine->addWidget(browse);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel);
    QPushButton* exportButton = buttons->addButton(tr("Export"), QDialogButtonBox::AcceptRole);
    exportButton->setObjectName("export");
    exportButton->setToolTip(tr("Write the file for the target chosen"));
    exportButton->setDefault(true);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("Which firmware or tool is the calibration for?")));
    layout->addLayout(grid);
    layout->addWidget(new QLabel(tr("File")));
    layout->addLayout(fileLine);
    layout->addWidget(buttons);

    connect(buttons, &QDialogButtonBox::accepted, this, &ExportDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &ExportDialog::reject);
    connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
    connect(m_path, &QLineEdit::textEdited, this, [this] { m_typed = true; });
    connect(m_targets, &QButtonGroup::idToggled, this, [this](int, bool on) {
        if (on)
            targetChanged();
    });
    for (QSpinBox* s : {m_arduInstance, m_px4Instance})
        connect(s, &QSpinBox::valueChanged, this, &ExportDialog::propose);

    // The last choice again: one bench usually exports for one vehicle.
    const QSettings settings;
    m_arduInstance->setValue(settings.value("export/arduPilotInstance", 1).toInt());
    m_px4Instance->setValue(settings.value("export/px4Instance", 0).toInt());
    setFormat(formatFromName(settings.value("export/target").toString())
                  .value_or(ExportFormat::ArduPilot));
    targetChanged();
}

ExportFormat ExportDialog::format() const
{
    return static_cast<ExportFormat>(m_targets->checkedId());
}

void ExportDialog::setFormat(ExportFormat format)
{
    m_targets->button(static_cast<int>(format))->setChecked(true);
}

std::optional<std::uint32_t> ExportDialog::deviceId() const
{
    bool ok = false;
    const qulonglong id = m_deviceId->text().trimmed().toULongLong(&ok, 0);
    if (!ok || id > 0xffffffffULL)
        return std::nullopt;
    return static_cast<std::uint32_t>(id);
}

void ExportDialog::setDeviceId(std::optional<std::uint32_t> id)
{
    m_deviceId->setText(id ? QString::number(*id) : QString());
}

ExportOptions ExportDialog::options() const
{
    ExportOptions o;
    if (format() == ExportFormat::ArduPilot || format() == ExportFormat::Px4)
        o.deviceId = deviceId();
    if (format() == ExportFormat::ArduPilot)
        o.instance = m_arduInstance->value();
    else if (format() == ExportFormat::Px4)
        o.instance = m_px4Instance->value();
    return o;
}

void ExportDialog::setInstance(int instance)
{
    if (format() == ExportFormat::ArduPilot)
        m_arduInstance->setValue(instance);
    else if (format() == ExportFormat::Px4)
        m_px4Instance->setValue(instance);
}

QString ExportDialog::path() const
{
    QString p = m_path->text().trimmed();
    if (!p.isEmpty() && QFileInfo(p).suffix().isEmpty())
        p += QLatin1Char('.') + extension(format());
    return p;
}

void ExportDialog::setPath(const QString& path)
{
    m_path->setText(path);
    m_typed = true;
}

QString ExportDialog::extension(ExportFormat format)
{
    switch (format) {
    case ExportFormat::MotionCal:
        return QStringLiteral("bin");
    case ExportFormat::ArduPilot:
        return QStringLiteral("param");
    case ExportFormat::Px4:
        return QStringLiteral("params");
    case ExportFormat::CHeader:
        return QStringLiteral("h");
    case ExportFormat::Json:
        break;
    }
    return QStringLiteral("json");
}

QString ExportDialog::targetName(ExportFormat format, const ExportOptions& o)
{
    switch (format) {
    case ExportFormat::MotionCal:
        return tr("a MotionCal / Adafruit board");
    case ExportFormat::ArduPilot:
        return tr("ArduPilot compass %1").arg(o.instance.value_or(1));
    case ExportFormat::Px4: {
        const int n = o.instance.value_or(0);
        return tr("PX4 magnetometer %1 (CAL_MAG%1)").arg(n);
    }
    case ExportFormat::CHeader:
        return tr("your own firmware");
    case ExportFormat::Json:
        break;
    }
    return tr("MagBench (the whole profile)");
}

QString ExportDialog::destination(ExportFormat format)
{
    switch (format) {
    case ExportFormat::MotionCal:
        return tr("send it to the board over its serial port, as MotionCal does (Teensy "
                  "NXPMotionSense, Adafruit sensor calibration); Device → Write to device sends "
                  "it to the board connected");
    case ExportFormat::ArduPilot:
        return tr("load it in Mission Planner → Config → Full Parameter List (Load from file, "
                  "then Write Params)");
    case ExportFormat::Px4:
        return tr("load it in QGroundControl → Vehicle Setup → Parameters → Tools → Load from "
                  "file");
    case ExportFormat::CHeader:
        return tr("#include it in your firmware: magbench_apply() corrects each raw reading");
    case ExportFormat::Json:
        break;
    }
    return tr("open it in MagBench (File → Open profile to verify) or keep it with the sensor's "
              "records");
}

QString ExportDialog::writtenSentence(const QString& path, ExportFormat format,
                                      const ExportOptions& options)
{
    return tr("Written %1 for %2; %3.")
        .arg(QFileInfo(path).fileName(), targetName(format, options), destination(format));
}

void ExportDialog::accept()
{
    const QString p = path();
    if (p.isEmpty()) {
        m_path->setFocus();
        return;
    }
    if ((format() == ExportFormat::ArduPilot || format() == ExportFormat::Px4) &&
        !m_deviceId->text().trimmed().isEmpty() && !deviceId()) {
        QMessageBox::warning(this, tr("Device id"),
                             tr("\"%1\" is not a device id: give a whole number from 0 to "
                                "4294967295 (or 0x…), as the vehicle shows it.")
                                 .arg(m_deviceId->text().trimmed()));
        m_deviceId->setFocus();
        return;
    }
    if (format() == ExportFormat::Px4 && !deviceId()) {
        QMessageBox::warning(this, tr("Device id"),
                             tr("PX4 ties a calibration to its compass by CAL_MAGn_ID: give the "
                                "compass's device id, as the vehicle's CAL_MAGn_ID or "
                                "QGroundControl shows it."));
        m_deviceId->setFocus();
        return;
    }
    if (QFileInfo::exists(p) &&
        QMessageBox::question(this, tr("Replace the file?"),
                              tr("%1 exists already. Replace it?").arg(p)) != QMessageBox::Yes)
        return;
    QSettings settings;
    settings.setValue("export/target", formatName(format()));
    settings.setValue("export/arduPilotInstance", m_arduInstance->value());
    settings.setValue("export/px4Instance", m_px4Instance->value());
    QDialog::accept();
}

void ExportDialog::targetChanged()
{
    const ExportFormat f = format();
    m_arduInstance->setEnabled(f == ExportFormat::ArduPilot);
    m_px4Instance->setEnabled(f == ExportFormat::Px4);
    m_deviceId->setEnabled(f == ExportFormat::ArduPilot || f == ExportFormat::Px4);
    propose();
}

void ExportDialog::propose()
{
    const QString ext = extension(format());
    if (!m_typed) {
        m_path->setText(m_stem + QLatin1Char('_') + tag(format(), options()) + QLatin1Char('.') +
                        ext);
        return;
    }
    // A name of the operator's own keeps its name; only a target's extension follows the target.
    const QFileInfo typed(m_path->text().trimmed());
    static const QStringList known{"bin", "param", "params", "h", "json"};
    if (known.contains(typed.suffix()) && typed.suffix() != ext)
        m_path->setText(QDir(typed.path()).filePath(typed.completeBaseName() + '.' + ext));
}

void ExportDialog::browse()
{
    const ExportFormat f = format();
    const QString chosen =
        QFileDialog::getSaveFileName(this, tr("Export for %1").arg(targetName(f, options())),
                                     path(), tr("%1 (*.%2)").arg(title(f), extension(f)), nullptr,
                                     QFileDialog::DontConfirmOverwrite); // asked at Export
    if (chosen.isEmpty())
        return;
    m_path->setText(chosen);
    m_typed = true;
}

} // namespace magbench
