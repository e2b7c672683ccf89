#pragma once

/// What no magnetometer gives: the bounds by which a recording, a command line and a profile are
/// refused before a number past them reaches a fit, a file or a device (docs/profile-format.md).
namespace magbench::limits {

/// The largest calibration profile any reader takes (one is a few kB).
constexpr long long kMaxProfileBytes = 16LL << 20;

/// A raw number in a recording, in any unit (nT, µT, gauss, counts): a 24-bit sensor's counts
/// are below 1.7e7, the strongest fields below 1e10 nT (10 T).
constexpr double kMaxRawValue = 1e10;
/// How many nT one unit of the raw input is: from a milli-nT count to a millitesla.
constexpr double kMinNtPerUnit = 1e-3, kMaxNtPerUnit = 1e7;
/// A field or an offset, in nT: 100 gauss, past any magnetometer's range.
constexpr double kMaxFieldNt = 1e7;
/// The weakest reference field a calibration is made against: 1 nT (a 1e-300 one would export as
/// 0.000 µT, and scale a correction to nothing).
constexpr double kMinFieldNt = 1.0;
constexpr double kMaxOffsetNt = 1e7;
/// The magnitudes of a recording in nT, once its units are known: below 1 nT or above 1e8 nT
/// (1 T) the units are wrong.
constexpr double kMinMedianNt = 1.0, kMaxMedianNt = 1e8;

} // namespace magbench::limits
