#include "CoverageMap.h"

#include "analysis/SphereCoverage.h"

#include <QPainter>

#include <cmath>
#include <numbers>

namespace magbench {

CoverageMapStyle CoverageMapStyle::fromPalette(const QPalette& pal)
{
    CoverageMapStyle s;
    s.background = pal.color(QPalette::Base);
    s.empty = pal.color(QPalette::Mid);
    s.thin = QColor(230, 170, 40);
    s.filled = QColor(40, 170, 80);
    s.frame = pal.color(QPalette::Text);
    return s;
}

QPointF coverageMapPoint(const Eigen::Vector3d& d, const QRectF& r)
{
    // Lambert's cylindrical equal-area projection: equal cells stay equal on the page.
    const Eigen::Vector3d u = d.normalized();
    double lon = std::atan2(u.y(), u.x()); // 0 … 2π, as the cells count it
    if (lon < 0.0)
        lon += 2 * std::numbers::pi;
    return {r.left() + lon / (2 * std::numbers::pi) * r.width(),
            r.top() + (1.0 - u.z()) / 2.0 * r.height()};
}

void drawCoverageMap(QPainter& p, const QRectF& r, const std::vector<int>& counts,
                     const CoverageMapStyle& style)
{
    p.save();
    p.fillRect(r, style.background);
    // Each cell as its own patch of the equal-area map: a band of z, a slice of longitude.
    const double g = style.cellGap;
    for (int i = 0; i < SphereCoverage::kCells; ++i) {
        const auto [zTop, zBottom, lon0, lon1] = SphereCoverage::cellBounds(i);
        const QRectF cell(r.left() + (lon0 / (2 * std::numbers::pi)) * r.width(),
                          r.top() + (1.0 - zTop) / 2.0 * r.height(),
                          (lon1 - lon0) / (2 * std::numbers::pi) * r.width(),
                          (zTop - zBottom) / 2.0 * r.height());
        const auto index = static_cast<std::size_t>(i);
        const int n = index < counts.size() ? counts[index] : 0;
        const QColor fill = n == 0 ? style.empty : n < style.thinBelow ? style.thin : style.filled;
        p.fillRect(cell.adjusted(g, g, -g, -g), fill);
    }
    p.setPen(QPen(style.frame, style.frameWidth));
    p.setBrush(Qt::NoBrush);
    p.drawRect(r);
    const double dx = 4.0 * style.frameWidth, dy = 2.0 * style.frameWidth;
    p.drawText(r.adjusted(dx, dy, 0, 0), Qt::AlignLeft | Qt::AlignTop, QStringLiteral("+z"));
    p.drawText(r.adjusted(dx, 0, 0, -dy), Qt::AlignLeft | Qt::AlignBottom, QStringLiteral("−z"));
    p.restore();
}

} // namespace magbench
