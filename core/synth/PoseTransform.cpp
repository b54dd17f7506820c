#include "core/synth/PoseTransform.h"

#include "core/Error.h"
#include "core/model/CanonicalFace.h"

#include <cmath>
#include <numbers>

namespace coart {

cv::Matx23d canonicalToImage(const HeadPose& pose, cv::Size image, cv::Size canonical)
{
    if (image.width <= 0 || image.height <= 0 || canonical.width <= 0 || canonical.height <= 0)
        throw Error("pose transform: image and canonical sizes must be positive");
    if (!(pose.scale > 0))
        throw Error("pose transform: scale must be positive");
    const double rad = std::numbers::pi / 180.0;
    // Isotropic scale so that the canonical height covers kSynthFaceHeightShare of the image at scale 1; the
    // canonical frame's own aspect is kept.
    const double s = pose.scale * kSynthFaceHeightShare * image.height / canonical.height;
    const double sx = s * std::cos(pose.yaw * rad), sy = s * std::cos(pose.pitch * rad);
    const double c = std::cos(pose.roll * rad), n = std::sin(pose.roll * rad);
    // image = centre + R(roll) * diag(sx, sy) * (p - canonical centre)
    const cv::Matx22d l(c * sx, -n * sy, n * sx, c * sy);
    const cv::Point2d from(canonical.width / 2.0, canonical.height / 2.0);
    const cv::Point2d to(image.width / 2.0 + pose.dx, image.height / 2.0 + pose.dy);
    const cv::Point2d t = to - cv::Point2d(l(0, 0) * from.x + l(0, 1) * from.y, l(1, 0) * from.x + l(1, 1) * from.y);
    return {l(0, 0), l(0, 1), t.x, l(1, 0), l(1, 1), t.y};
}

void markerPositions(const HeadPose& pose, cv::Size image, cv::Point2d out[4])
{
    const cv::Size canonical(canonical::kWidth, canonical::kHeight);
    const cv::Matx23d a = canonicalToImage(pose, image, canonical);
    for (int i = 0; i < 4; ++i)
        out[i] = applyAffine(a, canonical::toPixels(canonical::kMarkers[i], canonical));
}

} // namespace coart
