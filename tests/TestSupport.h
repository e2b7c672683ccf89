#pragma once

#include "model/PaperParams.h"

#include <QFile>
#include <QString>

#include <random>

/// Helpers shared by the test suites.
namespace testsupport {

/// Random but plausible sensor errors: angles within ±0.05 rad, scales 0.8–1.2, offsets ±500 nT.
inline magbench::PaperParams randomParams(std::mt19937_64& rng)
{
    std::uniform_real_distribution<double> angle(-0.05, 0.05), scale(0.8, 1.2), offset(-500, 500);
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

} // namespace testsupport
