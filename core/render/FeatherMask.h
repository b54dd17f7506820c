#pragma once
// The alpha mask of a reconstruction element (paper §6): "the same size as the reconstruction elements … a
// value of 1.0 everywhere with a 10 pixel gradient to 0 approaching the boundary".
#include <opencv2/core.hpp>

namespace coart {

/// `mask`: 8-bit, non-zero inside. Returns a CV_32F mask of the same size with alpha = min(1, d / feather),
/// where d is the Euclidean distance (cv::distanceTransform, precise) from the pixel to the nearest pixel
/// outside the mask; the element's own edge counts as outside, so a mask that fills its element still fades
/// to 0 at the element's border. A pixel next to the boundary has d = 1, so it gets 1/feather; pixels outside
/// get 0. `feather` 0 gives a hard mask (1 inside). Throws coart::Error for a negative feather or empty mask.
cv::Mat1f featherMask(const cv::Mat1b& mask, int feather);

} // namespace coart
