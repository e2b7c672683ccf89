#pragma once

#include "CertificateCanvas.h"

#include <QPointF>

#include <optional>
#include <vector>

namespace magbench::certificate {

/// One line of a plot, already decimated to the page's resolution.
struct PlotSeries
{
    std::vector<QPointF> points;
    QColor colour;
    QString label;
    bool filled = false; ///< the area from 0 up to the line, in a light tint of the colour
};

/// The frame of a plot: its axes and an optional horizontal reference line.
struct PlotSpec
{
    QString xLabel, yLabel;
    QString caption; ///< small print at the left of the legend line
    double x0 = 0.0, x1 = 1.0;
    std::optional<double> reference;
    QString referenceLabel;
    bool yFromZero = false; ///< the y axis starts at 0 (magnitudes)
    double minLeftMm = 0.0; ///< at least this much room left of the area, to align plots
};

/// A line plot in rect: the legend above, the plot area with ticks and grid, the axis labels
/// below and to the left. Returns the plot area (inside the axes), in pixels.
QRectF drawLinePlot(Canvas& canvas, const QRectF& rect, const std::vector<PlotSeries>& series,
                    const PlotSpec& spec);

/// Round tick values (1, 2, 5 × 10ⁿ apart) covering lo … hi with about `target` of them.
std::vector<double> niceTicks(double lo, double hi, int target, double* step);

} // namespace magbench::certificate
