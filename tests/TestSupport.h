#pragma once

#include "model/PaperParams.h"

#include <QFile>
#include <QProcess>
#include <QString>

#include <random>

/// Helpers shared by the test suites.
namespace testsupport {

/// Random but plausible sensor errors: angles within ±maxAngle (rad), scales 0.8–1.2, offsets
/// within ±maxOffset (nT).
inline magbench::PaperParams randomParams(std::mt19937_64& rng, double maxAngle = 0.05,
                                          double maxOffset = 500.0)
{
    std::uniform_real_distribution<double> angle(-maxAngle, maxAngle), scale(0.8, 1.2),
        offset(-maxOffset, maxOffset);
    magbench::PaperParams p;
    p.alpha = angle(rng);
    p.beta = angle(rng);
    p.gamma = angle(rng);
    p.kx = scale(rng);
    p.ky = scale(rng);
    p.kz = scale(rng);
    p.offset = {offset(rng), offset(rng), offset(rng)};
    return p;
}

/// Writes bytes to a file and returns its path.
inline QString writeFile(const QString& path, const QByteArray& content)
{
    QFile f(path);
    if (f.open(QIODevice::WriteOnly))
        f.write(content);
    return path;
}

/// How a program run ended: its exit code and what it printed.
struct Run
{
    int code = -1;
    bool crashed = false; ///< crashed, or killed for taking longer than allowed
    QByteArray out, err;
};

/// Runs a program to its end, in `env` when one is given and in `workingDir` when one is given;
/// killed (and marked crashed) after timeoutMs.
inline Run run(const QString& program, const QStringList& args,
               const QProcessEnvironment& env = {}, int timeoutMs = 120000,
               const QString& workingDir = {})
{
    QProcess p;
    if (!env.isEmpty())
        p.setProcessEnvironment(env);
    if (!workingDir.isEmpty())
        p.setWorkingDirectory(workingDir);
    p.start(program, args);
    Run r;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        r.crashed = true;
        return r;
    }
    r.code = p.exitCode();
    r.crashed = p.exitStatus() != QProcess::NormalExit;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

} // namespace testsupport
