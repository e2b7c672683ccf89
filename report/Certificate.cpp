#include "Certificate.h"

#include "CertificateCanvas.h"
#include "CertificatePages.h"

#include "io/AtomicFile.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QHash>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QRawFont>

#include <cmath>

namespace magbench {

using certificate::Canvas;

namespace {

constexpr int kPdfDpi = 300;

QImage blankPage(int dpi)
{
    const int w = static_cast<int>(std::lround(certificate::kPageWidthMm / 25.4 * dpi));
    const int h = static_cast<int>(std::lround(certificate::kPageHeightMm / 25.4 * dpi));
    QImage image(w, h, QImage::Format_RGB32);
    image.fill(Qt::white);
    const int dotsPerMeter = static_cast<int>(std::lround(dpi / 0.0254));
    image.setDotsPerMeterX(dotsPerMeter);
    image.setDotsPerMeterY(dotsPerMeter);
    return image;
}

std::vector<QImage> render(const CertificateInput& input, int dpi, std::vector<QStringList>* text,
                           QStringList* misfits = nullptr)
{
    std::vector<QImage> pages;
    for (int page = 0; page < kCertificatePages; ++page) {
        QImage image = blankPage(dpi);
        QPainter painter(&image);
        painter.setRenderHint(QPainter::TextAntialiasing, true);
        QStringList pageMisfits;
        Canvas canvas(painter, dpi, text ? &(*text)[static_cast<std::size_t>(page)] : nullptr,
                      misfits ? &pageMisfits : nullptr);
        certificate::drawPage(canvas, input, page);
        for (const QString& m : pageMisfits)
            misfits->append(QStringLiteral("page %1: %2").arg(page + 1).arg(m)); // notr
        painter.end();
        pages.push_back(std::move(image));
    }
    return pages;
}

} // namespace

std::vector<QImage> renderCertificatePages(const CertificateInput& input, int dpi)
{
    return render(input, std::clamp(dpi, 24, 1200), nullptr);
}

std::vector<QStringList> certificateText(const CertificateInput& input)
{
    std::vector<QStringList> text(kCertificatePages);
    render(input, 36, &text);
    return text;
}

CertificatePlotRegions certificatePlotRegions(int dpi)
{
    const certificate::PlotLayoutMm l = certificate::plotLayoutMm();
    const double s = dpi / 25.4;
    auto scaled = [s](const QRectF& r) {
        return QRectF(r.x() * s, r.y() * s, r.width() * s, r.height() * s);
    };
    return {scaled(l.field), scaled(l.shake), scaled(l.coverage)};
}

namespace {

bool isRadical(char32_t u)
{
    // CJK Radicals Supplement and Kangxi Radicals.
    return u >= 0x2E80 && u <= 0x2FDF;
}

/// For each radical the CJK font draws with the glyph of an ideograph, that ideograph
/// (⻔ U+2EDD → 门 U+95E8, ⽅ U+2F45 → 方 U+65B9 …); else its compatibility decomposition.
const QHash<char32_t, char32_t>& ideographOfRadical()
{
    static const QHash<char32_t, char32_t> map = [] {
        QHash<char32_t, char32_t> m;
        const QRawFont font =
            QRawFont::fromFont(QFont(QString::fromLatin1(certificate::kChineseFamily)));
        if (font.isValid()) {
            QString ideographs;
            for (char32_t u = 0x4E00; u <= 0x9FFF; ++u)
                ideographs += QChar(static_cast<char16_t>(u));
            const QList<quint32> glyphs = font.glyphIndexesForString(ideographs);
            QHash<quint32, char32_t> byGlyph;
            for (qsizetype i = 0; i < glyphs.size() && i < ideographs.size(); ++i) {
                if (glyphs[i] != 0 && !byGlyph.contains(glyphs[i]))
                    byGlyph.insert(glyphs[i], ideographs[i].unicode());
            }
            for (char32_t r = 0x2E80; r <= 0x2FDF; ++r) {
                const QList<quint32> g =
                    font.glyphIndexesForString(QString(QChar(static_cast<char16_t>(r))));
                if (!g.isEmpty() && g[0] != 0 && byGlyph.contains(g[0]))
                    m.insert(r, byGlyph.value(g[0]));
            }
        }
        for (char32_t r = 0x2E80; r <= 0x2FDF; ++r) {
            const QString d =
                QString(QChar(static_cast<char16_t>(r))).normalized(QString::NormalizationForm_KC);
            if (!m.contains(r) && d.size() == 1 && !isRadical(d[0].unicode()))
                m.insert(r, d[0].unicode());
        }
        return m;
    }();
    return map;
}

/// Qt's PDF maps each glyph back to text (ToUnicode) by the lowest code point the font gives
/// that glyph. Noto Sans CJK draws 门 and the radical ⻔, 方 and ⽅ … with one glyph, so the
/// certificate's Chinese would read back as radicals: "质量⻔限" when searched, copied or
/// extracted. Qt writes these maps uncompressed; each radical in them is replaced in place by
/// its ideograph (four hex digits by four: no offset of the file moves).
void unifyRadicals(QByteArray& pdf)
{
    const QHash<char32_t, char32_t>& map = ideographOfRadical();
    auto hex4 = [&](qsizetype at, char32_t* value) {
        if (at < 0 || at + 6 > pdf.size() || pdf[at] != '<' || pdf[at + 5] != '>')
            return false;
        bool ok = false;
        *value = pdf.mid(at + 1, 4).toUInt(&ok, 16);
        return ok;
    };
    auto patch = [&](qsizetype at) {
        char32_t u = 0;
        if (hex4(at, &u) && isRadical(u) && map.contains(u))
            pdf.replace(at + 1, 4,
                        QByteArray::number(map.value(u), 16).toUpper().rightJustified(4, '0'));
    };
    qsizetype from = 0;
    while ((from = pdf.indexOf("beginbfrange", from)) >= 0) {
        const qsizetype end = pdf.indexOf("endbfrange", from);
        if (end < 0)
            break;
        // Lines of "<first> <last> [<u> <u> …]" or "<first> <last> <u>".
        qsizetype line = pdf.indexOf('\n', from) + 1;
        while (line > 0 && line < end) {
            const qsizetype next = pdf.indexOf('\n', line);
            const qsizetype stop = next < 0 || next > end ? end : next;
            const qsizetype open = pdf.indexOf('[', line);
            if (open >= 0 && open < stop) {
                for (qsizetype at = pdf.indexOf('<', open); at >= 0 && at < stop;
                     at = pdf.indexOf('<', at + 1))
                    patch(at);
            } else if (pdf.mid(line + 1, 4) == pdf.mid(line + 8, 4)) {
                patch(line + 14); // one code: "<cccc> <cccc> <uuuu>"
            }
            line = stop + 1;
        }
        from = end;
    }
}

/// The PDF in memory, or an empty array with a message. misfits: see certificateMisfits().
QByteArray pdfDocument(const CertificateInput& input, const QString& path, QString* error,
                       QStringList* misfits)
{
    auto failWith = [error](const QString& message) {
        if (error)
            *error = message;
        return QByteArray();
    };
    // The whole document in memory first, then one atomic write: an interrupted run leaves the
    // old file or none, never half a PDF.
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&buffer);
        writer.setResolution(kPdfDpi);
        writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                         QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter));
        const QString sensor = input.profile.sensorId.isEmpty()
                                   ? QCoreApplication::translate("certificate", "unnamed")
                                   : input.profile.sensorId;
        writer.setTitle(
            QCoreApplication::translate("certificate", "Calibration certificate — %1").arg(sensor));
        writer.setCreator(QStringLiteral("magbench " MAGBENCH_VERSION));
        QPainter painter;
        if (!painter.begin(&writer))
            return failWith(
                QCoreApplication::translate("certificate", "%1: the PDF could not be started")
                    .arg(path));
        for (int page = 0; page < kCertificatePages; ++page) {
            if (page > 0 && !writer.newPage())
                return failWith(QCoreApplication::translate(
                                    "certificate", "%1: a new PDF page could not be started")
                                    .arg(path));
            QStringList pageMisfits;
            Canvas canvas(painter, kPdfDpi, nullptr, misfits ? &pageMisfits : nullptr);
            certificate::drawPage(canvas, input, page);
            for (const QString& m : pageMisfits)
                misfits->append(QStringLiteral("page %1: %2").arg(page + 1).arg(m)); // notr
        }
        painter.end();
    }
    buffer.close();
    if (!buffer.data().startsWith("%PDF"))
        return failWith(
            QCoreApplication::translate("certificate", "%1: the PDF came out empty").arg(path));
    QByteArray pdf = buffer.data();
    unifyRadicals(pdf);
    return pdf;
}

} // namespace

bool writeCertificatePdf(const CertificateInput& input, const QString& path, QString* error)
{
    const QByteArray pdf = pdfDocument(input, path, error, nullptr);
    return !pdf.isEmpty() && writeFileAtomically(path, pdf, error);
}

QStringList certificateMisfits(const CertificateInput& input, int dpi)
{
    QStringList misfits;
    if (dpi <= 0)
        pdfDocument(input, QString(), nullptr, &misfits);
    else
        render(input, std::clamp(dpi, 24, 1200), nullptr, &misfits);
    return misfits;
}

} // namespace magbench
