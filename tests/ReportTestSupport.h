#pragma once
// The certificate suites' input: a calibration of a real recording (tests/data), as the window
// and magbench-cli make one.
#include "Certificate.h"
#include "calibration/Calibration.h"
#include "field/ReferenceField.h"
#include "io/RecordingCsv.h"
#include "io/Units.h"

#include <QtGlobal>

namespace reporttest {

/// The certificate input of tests/data/NAME calibrated for `sensorId`, by "A. Technician", its
/// reference unknown; a recording that does not read or calibrate ends the suite.
inline magbench::CertificateInput calibrated(const QString& name, const QString& sensorId)
{
    using namespace magbench;
    const QString path = QStringLiteral(MAGBENCH_SOURCE_DIR "/tests/data/") + name;
    QString error;
    const auto rec = recordingcsv::read(path, recordingcsv::Reference::Optional, &error);
    if (!rec)
        qFatal("%s", qPrintable(error));
    const auto units = units::guess(rec->output, &error);
    if (!units)
        qFatal("%s", qPrintable(error));
    CertificateInput input;
    input.t = rec->time;
    input.rawNt = units->toNt(rec->output);
    const CalibrationResult r = calibrate(input.rawNt, CalibrationOptions{});
    if (!r.ok)
        qFatal("%s", qPrintable(r.error));
    input.profile =
        CalibrationProfile::fromCalibration(r, *units, sensorId, notAbsoluteReferenceSource());
    input.profile.operatorName = QStringLiteral("A. Technician");
    input.profile.recording = path;
    return input;
}

/// The two calibrations the certificate suites draw: a PASS (the HMC5883L sphere) and a FAIL (the
/// phone); either one of the other verdict ends the suite.
struct PassAndFail
{
    magbench::CertificateInput pass =
        calibrated("sunsided_set2_full_sphere_hmc5883l_gauss.csv", QStringLiteral("HMC-TEST-0042"));
    magbench::CertificateInput fail =
        calibrated("phone_simorxb_mag_uncal_uT.csv", QStringLiteral("PHONE-7"));
    PassAndFail()
    {
        if (!pass.profile.quality.value("passed").toBool() ||
            fail.profile.quality.value("passed").toBool())
            qFatal("the certificate suites' PASS and FAIL calibrations are not what they were");
    }
};

/// Every text the certificate draws, page after page, one per line.
inline QString allText(const magbench::CertificateInput& input)
{
    QStringList all;
    for (const QStringList& page : magbench::certificateText(input))
        all << page;
    return all.join(QLatin1Char('\n'));
}

} // namespace reporttest
