#include "Decimation.h"

#include <algorithm>
#include <cmath>

namespace magbench {

std::vector<QPointF> decimateMinMax(const std::vector<double>& xs, const std::vector<double>& ys,
                                    double t0, double t1, int columns)
{
    std::vector<QPointF> out;
    if (xs.empty() || columns <= 0 || !(t1 > t0) || xs.size() != ys.size())
        return out;
    const auto first = std::lower_bound(xs.begin(), xs.end(), t0);
    const auto last = std::upper_bound(first, xs.end(), t1);
    const auto begin = static_cast<std::size_t>(first - xs.begin());
    const auto end = static_cast<std::size_t>(last - xs.begin());
    if (end - begin <= static_cast<std::size_t>(2 * columns)) {
        for (std::size_t i = begin; i < end; ++i)
            out.emplace_back(xs[i], ys[i]);
        return out;
    }
    out.reserve(static_cast<std::size_t>(2 * columns));
    const double width = (t1 - t0) / columns;
    std::size_t i = begin;
    for (int c = 0; c < columns && i < end; ++c) {
        const double edge = t0 + (c + 1) * width;
        const std::size_t start = i;
        std::size_t lo = i, hi = i;
        for (; i < end && (xs[i] < edge || c == columns - 1); ++i) {
            if (ys[i] < ys[lo])
                lo = i;
            if (ys[i] > ys[hi])
                hi = i;
        }
        if (i == start)
            continue; // an empty column
        if (lo == hi) {
            out.emplace_back(xs[lo], ys[lo]);
        } else {
            // In time order, so the line goes through both extremes as the data did.
            const std::size_t a = std::min(lo, hi), b = std::max(lo, hi);
            out.emplace_back(xs[a], ys[a]);
            out.emplace_back(xs[b], ys[b]);
        }
    }
    return out;
}

} // namespace magbench
