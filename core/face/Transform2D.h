#pragma once
// Least-squares 2D transforms between point sets, as 2x3 matrices [A | t] mapping p → A p + t.
// Used by both aligners to map detected points (landmarks or markers) onto their canonical positions.
#include <opencv2/core.hpp>

#include <vector>

namespace coart {

/// The similarity (rotation, uniform scale, translation; no reflection) minimising Σ |S src_i − dst_i|²
/// — Umeyama's closed form (IEEE PAMI 1991), which in 2D reduces to one complex division. Needs ≥ 2
/// distinct points; throws coart::Error otherwise or when the sizes differ.
cv::Matx23d fitSimilarity(const std::vector<cv::Point2d>& src, const std::vector<cv::Point2d>& dst);

/// The affine transform minimising Σ |A src_i − dst_i|² (normal equations). Needs ≥ 3 non-collinear points.
cv::Matx23d fitAffine(const std::vector<cv::Point2d>& src, const std::vector<cv::Point2d>& dst);

/// Root-mean-square of |T src_i − dst_i|.
double rmsResidual(const cv::Matx23d& t, const std::vector<cv::Point2d>& src, const std::vector<cv::Point2d>& dst);

cv::Point2d apply(const cv::Matx23d& t, cv::Point2d p);
/// The inverse of an invertible 2x3 transform (throws coart::Error when it is singular).
cv::Matx23d invert(const cv::Matx23d& t);
/// Rotation angle (radians) and mean scale of the linear part.
double rotationOf(const cv::Matx23d& t);
double scaleOf(const cv::Matx23d& t);

} // namespace coart
