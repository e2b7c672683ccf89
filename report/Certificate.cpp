#include "Certificate.h"

#include "CertificateCanvas.h"
#include "CertificatePages.h"

#include "io/AtomicFile.h"

#include <QBuffer>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>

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

std::vector<QImage> render(const CertificateInput& input, int dpi, std::vector<QStringList>* text)
{
    std::vector<QImage> pages;
    for (int page = 0; page < kCertificatePages; ++page) {
        QImage image = blankPage(dpi);
        QPainter painter(&image);
        painter.setRenderHint(QPainter::TextAntialiasing, true);
        Canvas canvas(painter, dpi, text ? &(*text)[static_cast<std::size_t>(page)] : nullptr);
        certificate::drawPage(canvas, input, page);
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

bool writeCertificatePdf(const CertificateInput& input, const QString& path, QString* error)
{
    auto failWith = [error](const QString& message) {
        if (error)
            *error = message;
        return false;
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
        const QString sensor =
            input.profile.sensorId.isEmpty() ? QStringLiteral("unnamed") : input.profile.sensorId;
        writer.setTitle(QStringLiteral("Calibration certificate — %1").arg(sensor));
        writer.setCreator(QStringLiteral("magbench " MAGBENCH_VERSION));
        QPainter painter;
        if (!painter.begin(&writer))
            return failWith(QStringLiteral("%1: the PDF could not be started").arg(path));
        for (int page = 0; page < kCertificatePages; ++page) {
            if (page > 0 && !writer.newPage())
                return failWith(
                    QStringLiteral("%1: a new PDF page could not be started").arg(path));
            Canvas canvas(painter, kPdfDpi, nullptr);
            certificate::drawPage(canvas, input, page);
        }
        painter.end();
    }
    buffer.close();
    if (!buffer.data().startsWith("%PDF"))
        return failWith(QStringLiteral("%1: the PDF came out empty").arg(path));

    return writeFileAtomically(path, buffer.data(), error);
}

} // namespace magbench
