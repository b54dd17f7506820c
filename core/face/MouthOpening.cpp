#include "core/face/MouthOpening.h"

#include <cmath>
#include <limits>

namespace coart {

double innerLipOpening(const std::vector<cv::Point2f>& p)
{
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    if (p.size() != 68)
        return kNaN;
    cv::Point2d left(0, 0), right(0, 0);
    for (int i = 36; i < 42; ++i) {
        left += cv::Point2d(p[static_cast<std::size_t>(i)]) / 6.0;
        right += cv::Point2d(p[static_cast<std::size_t>(i + 6)]) / 6.0;
    }
    const double eyes = std::hypot(right.x - left.x, right.y - left.y);
    if (!(eyes > 0))
        return kNaN;
    double gap = 0;
    for (int i = 0; i < 3; ++i) // 61↔67, 62↔66, 63↔65: the inner lips' left, middle and right pairs
        gap += cv::norm(p[static_cast<std::size_t>(61 + i)] - p[static_cast<std::size_t>(67 - i)]) / 3.0;
    return gap / eyes;
}

} // namespace coart
