#pragma once

#include <QColor>
#include <QPointF>
#include <QString>
#include <QWidget>

#include <memory>
#include <vector>

namespace magbench {

/// A line plot of a few series; the only class that touches Qt Charts. The caller hands it points
/// already decimated to its width (decimateMinMax, LiveTraces) at a bounded rate; it never replots
/// per sample.
class LivePlot : public QWidget
{
    Q_OBJECT

public:
    explicit LivePlot(const QString& title, const QString& yLabel, QWidget* parent = nullptr,
                      const QString& xLabel = tr("time (s)"));
    ~LivePlot() override;

    /// Adds a series; returns its index.
    int addSeries(const QString& name, const QColor& color);
    /// The series' name in the legend (what it shows, e.g. which correction).
    void setSeriesName(int series, const QString& name);
    QString seriesName(int series) const;
    /// Replaces a series' points.
    void setPoints(int series, const std::vector<QPointF>& points);
    /// The x axis' title (what x is, in which unit).
    void setXLabel(const QString& label);
    QString xLabel() const;
    /// Draws a dot at each point of a series (a few points, each a measurement).
    void setMarkers(int series, bool markers);
    /// The x range shown; y follows the data.
    void setXRange(double x0, double x1);
    double xMin() const;
    double xMax() const;
    /// Pixel columns available for data: what to decimate to.
    int columns() const;
    int pointCount(int series) const;
    /// The plot area's background: the palette's base colour, light or dark.
    QColor backgroundColor() const;

protected:
    void changeEvent(QEvent* event) override;

private:
    void applyPalette();

    struct Impl;
    std::unique_ptr<Impl> m;
};

} // namespace magbench
