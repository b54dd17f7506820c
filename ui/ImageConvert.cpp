#include "ui/ImageConvert.h"

#include <opencv2/imgproc.hpp>

namespace coart::ui {

QImage toQImage(const cv::Mat& image)
{
    if (image.empty() || image.depth() != CV_8U)
        return {};
    cv::Mat bgra;
    switch (image.channels()) {
    case 1: cv::cvtColor(image, bgra, cv::COLOR_GRAY2BGRA); break;
    case 3: cv::cvtColor(image, bgra, cv::COLOR_BGR2BGRA); break;
    case 4: bgra = image; break;
    default: return {};
    }
    return QImage(bgra.data, bgra.cols, bgra.rows, static_cast<qsizetype>(bgra.step), QImage::Format_ARGB32).copy();
}

cv::Mat toBgraMat(const QImage& image)
{
    const QImage argb = image.convertToFormat(QImage::Format_ARGB32);
    const cv::Mat view(argb.height(), argb.width(), CV_8UC4, const_cast<uchar*>(argb.constBits()),
                       static_cast<std::size_t>(argb.bytesPerLine()));
    return view.clone();
}

} // namespace coart::ui
