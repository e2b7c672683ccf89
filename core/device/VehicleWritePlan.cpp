#include "device/VehicleWritePlan.h"

#include "device/DeviceSession.h"
#include "profile/CalibrationProfile.h"

#include <QCoreApplication>

#include <cmath>

namespace magbench {

VehicleWritePlan planVehicleWrite(const CalibrationProfile& profile, const QString& file,
                                  const VehicleCompass& here, bool unchecked)
{
    VehicleWritePlan plan;
    const auto refuse = [&](const QString& why) {
        plan.refusal = why;
        return plan;
    };
    if (!profile.vehicle && !unchecked)
        return refuse(QCoreApplication::translate(
                          "vehicle", "%1 was not recorded from a flight controller's compass, so "
                                     "nothing says it belongs to this vehicle's compass %2. "
                                     "Nothing was sent; record the calibration over MAVLink, or "
                                     "write it as unchecked.")
                          .arg(file)
                          .arg(here.compass));
    if (profile.vehicle && profile.vehicle->compass != here.compass)
        return refuse(QCoreApplication::translate(
                          "vehicle", "%1 is the calibration of %2, not of compass %3. Nothing "
                                     "was sent.")
                          .arg(file, profile.vehicle->describe())
                          .arg(here.compass));
    // Another sensor's calibration never goes in: the device id must be the profile's.
    if (profile.vehicle && profile.vehicle->deviceId != 0 &&
        here.deviceId != profile.vehicle->deviceId)
        return refuse(QCoreApplication::translate(
                          "vehicle", "This vehicle's compass %1 has device id %2, but %3 is the "
                                     "calibration of %4: another sensor's. Nothing was sent.")
                          .arg(here.compass)
                          .arg(here.deviceId)
                          .arg(file, profile.vehicle->describe()));
    if (here.deviceId == 0 && here.autopilot == Autopilot::Px4)
        return refuse(QCoreApplication::translate(
                          "vehicle", "The vehicle did not give compass %1's device id (%2), which "
                                     "PX4 needs to tie a calibration to its sensor. Nothing was "
                                     "sent.")
                          .arg(here.compass)
                          .arg(autopilot::deviceIdParameter(here.autopilot, here.compass)));
    ExportOptions eo;
    eo.instance = here.autopilot == Autopilot::ArduPilot ? here.compass : here.compass - 1;
    // PX4 takes CAL_MAGn_ID with the values; ArduPilot's COMPASS_DEV_ID is the driver's, checked
    // above and never written, so the export is not given it.
    if (here.autopilot == Autopilot::Px4)
        eo.deviceId = here.deviceId;
    CalibrationProfile target = profile;
    target.vehicle.reset(); // checked above; the vehicle's own id goes in
    const ExportResult r = exportProfile(
        target,
        here.autopilot == Autopilot::ArduPilot ? ExportFormat::ArduPilot : ExportFormat::Px4, eo);
    if (!r.ok)
        return refuse(QStringLiteral("%1: %2").arg(file, r.error));
    plan.parameters = r.parameters;
    plan.notes = r.notes;
    plan.ok = true;
    return plan;
}

OwnField ownField(const DeviceSession& s, std::size_t first, double fieldNt)
{
    OwnField f;
    std::vector<double> b;
    for (std::size_t i = std::max(first, s.firstKept()); i < s.sampleCount(); ++i)
        b.push_back(s.samples()[i - s.firstKept()].sample.raw.norm() * 100.0); // mgauss → nT
    if (b.empty())
        return f;
    f.samples = static_cast<long long>(b.size());
    double sum = 0.0;
    for (double v : b)
        sum += v;
    f.meanNt = sum / double(b.size());
    f.fieldNt = fieldNt > 0.0 ? fieldNt : f.meanNt;
    double sq = 0.0;
    for (double v : b)
        sq += (v - f.fieldNt) * (v - f.fieldNt);
    f.rmsNt = std::sqrt(sq / double(b.size()));
    return f;
}

QString OwnField::text() const
{
    if (samples == 0)
        return QCoreApplication::translate("vehicle", "no samples (the compass did not stream)");
    return QCoreApplication::translate("vehicle",
                                       "mean %1 nT, rms deviation %2 nT (%3 %) from %4 nT, over "
                                       "%5 samples")
        .arg(meanNt, 0, 'f', 0)
        .arg(rmsNt, 0, 'f', 1)
        .arg(100.0 * rmsNt / fieldNt, 0, 'f', 2)
        .arg(fieldNt, 0, 'f', 0)
        .arg(samples);
}

} // namespace magbench
