#include "OrientationRegions.h"

#include <array>
#include <cmath>

namespace magbench::orientationregion {
namespace {

/// The icosahedron's vertices, (0, ±1, ±φ) and its cyclic permutations, normalised.
const std::array<Eigen::Vector3d, kRegions>& vertices()
{
    static const std::array<Eigen::Vector3d, kRegions> v = [] {
        const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
        std::array<Eigen::Vector3d, kRegions> out;
        int k = 0;
        for (const double a : {1.0, -1.0}) {
            for (const double b : {phi, -phi}) {
                out[k++] = Eigen::Vector3d(0, a, b).normalized();
                out[k++] = Eigen::Vector3d(a, b, 0).normalized();
                out[k++] = Eigen::Vector3d(b, 0, a).normalized();
            }
        }
        return out;
    }();
    return v;
}

} // namespace

int of(const Eigen::Vector3d& direction)
{
    int best = 0;
    double most = -2.0;
    const Eigen::Vector3d d = direction.normalized();
    for (int k = 0; k < kRegions; ++k) {
        const double c = vertices()[k].dot(d);
        if (c > most) {
            most = c;
            best = k;
        }
    }
    return best;
}

Eigen::Vector3d centre(int region)
{
    return vertices()[static_cast<std::size_t>(region)];
}

std::vector<int> ofSamples(const std::vector<Eigen::Vector3d>& samples,
                           const Eigen::Vector3d& centre)
{
    std::vector<int> regions(samples.size(), -1);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const Eigen::Vector3d d = samples[i] - centre;
        if (d.allFinite() && d.squaredNorm() > 0.0)
            regions[i] = of(d);
    }
    return regions;
}

language::Text describeText(int region)
{
    const Eigen::Vector3d c = centre(region);
    return language::Text::of("regions", QT_TRANSLATE_NOOP("regions", "the field directions "
                                                                      "around (%1, %2, %3)"))
        .arg(c.x() + 0.0, 0, 'f', 2)
        .arg(c.y() + 0.0, 0, 'f', 2)
        .arg(c.z() + 0.0, 0, 'f', 2);
}

QString describe(int region)
{
    return describeText(region).shown;
}

} // namespace magbench::orientationregion
