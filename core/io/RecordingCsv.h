#pragma once

#include "CsvTable.h"
#include "Recording.h"

#include <QString>

#include <optional>

namespace magbench {

/// Recordings as CSV: header `t,x,y,z,ref_x,ref_y,ref_z` (nT), reference columns optional.
namespace recordingcsv {

enum class Reference { Optional, Required };

/// Reads a recording. Needs columns naming x, y, z by the one rule of axisnames ("x", "mx",
/// "Mag_X", "B1z_nT", quoted or not; t or time optional), or three bare numeric columns; with
/// Reference::Required also ref_x, ref_y, ref_z. A value no magnetometer gives (|v| above
/// limits::kMaxRawValue) is refused. Errors name the file, line and column. With `extraColumn`,
/// that column's values are put in *extra in the same pass (an error when there is none, and
/// *missingExtra set).
std::optional<Recording> read(const QString& path, Reference reference, QString* error,
                              const QString& extraColumn = QString(),
                              std::vector<double>* extra = nullptr, bool* missingExtra = nullptr);
/// The same from a table already read; `source` names it in messages.
std::optional<Recording> fromTable(const CsvTable& table, const QString& source,
                                   Reference reference, QString* error,
                                   const QString& extraColumn = QString(),
                                   std::vector<double>* extra = nullptr,
                                   bool* missingExtra = nullptr);
/// Writes a recording atomically; returns false with a message when the file cannot be written.
bool write(const QString& path, const Recording& recording, QString* error);

} // namespace recordingcsv
} // namespace magbench
