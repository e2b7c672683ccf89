#include "ShakeAnalysis.h"

#include <algorithm>
#include <cmath>

namespace magbench::shake {
namespace {

double percentile(std::vector<double> sorted, double q)
{
    if (sorted.empty())
        return 0.0;
    // Linear interpolation between closest ranks.
    const double pos = q * static_cast<double>(sorted.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const auto hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

} // namespace

std::vector<double> totalField(const std::vector<Eigen::Vector3d>& vectors)
{
    std::vector<double> f;
    f.reserve(vectors.size());
    for (const auto& v : vectors)
        f.push_back(v.norm());
    return f;
}

ShakeStats analyze(const std::vector<Eigen::Vector3d>& vectors)
{
    ShakeStats s;
    s.samples = static_cast<int>(vectors.size());
    s.totalField = totalField(vectors);
    if (s.totalField.empty())
        return s;
    const auto [mn, mx] = std::minmax_element(s.totalField.begin(), s.totalField.end());
    s.fieldMin = *mn;
    s.fieldMax = *mx;

    std::vector<double> magnitude;
    for (std::size_t i = 1; i < s.totalField.size(); ++i) {
        const double d = s.totalField[i] - s.totalField[i - 1];
        s.shake.push_back(d);
        magnitude.push_back(std::abs(d));
    }
    if (magnitude.empty())
        return s;
    double sum = 0.0, sum2 = 0.0;
    for (double m : magnitude) {
        sum += m;
        sum2 += m * m;
        s.shakeMax = std::max(s.shakeMax, m);
    }
    s.shakeMean = sum / magnitude.size();
    s.shakeRms = std::sqrt(sum2 / magnitude.size());
    std::sort(magnitude.begin(), magnitude.end());
    s.shakeP50 = percentile(magnitude, 0.50);
    s.shakeP95 = percentile(magnitude, 0.95);
    s.shakeP99 = percentile(magnitude, 0.99);
    return s;
}

Histogram histogram(const std::vector<double>& values, int bins)
{
    Histogram h;
    if (values.empty() || bins <= 0)
        return h;
    const auto [mn, mx] = std::minmax_element(values.begin(), values.end());
    h.lo = *mn;
    h.hi = *mx;
    h.counts.assign(bins, 0);
    const double width = (h.hi - h.lo) / bins;
    for (double v : values) {
        int b = width > 0.0 ? static_cast<int>((v - h.lo) / width) : 0;
        h.counts[std::clamp(b, 0, bins - 1)]++;
    }
    return h;
}

} // namespace magbench::shake
