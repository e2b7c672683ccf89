#pragma once

#include <Eigen/Core>

#include <QColor>
#include <QPalette>
#include <QRectF>

#include <vector>

class QPainter;

namespace magbench {

/// How the coverage map looks: the window takes its palette, the certificate print colours.
struct CoverageMapStyle
{
    QColor background, empty, thin, filled, frame;
    double frameWidth = 1.0; ///< in device pixels
    double cellGap = 0.5;    ///< between neighbouring cells, in device pixels
    int thinBelow = 3;       ///< a cell with fewer directions than this is thin

    static CoverageMapStyle fromPalette(const QPalette& palette);
};

/// The 100 equal-area cells of SphereCoverage in Lambert's cylindrical equal-area projection
/// (longitude across, z down from +z to −z), each filled by its count, framed, with +z and −z
/// marked. counts: one per cell.
void drawCoverageMap(QPainter& painter, const QRectF& rect, const std::vector<int>& counts,
                     const CoverageMapStyle& style);

/// Where a direction lies on a map drawn in rect.
QPointF coverageMapPoint(const Eigen::Vector3d& direction, const QRectF& rect);

} // namespace magbench
