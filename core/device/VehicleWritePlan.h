#pragma once

#include "device/VehicleCompass.h"
#include "export/FirmwareExport.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace magbench {

struct CalibrationProfile;
class DeviceSession;

/// What a write of a profile into a flight controller's compass sends, or why nothing may be
/// sent: the one rule the CLI's `write` and the window's Write to device both follow.
struct VehicleWritePlan
{
    bool ok = false;
    QString refusal; ///< why nothing may be sent (a sentence naming what is unusual)
    std::vector<FirmwareParameter> parameters;
    QStringList notes; ///< the export's notes: units, frame, range warnings
};

/// The plan for writing `profile` (from `file`, for messages) into compass `here` of the vehicle
/// on the link. Refused: a profile not recorded from a vehicle's compass (unless `unchecked`),
/// one recorded from another compass number or another device id, a PX4 compass without a
/// device id, a profile the export refuses (non-finite, singular). A FAIL is the caller's to
/// refuse or ask about. ArduPilot's COMPASS_DEV_ID is the driver's and is never written; PX4's
/// CAL_MAGn_ID is written with the vehicle's device id.
VehicleWritePlan planVehicleWrite(const CalibrationProfile& profile, const QString& file,
                                  const VehicleCompass& here, bool unchecked);

/// The vehicle's own |B|: what it reports with its correction applied (SCALED_IMU's numbers, not
/// the samples with that correction undone), over the session's samples from number `first` on.
struct OwnField
{
    long long samples = 0;
    double meanNt = 0.0;
    double rmsNt = 0.0; ///< rms of |B| − the field (the profile's, else the mean)
    double fieldNt = 0.0;
    /// "mean 49 998 nT, rms deviation 41.0 nT (0.08 %) from 50 000 nT, over 250 samples".
    QString text() const;
};
OwnField ownField(const DeviceSession& session, std::size_t first, double fieldNt);

} // namespace magbench
