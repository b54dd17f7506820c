#pragma once
// Between OpenCV images (the engine's) and Qt images (the widgets'), copying the pixels so neither outlives the
// other's buffer. BGRA in memory is what QImage::Format_ARGB32 is on a little-endian machine.
#include <QImage>

#include <opencv2/core.hpp>

namespace coart::ui {

/// An 8-bit grey, BGR or BGRA image as a QImage (a null image for anything else).
QImage toQImage(const cv::Mat& image);

/// A QImage as 8-bit BGRA (straight alpha).
cv::Mat toBgraMat(const QImage& image);

} // namespace coart::ui
