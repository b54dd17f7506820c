#pragma once
// MouthOpening — how far the lips are apart, measured on the 68 landmarks (iBUG 300-W scheme, FaceLandmarker.h):
// the mean gap between the inner lips (points 61–63 above, 67–65 below) over the distance between the eyes'
// centres, so it does not depend on the face's size in the image. What a user can compare the lips-apart and
// jaw-drop curves with on any clip (issue 28: "lips follow the lips"); OpenFace's AU25 follows the same gap.
#include <opencv2/core.hpp>

#include <vector>

namespace coart {

/// The inner-lip gap of 68 landmarks over their eye distance (0 with the lips together, ≈0.3–0.6 wide open);
/// NaN unless `points` holds 68 points with distinct eye centres.
double innerLipOpening(const std::vector<cv::Point2f>& points);

} // namespace coart
