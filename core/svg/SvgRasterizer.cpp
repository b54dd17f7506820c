#include "core/svg/SvgRasterizer.h"

#include <QByteArray>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>

namespace coart::ui {

cv::Size svgDeclaredSize(const std::string& svg)
{
    QSvgRenderer renderer(QByteArray(svg.data(), static_cast<qsizetype>(svg.size())));
    if (!renderer.isValid())
        return {};
    const QSize s = renderer.defaultSize();
    return s.isEmpty() ? cv::Size() : cv::Size(s.width(), s.height());
}

cv::Mat rasterizeSvg(const std::string& svg, cv::Size size)
{
    if (size.width <= 0 || size.height <= 0)
        return {};
    QSvgRenderer renderer(QByteArray(svg.data(), static_cast<qsizetype>(svg.size())));
    if (!renderer.isValid())
        return {};
    QImage image(size.width, size.height, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        renderer.render(&painter, QRectF(0, 0, size.width, size.height));
    }
    // ARGB32 is 0xAARRGGBB per pixel: B, G, R, A in memory on little-endian machines, which is OpenCV's BGRA.
    const QImage straight = image.convertToFormat(QImage::Format_ARGB32);
    cv::Mat out(size.height, size.width, CV_8UC4);
    for (int y = 0; y < size.height; ++y) {
        const auto* src = reinterpret_cast<const QRgb*>(straight.constScanLine(y));
        auto* dst = out.ptr<cv::Vec4b>(y);
        for (int x = 0; x < size.width; ++x)
            dst[x] = cv::Vec4b(static_cast<uchar>(qBlue(src[x])), static_cast<uchar>(qGreen(src[x])),
                               static_cast<uchar>(qRed(src[x])), static_cast<uchar>(qAlpha(src[x])));
    }
    return out;
}

SvgRasteriser svgRasterizer() { return &rasterizeSvg; }

} // namespace coart::ui
