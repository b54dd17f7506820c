#pragma once
// The true canonical → image transform of the synthetic actor: where a point of the canonical face frame
// (core/model/CanonicalFace.h, pixel coordinates of the default 160x200 frame) lands in the rendered image.
// It is affine — a similarity (translation, roll, scale) times a yaw/pitch foreshortening — so four markers
// (canonical::kMarkers) determine it exactly and a marker aligner can recover it.
#include "core/model/HeadPose.h"

#include <opencv2/core.hpp>

namespace coart {

/// Share of the image height the canonical frame's height covers at scale 1 (forehead top to chin).
inline constexpr double kSynthFaceHeightShare = 0.85;

/// 2x3 affine mapping canonical pixel coordinates (frame `canonical`, default 160x200) to image pixels for an
/// image of `image` size. Requires positive sizes and pose.scale > 0 (throws coart::Error otherwise).
cv::Matx23d canonicalToImage(const HeadPose& pose, cv::Size image, cv::Size canonical = {160, 200});

/// Applies a 2x3 affine to a point.
inline cv::Point2d applyAffine(const cv::Matx23d& a, cv::Point2d p)
{
    return {a(0, 0) * p.x + a(0, 1) * p.y + a(0, 2), a(1, 0) * p.x + a(1, 1) * p.y + a(1, 2)};
}

/// Where the four head-frame markers (canonical::kMarkers, in their order) appear in the image.
void markerPositions(const HeadPose& pose, cv::Size image, cv::Point2d out[4]);

} // namespace coart
