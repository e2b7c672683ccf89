#pragma once

#include "io/DisplayUnits.h"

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
///
/// Both axes have round ticks (1, 2, 5 × 10ⁿ apart) whatever the range; y follows the data. An
/// axis that carries a field takes its points in nT and shows them in the display unit, its title
/// saying the unit. With no points at all the plot says what to do (the empty text) instead of
/// drawing empty axes.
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
    /// Draws a series dashed (and a little wider, so that the dashes show): a reference line.
    void setSeriesDashed(int series, bool dashed);
    Qt::PenStyle seriesPenStyle(int series) const;
    /// Replaces a series' points (nT on an axis that carries a field).
    void setPoints(int series, const std::vector<QPointF>& points);
    /// The x axis' title as drawn (what x is, in which unit).
    QString xLabel() const;
    /// Draws a dot at each point of a series (a few points, each a measurement).
    void setMarkers(int series, bool markers);
    /// Every series emptied.
    void clear();
    /// The x range shown (nT when x carries a field); y follows the data.
    void setXRange(double x0, double x1);
    /// The range shown, in what the axis shows (the display unit on a field axis).
    double xMin() const;
    double xMax() const;
    double yMin() const;
    double yMax() const;
    /// The tick values drawn, read back from the chart's axes (in what the axis shows).
    std::vector<double> xTicks() const;
    std::vector<double> yTicks() const;
    /// Pixel columns available for data: what to decimate to.
    int columns() const;
    int pointCount(int series) const;
    /// A point on some series.
    bool hasPoints() const;
    /// The plot area's background: the palette's base colour, light or dark.
    QColor backgroundColor() const;

    // --- what the axes say ---
    void setTitle(const QString& title);
    QString title() const;
    void setXLabel(const QString& label);
    /// The y axis's title, as it is (not a field in the display unit).
    void setYLabel(const QString& label);
    /// The axis titles as drawn.
    QString xTitle() const;
    QString yTitle() const;
    /// The axis carries a magnetic field: its points are in nT, shown in the display unit, and
    /// its title is "quantity (unit)" (only the unit when quantity is empty).
    void setUnitAxis(Qt::Orientation axis, const QString& quantity);
    void setDisplayUnit(DisplayUnit unit);
    DisplayUnit displayUnit() const;
    void setLegendVisible(bool visible);

    // --- the empty state ---
    /// What the plot says while no series has a point (e.g. what to do to get some); none for
    /// empty axes.
    void setEmptyText(const QString& text);
    QString emptyText() const;
    /// The empty text is on show (no points, and a text to say).
    bool emptyTextShown() const;

protected:
    void changeEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void applyPalette();
    /// The y range from the data, the ticks of both axes, the empty state.
    void updateAxes();
    void updateTicks();
    void updateEmpty();
    void updateTitles();
    /// A series' points as given, in what the axes show.
    void showSeries(std::size_t series);
    /// What one nT is on an axis.
    double scale(Qt::Orientation axis) const;

    struct Impl;
    std::unique_ptr<Impl> m;
};

} // namespace magbench
