#pragma once

#include <QColor>
#include <QFont>
#include <QRectF>
#include <QString>
#include <QStringList>

#include <utility>
#include <vector>

class QPainter;
class QTextLayout;

/// What the certificate's pages share: units, fonts, colours, and a record of the text drawn.
namespace magbench::certificate {

constexpr double kPageWidthMm = 210.0;
constexpr double kPageHeightMm = 297.0;
constexpr double kMarginMm = 18.0;

/// The certificate's fonts: DejaVu for letters, figures and signs, Noto Sans CJK SC
/// (fonts-noto-cjk) behind it for Chinese.
inline constexpr char kSansFamily[] = "DejaVu Sans";                  // notr
inline constexpr char kMonoFamily[] = "DejaVu Sans Mono";             // notr
inline constexpr char kChineseFamily[] = "Noto Sans CJK SC";          // notr
inline constexpr char kChineseMonoFamily[] = "Noto Sans Mono CJK SC"; // notr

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
    /// text: receives every string drawn. misfits: receives a line for every text that does not
    /// fit where it is drawn (wider or taller than its box, shortened by elided(), or over
    /// another text); nullptr: not checked.
    Canvas(QPainter& painter, double dpi, QStringList* text, QStringList* misfits = nullptr);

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
    /// The text shortened with "…" to width, when it is wider (recorded as a misfit).
    QString elided(const QFont& font, const QString& text, double width);
    /// The height of text wrapped at word boundaries to width.
    double wrappedHeight(const QFont& font, const QString& text, double width) const;

    /// Draws text in a rectangle (Qt alignment flags) and records it; a text larger than the
    /// rectangle, or drawn over an earlier one, is recorded as a misfit.
    void text(const QRectF& rect, int flags, const QString& text, const QFont& font,
              const QColor& colour);
    void text(const QRectF& rect, int flags, const QString& text, const QFont& font);
    /// A horizontal line at y from x0 to x1, widthMm thick.
    void rule(double y, double x0, double x1, const QColor& colour, double widthMm = 0.25);

private:
    /// Lays text out in lines of width (flags: alignment, Qt::TextWordWrap) a line of the
    /// font's apart on its baseline; returns the size of its text.
    QSizeF layOut(QTextLayout& layout, const QFont& font, double width, int flags) const;
    void misfit(const QString& what, const QString& text);

    QPainter& m_painter;
    double m_dpi;
    QStringList* m_text;
    QStringList* m_misfits;
    /// Where each text drawn so far lies on the page (device pixels), for the overlap check.
    std::vector<std::pair<QRectF, QString>> m_drawn;
};

} // namespace magbench::certificate
