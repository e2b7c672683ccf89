#pragma once

#include <QPointF>

#include <vector>

namespace magbench {

/// Min/max decimation for plotting: at most two points per pixel column between t0 and t1, so a
/// plot of an hour at 1 000 samples/s costs what its width costs. xs must be ascending.
std::vector<QPointF> decimateMinMax(const std::vector<double>& xs, const std::vector<double>& ys,
                                    double t0, double t1, int columns);

} // namespace magbench
