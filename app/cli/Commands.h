#pragma once

#include <QStringList>

/// The subcommands of magbench-cli; each takes its own arguments and returns the exit code.
namespace cli {

int runPaper(const QStringList& args);
int runSimulate(const QStringList& args);
int runFitReference(const QStringList& args);
int runCalibrate(const QStringList& args);
int runApply(const QStringList& args);
int runExport(const QStringList& args);
int runReport(const QStringList& args);
int runHistory(const QStringList& args);
int runServeSim(const QStringList& args);
int runRecord(const QStringList& args);
int runPorts(const QStringList& args);
int runDemo(const QStringList& args);
int runWrite(const QStringList& args);
int runShake(const QStringList& args);
int runLine(const QStringList& args);

} // namespace cli
