// The profile verified over what is on show: a visible overlay on the session (its banner, the
// corrected traces in the profile's correction, the rms against the reference), never a hidden
// switch; Close puts the session's own fit back.
#include "MainWindow.h"

#include "LivePlot.h"
#include "VerdictBanner.h"

#include "calibration/Verification.h"
#include "field/ReferenceField.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>

#include <limits>

namespace magbench {

bool MainWindow::openProfile(const QString& path, QString* error)
{
    auto p = CalibrationProfile::load(path, error);
    if (!p)
        return false;
    verifyProfile(*p, QFileInfo(path).fileName());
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

void MainWindow::verifyProfile(const CalibrationProfile& profile, const QString& label)
{
    m_verify = Verification{profile, label, nullptr, ++m_verifyGeneration};
    if (shownRun()) {
        // The recording's samples with the profile's correction, built where the recording's
        // own traces were: a long recording takes a moment, and not the window's.
        m_pool.start([this, run = work().recordingRun(), correction = profile.correction,
                      generation = m_verifyGeneration] {
            auto traces = std::make_shared<const LiveTraces>(plotTraces(*run, correction));
            QMetaObject::invokeMethod(this, [this, traces, generation] {
                if (m_verify && m_verify->generation == generation && shownRun()) {
                    m_verify->recording = traces;
                    m_plotted.reset();
                }
            });
        });
    }
    m_verificationRms = std::numeric_limits<double>::quiet_NaN();
    m_plotted.reset();
    m_verifyBanner->setVisible(true);
    statusBar()->showMessage(tr("Verifying with %1 (sensor %2): the corrected traces show the "
                                "profile's correction until the banner is closed.")
                                 .arg(label, profile.sensorId));
    refresh();
}

void MainWindow::closeVerification()
{
    if (!m_verify)
        return;
    m_verify.reset();
    m_verifyBanner->hide();
    m_verificationRms = std::numeric_limits<double>::quiet_NaN();
    m_plotted.reset();
    statusBar()->showMessage(tr("Verification closed: the corrected traces show the %1 again.")
                                 .arg(shownRun() ? tr("recording's fit") : tr("live fit")));
    refresh();
}

std::optional<std::pair<double, QString>> MainWindow::shownReference() const
{
    if (shownRun()) {
        const ScalarFitReport& f = shownRun()->result.fit;
        if (f.fieldKnown)
            return std::pair(f.fieldNt, work().referenceSource());
        return std::nullopt;
    }
    const CalibrationOptions& o = m_controller.options().calibration;
    if (o.fit.fieldNt)
        return std::pair(*o.fit.fieldNt, o.referenceSource);
    return std::nullopt;
}

void MainWindow::updateVerification(double t0, double t1)
{
    // The legend says which correction the corrected traces show.
    const QString corrected = m_verify
                                  ? tr("corrected (profile of %1)").arg(m_verify->profile.sensorId)
                              : shownRun() ? tr("corrected (the recording's fit)")
                                       : tr("corrected (live fit)");
    if (m_field->seriesName(m_correctedSeries) != corrected) {
        m_field->setSeriesName(m_correctedSeries, corrected);
        m_correctedLabel = corrected; // the shake plot adds its figures
        m_shakeAtMs = -1;
        m_plotted.reset();
    }
    if (!m_verify)
        return;
    if (shownRun() && !m_verify->recording) {
        m_verificationRms = std::numeric_limits<double>::quiet_NaN();
        m_verifyBanner->say(VerdictBanner::Kind::Verify, tr("Verifying"),
                            tr("%1 (sensor %2): applying it to the recording…")
                                .arg(m_verify->label, m_verify->profile.sensorId));
        return;
    }
    const LiveTraces& traces = shownRun() ? *m_verify->recording : m_live;
    const auto bench = shownReference();
    const double reference = bench ? bench->first : m_verify->profile.referenceFieldNt;
    const QString against = bench ? (bench->second.isEmpty() ? tr("the reference")
                                                             : shownReferenceSource(bench->second))
                                  : tr("the profile's own reference");
    const VerificationFigure figure =
        verificationFigure(traces, reference, m_controller.options().calibration.gates, t0, t1);
    m_verificationRms = figure.rmsNt;
    const QString who = tr("%1 (sensor %2)").arg(m_verify->label, m_verify->profile.sensorId);
    QString detail;
    VerdictBanner::Kind kind = VerdictBanner::Kind::Verify;
    if (traces.empty()) {
        detail = tr("%1: waiting for samples to apply it to.").arg(who);
    } else if (traces.updating()) { // a long session takes the profile a step at a time
        detail = tr("%1: applying it to the samples so far…").arg(who);
    } else {
        kind = figure.pass ? VerdictBanner::Kind::Verify : VerdictBanner::Kind::Fail;
        detail = tr("%1: rms %2 nT against %3 nT (%4) — %5 (needs ≤ %6 nT)")
                     .arg(who, nT(figure.rmsNt), nT(reference), against,
                          figure.pass ? tr("PASS") : tr("FAIL"), nT(figure.limitNt));
    }
    m_verifyBanner->say(kind, tr("Verifying"), detail);
}

} // namespace magbench
