#include "CertificateCanvas.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QTextLayout>

namespace magbench::certificate {

const Colours& colours()
{
    static const Colours c;
    return c;
}

Canvas::Canvas(QPainter& painter, double dpi, QStringList* text, QStringList* misfits)
    : m_painter(painter), m_dpi(dpi), m_text(text), m_misfits(misfits)
{
}

void Canvas::misfit(const QString& what, const QString& text)
{
    if (m_misfits)
        m_misfits->append(QStringLiteral("%1: \"%2\"").arg(what, text)); // notr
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

QFont sized(const QStringList& families, QFont::StyleHint hint, double points, double dpi)
{
    QFont f;
    f.setFamilies(families);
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
    // DejaVu Sans has every sign the certificate prints (± σ ″ ≥ ≤ Δ …) but no Chinese: that
    // comes from Noto Sans CJK SC (fonts-noto-cjk), in its Simplified Chinese forms. Latin
    // letters and figures stay DejaVu's in every language (Noto's Latin would set a Chinese
    // certificate's figures apart from the English one's, and its digit alternates would not
    // read back from the PDF).
    QFont f = sized({QString::fromLatin1(kSansFamily), QString::fromLatin1(kChineseFamily)},
                    QFont::SansSerif, points, m_dpi);
    f.setBold(bold);
    f.setItalic(italic);
    return f;
}

QFont Canvas::mono(double points) const
{
    return sized({QString::fromLatin1(kMonoFamily), QString::fromLatin1(kChineseMonoFamily)},
                 QFont::Monospace, points, m_dpi);
}

double Canvas::lineHeight(const QFont& font) const
{
    return QFontMetricsF(font, m_painter.device()).height();
}

double Canvas::textWidth(const QFont& font, const QString& text) const
{
    return QFontMetricsF(font, m_painter.device()).horizontalAdvance(text);
}

QString Canvas::elided(const QFont& font, const QString& text, double width)
{
    const QString shown =
        QFontMetricsF(font, m_painter.device()).elidedText(text, Qt::ElideMiddle, width);
    if (shown != text)
        misfit(QStringLiteral("shortened"), text);
    return shown;
}

namespace {

/// Chinese (and the like), which DejaVu lacks: drawn from the fallback font.
bool needsFallback(const QString& text)
{
    for (const QChar ch : text) {
        const char16_t u = ch.unicode();
        if ((u >= 0x2E80 && u <= 0x9FFF) || (u >= 0xF900 && u <= 0xFAFF) ||
            (u >= 0xFE30 && u <= 0xFE4F) || (u >= 0xFF00 && u <= 0xFFEF) || ch.isSurrogate())
            return true;
    }
    return false;
}

} // namespace

QSizeF Canvas::layOut(QTextLayout& layout, const QFont& font, double width, int flags) const
{
    QTextOption option(static_cast<Qt::Alignment>(flags & Qt::AlignHorizontal_Mask));
    option.setWrapMode((flags & Qt::TextWordWrap) ? QTextOption::WordWrap : QTextOption::NoWrap);
    layout.setTextOption(option);
    layout.setCacheEnabled(true);
    // Lines a DejaVu line apart, on DejaVu's baseline (Chinese glyphs fit in its line): a line
    // with Chinese stands as high as one without, and lines up with it.
    const QFontMetricsF fm(font, m_painter.device());
    double widest = 0.0;
    int n = 0;
    layout.beginLayout();
    for (QTextLine line = layout.createLine(); line.isValid(); line = layout.createLine(), ++n) {
        line.setLineWidth(width);
        line.setPosition(QPointF(0.0, n * fm.height() + fm.ascent() - line.ascent()));
        widest = std::max(widest, line.naturalTextWidth());
    }
    layout.endLayout();
    return {widest, n * fm.height()};
}

double Canvas::wrappedHeight(const QFont& font, const QString& text, double width) const
{
    if (needsFallback(text)) {
        QTextLayout layout(text, font, m_painter.device());
        return layOut(layout, font, width, Qt::TextWordWrap).height();
    }
    return QFontMetricsF(font, m_painter.device())
        .boundingRect(QRectF(0, 0, width, 1e6), Qt::TextWordWrap, text)
        .height();
}

void Canvas::text(const QRectF& rect, int flags, const QString& text, const QFont& font,
                  const QColor& colour)
{
    m_painter.setFont(font);
    m_painter.setPen(colour);
    // Where the text lies: larger than the rectangle, it spills out of its box or column
    // (nothing is clipped).
    QRectF need;
    if (needsFallback(text)) {
        // Laid out here, so that its baseline is that of text without Chinese (Qt would set a
        // line with Chinese taller, its baseline lower, by the Chinese font's larger ascent).
        QTextLayout layout(text, font, m_painter.device());
        const QSizeF size = layOut(layout, font, rect.width(), flags);
        double top = rect.top();
        if (flags & Qt::AlignBottom)
            top = rect.bottom() - size.height();
        else if (flags & Qt::AlignVCenter)
            top = rect.top() + (rect.height() - size.height()) / 2;
        layout.draw(&m_painter, QPointF(rect.left(), top));
        double left = rect.left();
        if (flags & Qt::AlignRight)
            left = rect.right() - size.width();
        else if (flags & Qt::AlignHCenter)
            left = rect.left() + (rect.width() - size.width()) / 2;
        need = QRectF(left, top, size.width(), size.height());
    } else {
        m_painter.drawText(rect, flags, text);
        if (m_misfits)
            need = QFontMetricsF(font, m_painter.device()).boundingRect(rect, flags, text);
    }
    if (m_text)
        m_text->append(text);
    if (!m_misfits || text.isEmpty())
        return;
    const double slack = mm(0.05);
    if (need.width() > rect.width() + slack || need.height() > rect.height() + slack)
        misfit(QStringLiteral("%1 × %2 mm in a box of %3 × %4 mm") // notr
                   .arg(need.width() * 25.4 / m_dpi, 0, 'f', 1)
                   .arg(need.height() * 25.4 / m_dpi, 0, 'f', 1)
                   .arg(rect.width() * 25.4 / m_dpi, 0, 'f', 1)
                   .arg(rect.height() * 25.4 / m_dpi, 0, 'f', 1),
               text);
    // Over another text: their boxes (as wide as the text, a line high) cross by more than a
    // hair. Rotated texts (the y axis labels) are compared where they lie on the page.
    const QRectF onPage = m_painter.worldTransform().mapRect(need);
    for (const auto& [other, otherText] : m_drawn) {
        const QRectF both = onPage.intersected(other);
        if (both.width() > mm(0.2) && both.height() > mm(0.2))
            misfit(QStringLiteral("over \"%1\"").arg(otherText), text); // notr
    }
    m_drawn.emplace_back(onPage, text);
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
