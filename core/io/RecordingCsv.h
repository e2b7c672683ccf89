#pragma once

#include "Recording.h"

#include <QString>

#include <optional>

namespace magbench {

/// Recordings as CSV: header `t,x,y,z,ref_x,ref_y,ref_z` (nT), reference columns optional.
namespace recordingcsv {

enum class Reference { Optional, Required };

/// Reads a recording. Needs columns x, y, z (t optional), or three bare numeric columns; with
/// Reference::Required also ref_x, ref_y, ref_z. Errors name the file, line and column.
std::optional<Recording> read(const QString& path, Reference reference, QString* error);
/// Writes a recording atomically; returns false with a message when the file cannot be written.
bool write(const QString& path, const Recording& recording, QString* error);

} // namespace recordingcsv
} // namespace magbench
