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

/// Every text the certificate draws, page after page, one per line.
inline QString allText(const magbench::CertificateInput& input)
{
    QStringList all;
    for (const QStringList& page : magbench::certificateText(input))
        all << page;
    return all.join(QLatin1Char('\n'));
}

} // namespace reporttest
