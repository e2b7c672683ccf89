#include "MainWindow.h"

#include "ConnectionPanel.h"
#include "CoveragePanel.h"
#include "GatesPanel.h"
#include "LivePlot.h"
#include "PaperView.h"

#include "analysis/Decimation.h"
#include "analysis/ShakeAnalysis.h"
#include "io/Units.h"
#include "profile/CalibrationProfile.h"

#include <QApplication>
#include <QCloseEvent>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace magbench {
namespace {

constexpr double kWindowSeconds = 30.0; ///< how much time the plots show

} // namespace

MainWindow::MainWindow(BenchController& controller, QWidget* parent)
    : QMainWindow(parent), m_controller(controller), m_connection(new ConnectionPanel),
      m_coverage(new CoveragePanel), m_gates(new GatesPanel),
      m_field(new LivePlot(tr("Total field |B|"), tr("nT"))),
      m_shake(new LivePlot(tr("Shake error (adjacent-sample |ΔB|)"), tr("nT"))),
      m_xyz(new LivePlot(tr("Raw x, y, z"), tr("nT"))),
      m_residuals(new LivePlot(tr("Residuals of the fit (|B| − reference)"), tr("samples"), nullptr,
                               tr("residual (nT)"))),
      m_refresh(new QTimer(this))
{
    setWindowTitle(tr("MagBench — magnetometer calibration"));
    m_rawSeries = m_field->addSeries(tr("raw"), QColor(200, 80, 60));
    m_correctedSeries = m_field->addSeries(tr("corrected"), QColor(40, 120, 200));
    m_referenceSeries = m_field->addSeries(tr("reference"), QColor(90, 90, 90));
    m_rawShake = m_shake->addSeries(tr("raw"), QColor(200, 80, 60));
    m_correctedShake = m_shake->addSeries(tr("corrected"), QColor(40, 120, 200));
    m_x = m_xyz->addSeries(tr("x"), QColor(200, 60, 60));
    m_y = m_xyz->addSeries(tr("y"), QColor(60, 160, 60));
    m_z = m_xyz->addSeries(tr("z"), QColor(60, 90, 200));
    m_residualSeries = m_residuals->addSeries(tr("samples per bin"), QColor(40, 120, 200));

    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->addWidget(m_connection);
    leftLayout->addWidget(m_coverage, 1);
    leftLayout->addWidget(m_gates, 1);
    auto* plots = new QTabWidget;
    auto* live = new QWidget;
    auto* liveLayout = new QVBoxLayout(live);
    liveLayout->addWidget(m_field);
    liveLayout->addWidget(m_shake);
    plots->addTab(live, tr("Field and shake"));
    plots->addTab(m_xyz, tr("Raw axes"));
    plots->addTab(m_residuals, tr("Residuals"));
    m_paper = new PaperView;
    plots->addTab(m_paper, tr("The paper"));
    auto* split = new QSplitter;
    split->addWidget(left);
    split->addWidget(plots);
    split->setStretchFactor(1, 1);
    setCentralWidget(split);
    setMinimumSize(900, 600);

    auto* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open profile to verify…"), QKeySequence::Open, this,
                    &MainWindow::openProfileDialog);
    file->addAction(tr("&Save profile…"), QKeySequence::Save, this, &MainWindow::saveProfileAs);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    auto* device = menuBar()->addMenu(tr("&Device"));
    device->addAction(tr("&Simulated magnetometer"), QKeySequence(tr("Ctrl+M")), this,
                      [this] { startSimulated(); });
    device->addAction(tr("&Disconnect"), QKeySequence(tr("Ctrl+D")), &m_controller,
                      &BenchController::disconnectDevice);
    device->addAction(tr("&Restart collection"), QKeySequence(tr("Ctrl+R")), &m_controller,
                      &BenchController::restartCollection);

    connect(m_connection, &ConnectionPanel::simulateRequested, this, [this] { startSimulated(); });
    connect(m_connection, &ConnectionPanel::disconnectRequested, &m_controller,
            &BenchController::disconnectDevice);
    connect(m_connection, &ConnectionPanel::connectRequested, this,
            [this](const SessionOptions& o) {
                QString error;
                if (!m_controller.connectPort(o, &error))
                    m_connection->setStatus(LinkState::Failed, error);
            });
    connect(&m_controller, &BenchController::stateChanged, m_connection,
            &ConnectionPanel::setStatus);
    connect(&m_controller, &BenchController::stateChanged, this,
            [this](LinkState, const QString& message) { statusBar()->showMessage(message); });
    connect(&m_controller, &BenchController::reconnecting, this, [this](const QString& message) {
        m_connection->setStatus(LinkState::Failed, message);
        statusBar()->showMessage(message);
    });
    connect(&m_controller, &BenchController::fitUpdated, this, &MainWindow::showFit);
    connect(&m_controller, &BenchController::finished, this, [this] {
        statusBar()->showMessage(tr("Every gate passes: save the profile (Ctrl+S)."));
    });
    connect(m_refresh, &QTimer::timeout, this, &MainWindow::refresh);
    m_refresh->start(33); // ~30 Hz, whatever the sample rate

    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    statusBar()->showMessage(tr("Connect a magnetometer, or try the simulated one (Ctrl+M)."));
}

