#pragma once
// AlphaResize — scaling art with an alpha channel. Resampling BGRA as four independent channels mixes the colour
// of transparent pixels (usually white or black, never seen) into the visible edge: a halo. Scaling the
// premultiplied colour (colour × alpha) and dividing by the scaled alpha afterwards weighs each source pixel by
// how much of it shows, so a transparent edge stays clean. Every place that scales a character's art uses this.
#include <opencv2/core.hpp>

namespace coart {

/// `image` scaled to `size`: INTER_AREA when shrinking in either direction, INTER_CUBIC when enlarging (the
/// sharper of OpenCV's filters for drawn lines). An 8-bit BGRA image is resampled premultiplied; any other
/// image (gray, BGR, a mask) is resampled as it is. Returns a copy when the size is already right.
cv::Mat resizeArt(const cv::Mat& image, cv::Size size);

} // namespace coart
