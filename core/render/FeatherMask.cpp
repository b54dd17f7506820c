#include "core/render/FeatherMask.h"

#include "core/Error.h"

#include <opencv2/imgproc.hpp>

namespace coart {

cv::Mat1f featherMask(const cv::Mat1b& mask, int feather)
{
    if (feather < 0)
        throw Error("feather mask: feather of " + std::to_string(feather) + " pixels is negative");
    if (mask.empty())
        throw Error("feather mask: the mask is empty");
    cv::Mat1f alpha;
    if (feather == 0) {
        mask.convertTo(alpha, CV_32F);
        cv::threshold(alpha, alpha, 0.0, 1.0, cv::THRESH_BINARY);
        return alpha;
    }
    // One pixel of "outside" around the element, so the element's edge is a boundary too.
    cv::Mat1b padded;
    cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::Mat1f distance;
    cv::distanceTransform(padded, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    alpha = distance(cv::Rect(1, 1, mask.cols, mask.rows)) * (1.0 / feather);
    cv::min(alpha, 1.0, alpha);
    return alpha;
}

} // namespace coart