MainWindow::~MainWindow() = default;

void MainWindow::closeEvent(QCloseEvent* event)
{
    QSettings().setValue("window/geometry", saveGeometry());
    event->accept();
}

void MainWindow::startSimulated(double rateHz)
{
    QString error;
    if (!m_controller.connectSimulated(BenchController::simulatedBench(rateHz), &error))
        m_connection->setStatus(LinkState::Failed, error);
}

void MainWindow::refresh()
{
    const auto& samples = m_controller.session().samples();
    m_coverage->show(m_controller.collection());
    if (samples.empty())
        return;
    const double t1 = samples.back().t, t0 = std::max(0.0, t1 - kWindowSeconds);
    // Only the window on screen is looked at; at 1 000 samples/s that is 30 000 samples.
    std::size_t first = samples.size();
    while (first > 0 && samples[first - 1].t >= t0)
        --first;
    const auto& fit = m_controller.collection().fit();
    const bool corrected = m_verify || (fit && fit->ok);
    const AffineModel correction = m_verify    ? m_verify->correction
                                   : corrected ? fit->fit.correction
                                               : AffineModel();
    const double reference = m_verify    ? m_verify->referenceFieldNt
                             : corrected ? fit->fit.fieldNt
                                         : 0.0;
    std::vector<double> t, raw, cor, x, y, z, shakeRaw, shakeCor;
    for (std::size_t i = first; i < samples.size(); ++i) {
        const Eigen::Vector3d& nt = samples[i].sample.nt;
        t.push_back(samples[i].t);
        raw.push_back(nt.norm());
        x.push_back(nt.x());
        y.push_back(nt.y());
        z.push_back(nt.z());
        if (corrected)
            cor.push_back(m_verify ? m_verify->apply(nt).norm() // profiles here are made in nT
                                   : correction.correct(nt).norm());
        if (t.size() > 1) {
            shakeRaw.push_back(std::abs(raw.back() - raw[raw.size() - 2]));
            if (corrected)
                shakeCor.push_back(std::abs(cor.back() - cor[cor.size() - 2]));
        } else {
            shakeRaw.push_back(0.0);
            if (corrected)
                shakeCor.push_back(0.0);
        }
    }
    const int cols = m_field->columns();
    m_field->setXRange(t0, std::max(t1, t0 + 1.0));
    m_shake->setXRange(t0, std::max(t1, t0 + 1.0));
    m_xyz->setXRange(t0, std::max(t1, t0 + 1.0));
    m_field->setPoints(m_rawSeries, decimateMinMax(t, raw, t0, t1, cols));
    m_shake->setPoints(m_rawShake, decimateMinMax(t, shakeRaw, t0, t1, cols));
    if (corrected) {
        m_field->setPoints(m_correctedSeries, decimateMinMax(t, cor, t0, t1, cols));
        m_shake->setPoints(m_correctedShake, decimateMinMax(t, shakeCor, t0, t1, cols));
        m_field->setPoints(m_referenceSeries, {QPointF(t0, reference), QPointF(t1, reference)});
        double sum2 = 0.0;
        for (double b : cor)
            sum2 += (b - reference) * (b - reference);
        m_verificationRms = m_verify && !cor.empty() ? std::sqrt(sum2 / cor.size())
                                                     : std::numeric_limits<double>::quiet_NaN();
        if (m_verify)
            statusBar()->showMessage(tr("Verifying with %1: |B| rms %2 nT against %3 nT")
                                         .arg(m_verify->sensorId)
                                         .arg(m_verificationRms, 0, 'f', 1)
                                         .arg(reference, 0, 'f', 1));
    }
    if (m_xyz->isVisible()) { // a hidden tab costs nothing
        m_xyz->setPoints(m_x, decimateMinMax(t, x, t0, t1, cols));
        m_xyz->setPoints(m_y, decimateMinMax(t, y, t0, t1, cols));
        m_xyz->setPoints(m_z, decimateMinMax(t, z, t0, t1, cols));
    }
}

