#include "core/face/OneEuroFilter.h"

#include "core/face/Transform2D.h"
#include "core/model/CanonicalFace.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace coart {
namespace {

// Exponential smoothing factor for cut-off `cutoff` Hz at time step `dt` s (CHI 2012, eq. 4).
double alpha(double cutoff, double dt)
{
    const double tau = 1.0 / (2 * std::numbers::pi * cutoff);
    return 1.0 / (1.0 + tau / dt);
}

} // namespace

double OneEuroFilter::filter(double x, double dt)
{
    if (!initialised_ || !(dt > 0)) {
        initialised_ = true;
        x_ = x;
        dx_ = 0;
        return x;
    }
    const double dx = (x - x_) / dt;
    dx_ += alpha(p_.derivativeCutoff, dt) * (dx - dx_);
    const double cutoff = p_.minCutoff + p_.beta * std::abs(dx_);
    x_ += alpha(cutoff, dt) * (x - x_);
    return x_;
}

TransformFilter::TransformFilter(OneEuroParameters p, bool affine, cv::Size canonicalSize)
    : affine_(affine),
      anchors_{canonical::toPixels(canonical::kEyeLeft, canonicalSize),
               canonical::toPixels(canonical::kEyeRight, canonicalSize),
               canonical::toPixels(canonical::kMouthCentre, canonicalSize)}
{
    filters_.fill(OneEuroFilter(p));
}

cv::Matx23d TransformFilter::filter(const cv::Matx23d& imageToCanonical, double dt)
{
    const cv::Matx23d toImage = invert(imageToCanonical);
    const std::size_t n = affine_ ? 3 : 2;
    std::vector<cv::Point2d> image(n), canon(anchors_.begin(), anchors_.begin() + static_cast<long>(n));
    for (std::size_t i = 0; i < n; ++i) {
        const cv::Point2d p = apply(toImage, anchors_[i]);
        image[i] = {filters_[2 * i].filter(p.x, dt), filters_[2 * i + 1].filter(p.y, dt)};
    }
    return affine_ ? fitAffine(image, canon) : fitSimilarity(image, canon);
}

void TransformFilter::reset()
{
    for (auto& f : filters_)
        f.reset();
}

} // namespace coart
