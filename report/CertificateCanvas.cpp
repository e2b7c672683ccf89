#include "CertificateCanvas.h"

#include <QFontMetricsF>
#include <QPainter>

namespace magbench::certificate {

const Colours& colours()
{
    static const Colours c;
    return c;
}

Canvas::Canvas(QPainter& painter, double dpi, QStringList* text)
    : m_painter(painter), m_dpi(dpi), m_text(text)
{
}

QRectF Canvas::rectMm(double x, double y, double w, double h) const
{
    return {mm(x), mm(y), mm(w), mm(h)};
}

QRectF Canvas::content() const
{
    return rectMm(kMarginMm, kMarginMm, kPageWidthMm - 2 * kMarginMm,
                  kPageHeightMm - 2 * kMarginMm);
}

namespace {

QFont sized(const QString& family, QFont::StyleHint hint, double points, double dpi)
{
    QFont f(family);
    f.setStyleHint(hint);
    // Sized in pixels of this device, so that a page looks the same at every resolution and on
    // every device, whatever the device reports as its logical resolution.
    f.setPixelSize(qMax(1, qRound(points / 72.0 * dpi)));
    // Any letter spacing turns Qt's ligatures off, so that the PDF's text reads back as typed
    // ("certificate", not "certi\ufb01cate") when searched or copied.
    f.setLetterSpacing(QFont::AbsoluteSpacing, 0.05);
    return f;
}

} // namespace

QFont Canvas::font(double points, bool bold, bool italic) const
{
    // DejaVu Sans has every sign the certificate prints (± σ ″ ≥ ≤ Δ …).
    QFont f = sized(QStringLiteral("DejaVu Sans"), QFont::SansSerif, points, m_dpi);
    f.setBold(bold);
    f.setItalic(italic);
    return f;
}

QFont Canvas::mono(double points) const
{
    return sized(QStringLiteral("DejaVu Sans Mono"), QFont::Monospace, points, m_dpi);
}

double Canvas::lineHeight(const QFont& font) const
{
    return QFontMetricsF(font, m_painter.device()).height();
}

double Canvas::textWidth(const QFont& font, const QString& text) const
{
    return QFontMetricsF(font, m_painter.device()).horizontalAdvance(text);
}

QString Canvas::elided(const QFont& font, const QString& text, double width) const
{
    return QFontMetricsF(font, m_painter.device()).elidedText(text, Qt::ElideMiddle, width);
}

double Canvas::wrappedHeight(const QFont& font, const QString& text, double width) const
{
    return QFontMetricsF(font, m_painter.device())
        .boundingRect(QRectF(0, 0, width, 1e6), Qt::TextWordWrap, text)
        .height();
}

void Canvas::text(const QRectF& rect, int flags, const QString& text, const QFont& font,
                  const QColor& colour)
{
    m_painter.setFont(font);
    m_painter.setPen(colour);
    m_painter.drawText(rect, flags, text);
    if (m_text)
        m_text->append(text);
}

void Canvas::text(const QRectF& rect, int flags, const QString& text, const QFont& font)
{
    this->text(rect, flags, text, font, colours().ink);
}

void Canvas::rule(double y, double x0, double x1, const QColor& colour, double widthMm)
{
    m_painter.setPen(QPen(colour, mm(widthMm)));
    m_painter.drawLine(QPointF(x0, y), QPointF(x1, y));
}

} // namespace magbench::certificate
