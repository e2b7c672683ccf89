#pragma once

#include <QString>
#include <QStringList>

namespace magbench {

/// The one guard of every file MagBench writes: each command of magbench-cli and each save
/// dialog of the window asks it before writing. An output is refused, with the reason, when it
/// is (by any path: a link, "..", another name):
///  - one of the files the job reads (`inputs`);
///  - the recording a profile among `inputs` was made from;
///  - a calibration history database (an SQLite file, or one of `databases`);
///  - an existing calibration profile, unless `mayReplaceProfile` (--force);
///  - a folder.
/// (A device such as /dev/null or /dev/full is written to, and its error said.)
struct OutputRequest
{
    QString path;
    QString flag;                   ///< "--out", "--pdf" … for the message; empty in the window
    QStringList inputs;             ///< files read to make it
    QStringList databases;          ///< history databases in use (need not exist yet)
    bool mayReplaceProfile = false; ///< --force
};

/// Empty when `request.path` may be written; otherwise why not, in words that name the file.
QString outputRefusal(const OutputRequest& request);

/// The guard of every file MagBench reads (recordings, profiles): empty when `path` is a regular
/// file, else why it is not read. A pipe, a device or a socket is refused before it is opened
/// (opening a FIFO with no writer blocks; one fed for ever has no end), so no reader waits on
/// one and none grows without a bound.
QString inputRefusal(const QString& path);

/// `path` when nothing is there, else the first free of NAME_2.EXT, NAME_3.EXT, …: what a
/// proposal offers instead of a file that exists.
QString unusedPath(const QString& path);

/// Whether the file starts as an SQLite database does ("SQLite format 3").
bool isSqliteFile(const QString& path);
/// Whether the file is a MagBench calibration profile (JSON with "format": "magbench-profile").
bool isProfileFile(const QString& path);

} // namespace magbench
