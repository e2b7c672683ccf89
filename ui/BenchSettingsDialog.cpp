// The bench settings dialog (BenchSettings.h); the settings themselves are in BenchSettings.cpp.
#include "BenchSettings.h"

#include "HistorySettingsBox.h"

#include "calibration/SensorTypes.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QVBoxLayout>

#include <cmath>

#include "analysis/QualityGates.h"
#include "history/SessionStore.h"

namespace magbench {
namespace {

/// The units choices of the settings, as units::parse spells them.
const QStringList kUnits = {QStringLiteral("auto"), QStringLiteral("nT"), QStringLiteral("uT"),
                            QStringLiteral("gauss"), QStringLiteral("counts")};

} // namespace

BenchSettingsDialog::BenchSettingsDialog(const BenchSettings& b, QWidget* parent)
    : QDialog(parent), m_kind(new QButtonGroup(this)), m_value(new QDoubleSpinBox),
      m_valueUnit(new QComboBox), m_lat(new QDoubleSpinBox), m_lon(new QDoubleSpinBox),
      m_alt(new QDoubleSpinBox), m_date(new QDateEdit), m_today(new QCheckBox),
      m_resolved(new QLabel), m_units(new QComboBox), m_perCount(new QDoubleSpinBox),
      m_sound(new QCheckBox), m_sessionsDir(new QLineEdit), m_sessionsLimit(new QSpinBox)
{
    setWindowTitle(tr("Bench settings"));
    auto* fitted = new QRadioButton(tr("Fitted from the data (the field is not known; the "
                                       "absolute scale is then unknown)"));
    auto* value = new QRadioButton(tr("A known value"));
    auto* wmm = new QRadioButton(tr("The World Magnetic Model (WMM2025) at the bench"));
    fitted->setObjectName("referenceFitted");
    value->setObjectName("referenceValue");
    wmm->setObjectName("referenceWmm");
    m_kind->addButton(fitted, static_cast<int>(BenchReference::Kind::Fitted));
    m_kind->addButton(value, static_cast<int>(BenchReference::Kind::Value));
    m_kind->addButton(wmm, static_cast<int>(BenchReference::Kind::Wmm));
    m_kind->button(static_cast<int>(b.reference.kind))->setChecked(true);

    m_value->setObjectName("referenceValueNumber");
    m_valueUnit->addItems({tr("nT"), tr("µT")});
    m_valueUnit->setObjectName("referenceValueUnit");
    m_value->setDecimals(1);
    // Wide ranges: a value typed is kept as typed and refused with its reason, not clamped.
    m_value->setRange(-1e9, 1e9);
    m_value->setValue(b.reference.valueNt);
    connect(m_valueUnit, &QComboBox::currentIndexChanged, this, [this](int i) {
        // The same field in the other unit.
        const QSignalBlocker block(m_value);
        m_value->setValue(i == 1 ? m_value->value() / 1000.0 : m_value->value() * 1000.0);
        update();
    });
    m_lat->setRange(-100000.0, 100000.0);
    m_lon->setRange(-100000.0, 100000.0);
    m_alt->setRange(-1e9, 1e9);
    for (QDoubleSpinBox* d : {m_lat, m_lon})
        d->setDecimals(4);
    m_lat->setSuffix(tr(" °N"));
    m_lon->setSuffix(tr(" °E"));
    m_alt->setSuffix(tr(" m"));
    m_lat->setObjectName("latitude");
    m_lon->setObjectName("longitude");
    m_alt->setObjectName("altitude");
    m_lat->setValue(b.reference.latitude);
    m_lon->setValue(b.reference.longitude);
    m_alt->setValue(b.reference.altitudeM);
    m_date->setCalendarPopup(true);
    m_date->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
    m_date->setDate(b.reference.date.isValid() ? b.reference.date : QDate::currentDate());
    m_date->setObjectName("wmmDate");
    m_today->setText(tr("the day of each calibration"));
    m_today->setObjectName("wmmToday");
    m_today->setChecked(!b.reference.date.isValid());
    m_resolved->setObjectName("referenceResolved");
    m_resolved->setWordWrap(true);

    auto* reference = new QGroupBox(tr("Reference field"));
    auto* r = new QVBoxLayout(reference);
    r->addWidget(fitted);
    auto* valueRow = new QHBoxLayout;
    valueRow->addWidget(value);
    valueRow->addWidget(m_value);
    valueRow->addWidget(m_valueUnit);
    valueRow->addStretch(1);
    r->addLayout(valueRow);
    r->addWidget(wmm);
    auto* place = new QFormLayout;
    place->addRow(tr("Latitude"), m_lat);
    place->addRow(tr("Longitude"), m_lon);
    place->addRow(tr("Altitude above the ellipsoid"), m_alt);
    auto* dateRow = new QHBoxLayout;
    dateRow->addWidget(m_date);
    dateRow->addWidget(m_today);
    place->addRow(tr("Date"), dateRow);
    place->setContentsMargins(24, 0, 0, 0);
    r->addLayout(place);
    r->addWidget(m_resolved);

    auto* input = new QGroupBox(tr("Input units (text streams and recordings)"));
    auto* in = new QFormLayout(input);
    m_units->addItems(
        {tr("auto (guessed from the magnitude)"), tr("nT"), tr("µT"), tr("gauss"), tr("counts")});
    m_units->setObjectName("inputUnits");
    m_perCount->setRange(1e-6, 1e6);
    m_perCount->setDecimals(4);
    m_perCount->setSuffix(tr(" nT per count"));
    m_perCount->setValue(1.0);
    m_perCount->setObjectName("nTPerCount");
    const QString u = b.units;
    if (u.startsWith(QLatin1String("counts:"))) {
        m_units->setCurrentIndex(4);
        m_perCount->setValue(u.mid(7).toDouble());
    } else {
        m_units->setCurrentIndex(std::max(0, static_cast<int>(kUnits.indexOf(u))));
    }
    in->addRow(tr("Units"), m_units);
    in->addRow(QString(), m_perCount);
    auto* note = new QLabel(tr("MotionCal, NXP Uni: and HMR2300 streams carry their own units."));
    note->setWordWrap(true);
    in->addRow(note);

    m_sound->setText(tr("Sound when every gate passes"));
    m_sound->setChecked(b.sound);
    m_sound->setObjectName("sound");

    auto* sessions = new QGroupBox(tr("Sessions kept (every live session's raw data)"));
    auto* se = new QFormLayout(sessions);
    m_sessionsDir->setText(b.sessionsDir);
    m_sessionsDir->setObjectName("sessionsDir");
    m_sessionsDir->setToolTip(tr("The folder each live session's samples and bytes are written "
                                 "to as they arrive"));
    m_sessionsLimit->setRange(0, 10000000);
    m_sessionsLimit->setSuffix(tr(" MB"));
    m_sessionsLimit->setSpecialValueText(tr("no limit"));
    m_sessionsLimit->setValue(b.sessionsLimitMb);
    m_sessionsLimit->setObjectName("sessionsLimit");
    m_sessionsLimit->setToolTip(tr("Past this, the oldest saved sessions are removed; an unsaved "
                                   "one never is"));
    se->addRow(tr("Folder"), m_sessionsDir);
    se->addRow(tr("At most"), m_sessionsLimit);

    // Line mode: what a PASS does without a click (a FAIL is never written into a device).
    auto* line = new QGroupBox(tr("Line mode: at every PASS"));
    auto* li = new QFormLayout(line);
    m_lineProfileDir = new QLineEdit(b.lineProfileDir);
    m_lineProfileDir->setObjectName("lineProfileDir");
    m_lineProfileDir->setToolTip(tr("The folder each sensor's profile is saved in, as "
                                    "SENSOR_DATE.json (never over another: _2, _3, …)"));
    m_lineCertificate = new QCheckBox(tr("Save its certificate (PDF)"));
    m_lineCertificate->setObjectName("lineCertificate");
    m_lineCertificate->setChecked(b.linePolicy.certificate);
    m_lineCertificate->setToolTip(tr("Each PASS's calibration certificate, as PDF, named as its "
                                     "profile"));
    m_lineCertificateDir = new QLineEdit(b.linePolicy.certificateDir);
    m_lineCertificateDir->setObjectName("lineCertificateDir");
    m_lineCertificateDir->setPlaceholderText(tr("beside the profile"));
    m_lineCertificateDir->setToolTip(tr("The folder the certificates go to; empty: beside the "
                                        "profiles"));
    m_lineWrite = new QCheckBox(tr("Write it into the device (confirmed by the device's echo)"));
    m_lineWrite->setObjectName("lineWriteDevice");
    m_lineWrite->setChecked(b.linePolicy.writeDevice);
    m_lineWrite->setToolTip(tr("The calibration goes into the connected device at once; the "
                               "panel says whether the device's echo confirmed it"));
    li->addRow(tr("Profiles folder"), m_lineProfileDir);
    li->addRow(m_lineCertificate, m_lineCertificateDir);
    li->addRow(m_lineWrite);

    // The certificate's statement of conformity for the residual (ILAC-G8).
    auto* certificate = new QGroupBox(tr("Certificate"));
    auto* ce = new QFormLayout(certificate);
    m_decisionRule = new QComboBox;
    m_decisionRule->setObjectName("decisionRule");
    m_decisionRule->addItem(decisionrule::label(DecisionRule::Simple),
                            decisionrule::name(DecisionRule::Simple));
    m_decisionRule->addItem(decisionrule::label(DecisionRule::Guarded),
                            decisionrule::name(DecisionRule::Guarded));
    m_decisionRule->setCurrentIndex(b.decisionRule == DecisionRule::Guarded ? 1 : 0);
    m_decisionRule->setToolTip(tr("Simple: PASS when the residual is within its limit. Guarded: "
                                  "PASS only when the residual plus its expanded uncertainty U "
                                  "is within it. The certificate states the rule and the "
                                  "residual's uncertainty budget."));
    ce->addRow(tr("Decision rule"), m_decisionRule);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    // What each control does, when pointed at.
    fitted->setToolTip(tr("No reference: the fit finds the field's magnitude itself; offsets and "
                          "soft iron are found, the absolute scale is not"));
    value->setToolTip(tr("The field at the bench is known (a reference magnetometer, a survey): "
                         "the fit is scaled to it"));
    wmm->setToolTip(tr("The field the World Magnetic Model gives at the bench's place and date"));
    m_value->setToolTip(tr("The known field magnitude at the bench"));
    m_valueUnit->setToolTip(tr("The unit of the known field"));
    m_lat->setToolTip(tr("The bench's latitude, degrees north (negative south)"));
    m_lon->setToolTip(tr("The bench's longitude, degrees east (negative west)"));
    m_alt->setToolTip(tr("The bench's height above the WGS84 ellipsoid, metres"));
    m_date->setToolTip(tr("The date the model is evaluated at"));
    m_today->setToolTip(tr("Evaluate the model on the day of each calibration"));
    m_units->setToolTip(tr("What one unit of a text stream or a recording is; auto guesses it from "
                           "the magnitude of the samples"));
    m_perCount->setToolTip(tr("How many nT one count of the sensor is (its datasheet says)"));
    m_sound->setToolTip(tr("Beep when every quality gate passes"));
    buttons->button(QDialogButtonBox::Ok)
        ->setToolTip(tr("Use these settings from the next "
                        "session on"));
    buttons->button(QDialogButtonBox::Cancel)->setToolTip(tr("Keep the settings as they were"));
    m_history = new HistorySettingsBox(b.history);
    // The magnetometer: its datasheet's range and noise set the gates.
    auto* sensor = new QGroupBox(tr("Sensor type (the gates follow from its datasheet)"));
    auto* sf = new QFormLayout(sensor);
    m_sensorType = new QComboBox;
    m_sensorType->setObjectName("sensorType");
    m_sensorType->addItem(tr("Not given: generic gates"), QString());
    for (const SensorType& t : sensortypes::catalogue())
        m_sensorType->addItem(t.name, t.id);
    m_sensorType->setCurrentIndex(std::max(0, m_sensorType->findData(b.sensorType)));
    m_sensorType->setToolTip(tr("The largest offset a quarter of its range, the residual five "
                                "times its noise, the field within its range "
                                "(docs/sensor-types.md)"));
    m_sensorRange = new QDoubleSpinBox;
    m_sensorRange->setObjectName("sensorRange");
    m_sensorRange->setRange(0.0, 1e9);
    m_sensorRange->setDecimals(0);
    m_sensorRange->setSuffix(QStringLiteral(" nT")); // notr
    m_sensorRange->setValue(b.sensorRangeNt);
    m_sensorRange->setToolTip(tr("The full-scale range of a sensor whose range is yours (a "
                                 "fluxgate)"));
    m_mavlinkSystemId = new QSpinBox;
    m_mavlinkSystemId->setObjectName("mavlinkSystemId");
    m_mavlinkSystemId->setRange(1, 255);
    m_mavlinkSystemId->setValue(b.mavlinkSystemId);
    m_mavlinkSystemId->setToolTip(tr("MagBench's own system id in its HEARTBEAT as a ground "
                                     "station on a flight controller's MAVLink link (255 as "
                                     "ground stations use; another if one is on the link)"));
    sf->addRow(tr("Type"), m_sensorType);
    sf->addRow(tr("Range"), m_sensorRange);
    sf->addRow(tr("MAVLink system id"), m_mavlinkSystemId);
    connect(m_sensorType, &QComboBox::currentIndexChanged, this, &BenchSettingsDialog::update);
    // Two columns: the whole dialog fits a 1024×640 screen.
    auto* columns = new QHBoxLayout;
    auto* left = new QVBoxLayout;
    left->addWidget(reference);
    left->addWidget(sensor);
    left->addWidget(input);
    left->addWidget(m_sound);
    left->addStretch();
    auto* right = new QVBoxLayout;
    right->addWidget(m_history);
    right->addWidget(sessions);
    right->addWidget(line);
    right->addWidget(certificate);
    right->addStretch();
    columns->addLayout(left);
    columns->addLayout(right);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(columns);
    layout->addWidget(buttons);

    connect(m_kind, &QButtonGroup::idClicked, this, &BenchSettingsDialog::update);
    for (QDoubleSpinBox* d : {m_value, m_lat, m_lon, m_alt, m_perCount})
        connect(d, &QDoubleSpinBox::valueChanged, this, &BenchSettingsDialog::update);
    connect(m_sessionsLimit, &QSpinBox::valueChanged, this, &BenchSettingsDialog::update);
    connect(m_date, &QDateEdit::dateChanged, this, &BenchSettingsDialog::update);
    connect(m_today, &QCheckBox::toggled, this, &BenchSettingsDialog::update);
    connect(m_units, &QComboBox::currentIndexChanged, this, &BenchSettingsDialog::update);
    update();
}

BenchSettings BenchSettingsDialog::settings() const
{
    BenchSettings b;
    b.reference.kind = static_cast<BenchReference::Kind>(m_kind->checkedId());
    b.reference.valueNt = m_value->value() * (m_valueUnit->currentIndex() == 1 ? 1000.0 : 1.0);
    b.reference.latitude = m_lat->value();
    b.reference.longitude = m_lon->value();
    b.reference.altitudeM = m_alt->value();
    b.reference.date = m_today->isChecked() ? QDate() : m_date->date();
    const int u = m_units->currentIndex();
    b.units = u == 4 ? QStringLiteral("counts:%1").arg(m_perCount->value(), 0, 'g', 10)
                     : kUnits.value(u, QStringLiteral("auto"));
    b.sound = m_sound->isChecked();
    b.sessionsDir = m_sessionsDir->text().trimmed();
    b.sessionsLimitMb = m_sessionsLimit->value();
    b.lineProfileDir = m_lineProfileDir->text().trimmed();
    b.linePolicy.certificate = m_lineCertificate->isChecked();
    b.linePolicy.certificateDir = m_lineCertificateDir->text().trimmed();
    b.linePolicy.writeDevice = m_lineWrite->isChecked();
    b.decisionRule = decisionrule::fromName(m_decisionRule->currentData().toString())
                         .value_or(DecisionRule::Simple);
    b.history = m_history->settings();
    b.sensorType = m_sensorType->currentData().toString();
    b.sensorRangeNt = m_sensorRange->value();
    b.mavlinkSystemId = m_mavlinkSystemId->value();
    return b;
}

QString BenchSettingsDialog::referenceText() const
{
    return m_resolved->text();
}

void BenchSettingsDialog::update()
{
    const auto kind = static_cast<BenchReference::Kind>(m_kind->checkedId());
    const bool wmm = kind == BenchReference::Kind::Wmm;
    for (QWidget* w : std::initializer_list<QWidget*>{m_lat, m_lon, m_alt, m_today})
        w->setEnabled(wmm);
    m_date->setEnabled(wmm && !m_today->isChecked());
    m_value->setEnabled(kind == BenchReference::Kind::Value);
    m_valueUnit->setEnabled(kind == BenchReference::Kind::Value);
    m_perCount->setVisible(m_units->currentIndex() == 4);
    const SensorType* type = sensortypes::find(m_sensorType->currentData().toString());
    m_sensorRange->setEnabled(type && !type->rangeNt);
    QString why;
    const auto r = settings().resolve(&why);
    // The field whose value is refused is marked, with the reason on it.
    const BenchReference typed = settings().reference;
    const auto mark = [&](QDoubleSpinBox* box, bool bad) {
        const QString red = QStringLiteral("QDoubleSpinBox { border: 2px solid #c0392b; }"); // notr
        box->setStyleSheet(bad ? red : QString());
        box->setProperty("refused", bad);
        if (bad)
            box->setToolTip(why);
    };
    mark(m_lat, wmm && !(std::abs(typed.latitude) <= 90.0));
    mark(m_lon, wmm && !(std::abs(typed.longitude) <= 180.0));
    mark(m_alt, wmm && !(typed.altitudeM >= -1000.0 && typed.altitudeM <= 850000.0));
    const GateThresholds gates;
    mark(m_value, kind == BenchReference::Kind::Value &&
                      !(typed.valueNt >= gates.fieldMinNt && typed.valueNt <= gates.fieldMaxNt));
    if (!r)
        m_resolved->setText(tr("Cannot be used: %1").arg(why));
    else if (!r->nt)
        m_resolved->setText(tr("The field's magnitude is fitted from each calibration's samples."));
    else
        m_resolved->setText(tr("Reference: %1 nT (%2 µT)%3")
                                .arg(*r->nt, 0, 'f', 1)
                                .arg(*r->nt / 1000.0, 0, 'f', 3)
                                .arg(wmm ? tr(" — %1").arg(r->source) : QString()));
    if (auto* ok = findChild<QDialogButtonBox*>())
        ok->button(QDialogButtonBox::Ok)->setEnabled(r.has_value());
}

void BenchSettingsDialog::accept()
{
    QString why;
    if (!settings().resolve(&why))
        return; // the reason is on show; OK is greyed out anyway
    if (!m_history->refusal().isEmpty())
        return; // said under the history's fields
    const SensorType* type = sensortypes::find(m_sensorType->currentData().toString());
    if (type && !type->rangeNt && !(m_sensorRange->value() > 0.0)) {
        m_resolved->setText(
            tr("A %1 needs its range: give it under the sensor type.").arg(type->name));
        m_sensorRange->setFocus();
        return;
    }
    QDialog::accept();
}

} // namespace magbench
