#pragma once
// The One Euro filter (Casiez, Roussel & Vogel, CHI 2012): a low-pass filter whose cut-off rises with the
// signal's speed, so a still face is smoothed hard (no jitter) and a moving one is followed closely (no lag).
// TransformFilter applies it to an aligner's image→canonical transform.
#include <opencv2/core.hpp>

#include <array>

namespace coart {

struct OneEuroParameters {
    // Defaults for parameters in image pixels at 30 fps: 0.5 px of still noise drops to ≈0.19 px RMS while a
    // 200 px/s move is followed within ≈2.6 px (less than half a frame of that motion).
    double minCutoff = 1.0; ///< Hz: the cut-off at rest (lower = smoother when still)
    double beta = 0.1;      ///< cut-off increase per px/s of speed (higher = less lag when moving)
    double derivativeCutoff = 1.0; ///< Hz: the cut-off used to estimate the speed
};

class OneEuroFilter {
public:
    explicit OneEuroFilter(OneEuroParameters p = {}) : p_(p) {}
    /// The filtered value of `x` observed `dt` seconds after the previous one (the first call returns x).
    double filter(double x, double dt);
    void reset() { initialised_ = false; }

private:
    OneEuroParameters p_;
    bool initialised_ = false;
    double x_ = 0, dx_ = 0;
};

/// Smooths a 2x3 image→canonical transform over time. The parameters filtered are the image positions of
/// canonical anchor points (two for a similarity, three for an affine map), so all are in image pixels and one
/// set of One Euro parameters suits them all, whatever the face's size or roll.
class TransformFilter {
public:
    TransformFilter(OneEuroParameters p, bool affine, cv::Size canonicalSize);
    cv::Matx23d filter(const cv::Matx23d& imageToCanonical, double dt);
    void reset();

private:
    bool affine_;
    std::array<cv::Point2d, 3> anchors_; ///< in canonical pixels
    std::array<OneEuroFilter, 6> filters_;
};

} // namespace coart