void MainWindow::showFit()
{
    const auto& fit = m_controller.collection().fit();
    if (!fit)
        return;
    if (!fit->ok) {
        m_gates->setGates({}, tr("The fit failed: %1").arg(fit->error));
        return;
    }
    // The residual histogram, drawn as steps.
    const Histogram h = shake::histogram(fit->fit.residuals, 40);
    if (!h.counts.empty()) {
        std::vector<QPointF> steps;
        const double w = (h.hi - h.lo) / static_cast<double>(h.counts.size());
        for (std::size_t i = 0; i < h.counts.size(); ++i) {
            steps.emplace_back(h.lo + w * i, h.counts[i]);
            steps.emplace_back(h.lo + w * (i + 1), h.counts[i]);
        }
        m_residuals->setXRange(h.lo, std::max(h.hi, h.lo + 1e-9));
        m_residuals->setPoints(m_residualSeries, steps);
    }
    QStringList failed;
    for (const Gate& g : fit->gates) {
        if (!g.pass)
            failed << g.label;
    }
    const QString summary = fit->passed ? tr("PASS — %1, residual %2 nT over %3 samples")
                                              .arg(scalarmodel::name(fit->fit.model))
                                              .arg(fit->fit.residualRms, 0, 'f', 1)
                                              .arg(fit->fit.samples)
                                        : tr("Not yet: %1").arg(failed.join(", "));
    m_gates->setGates(fit->gates, summary);
}

bool MainWindow::saveProfile(const QString& path, QString* error)
{
    const auto& fit = m_controller.collection().fit();
    if (!fit || !fit->ok) {
        *error = tr("There is no calibration yet: collect until the gates appear.");
        return false;
    }
    const CalibrationProfile p = CalibrationProfile::fromCalibration(
        *fit, InputUnits{}, QStringLiteral("bench"), QStringLiteral("given"));
    return p.save(path, error);
}

bool MainWindow::openProfile(const QString& path, QString* error)
{
    auto p = CalibrationProfile::load(path, error);
    if (!p)
        return false;
    m_verify = std::move(p);
    return true;
}

void MainWindow::openProfileDialog()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open calibration profile"),
                                                      QString(), tr("Profiles (*.json)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!openProfile(path, &error))
        QMessageBox::warning(this, tr("Not a usable profile"), error);
}

void MainWindow::saveProfileAs()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Save calibration profile"),
                                                      QString(), tr("Profiles (*.json)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!saveProfile(path, &error))
        QMessageBox::warning(this, tr("Not saved"), error);
    else
        statusBar()->showMessage(tr("Saved %1").arg(path));
}

} // namespace magbench
