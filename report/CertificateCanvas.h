#pragma once

#include <QColor>
#include <QFont>
#include <QRectF>
#include <QString>
#include <QStringList>

class QPainter;

/// What the certificate's pages share: units, fonts, colours, and a record of the text drawn.
namespace magbench::certificate {

constexpr double kPageWidthMm = 210.0;
constexpr double kPageHeightMm = 297.0;
constexpr double kMarginMm = 18.0;

/// The print colours of the certificate.
struct Colours
{
    QColor ink{25, 27, 33};
    QColor muted{95, 100, 112};
    QColor rule{185, 189, 198};
    QColor band{240, 242, 246};
    QColor pass{0, 122, 61};
    QColor passTint{226, 243, 232};
    QColor fail{186, 28, 36};
    QColor failTint{250, 228, 228};
    QColor raw{214, 110, 26};
    QColor corrected{28, 92, 184};
    QColor reference{40, 40, 40};
};
const Colours& colours();

/// One page being drawn: millimetres to device pixels, fonts sized in points for the device,
/// and every string drawn kept in order.
class Canvas
{
public:
    Canvas(QPainter& painter, double dpi, QStringList* text);

    QPainter& painter() const { return m_painter; }
    double dpi() const { return m_dpi; }
    /// Millimetres in device pixels.
    double mm(double v) const { return v * m_dpi / 25.4; }
    /// A rectangle given in millimetres from the page's top-left corner.
    QRectF rectMm(double x, double y, double w, double h) const;
    /// The area inside the margins, in pixels.
    QRectF content() const;

    QFont font(double points, bool bold = false, bool italic = false) const;
    /// The monospaced font, for figures that line up in columns.
    QFont mono(double points) const;
    double lineHeight(const QFont& font) const;
    double textWidth(const QFont& font, const QString& text) const;
    QString elided(const QFont& font, const QString& text, double width) const;
    /// The height of text wrapped at word boundaries to width.
    double wrappedHeight(const QFont& font, const QString& text, double width) const;

    /// Draws text in a rectangle (Qt alignment flags) and records it.
    void text(const QRectF& rect, int flags, const QString& text, const QFont& font,
              const QColor& colour);
    void text(const QRectF& rect, int flags, const QString& text, const QFont& font);
    /// A horizontal line at y from x0 to x1, widthMm thick.
    void rule(double y, double x0, double x1, const QColor& colour, double widthMm = 0.25);

private:
    QPainter& m_painter;
    double m_dpi;
    QStringList* m_text;
};

} // namespace magbench::certificate
