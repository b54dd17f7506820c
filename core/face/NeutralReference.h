#pragma once
// NeutralReference — sub-pixel registration of a landmark-aligned canonical frame onto the actor's own neutral face
// (beyond the paper, whose head-frame markers give a precise pose). dlib's 68 points jitter by about a pixel and move
// with the expressions, so the similarity fitted to them leaves the canonical face wandering under the region masks:
// on the synthetic actor 1.3–2.1 px of varying error at the canonical corners against 0.03–0.28 px for the markers.
// Registering the rigid part of the face onto the mean neutral canonical image of the training session brings it to
// ≈0.2 px.
//
// The reference is fixed per model, so the registration is an inverse-compositional affine Lucas–Kanade (Baker &
// Matthews, "Lucas-Kanade 20 Years On", IJCV 2004, §3.2): the reference's steepest-descent images ∇T ∂W/∂p and their
// Gauss–Newton Hessian are computed once, for every level of a three-level pyramid, and each frame only samples the
// current image at the reference's masked pixels, coarse to fine, warm-started from the previous frame's correction and
// stopped when an update moves the canonical corners by less than a hundredth of a pixel. Intensities are compared
// after normalising each to zero mean and unit variance over the mask, which keeps the gain and offset invariance
// of the affine ECC (Evangelidis & Psarakis, PAMI 2008; OpenCV findTransformECC) it replaced: 22 ms a frame on real
// faces (README "Speed"). ECC stays available as RegistrationMethod::Ecc, for comparison.
#include <opencv2/core.hpp>

#include <array>
#include <vector>

namespace coart {

/// The pixels registration looks at, in the canonical frame: the face box without the eye band (lids and squints
/// move) and without the lower face from below the nose (mouth, cheeks and chin move). Measured on the synthetic
/// actor: with the whole face box the varying error is 0.36–0.65 px, with this mask 0.21–0.25 px.
cv::Mat referenceMask(cv::Size canonical);

enum class RegistrationMethod {
    InverseCompositional, ///< affine Lucas–Kanade, precomputed reference, coarse to fine, warm-started (the default)
    Ecc,                  ///< OpenCV's findTransformECC at full resolution, from the landmark pose (the former one)
};

/// A neutral face prepared once for registering every frame of a stream onto it. Stateful: it warm-starts each
/// frame from the previous one's correction; reset() between unrelated clips.
class NeutralReference {
public:
    /// `reference`: CV_8UC1, the canonical neutral face.
    explicit NeutralReference(const cv::Mat& reference,
                              RegistrationMethod method = RegistrationMethod::InverseCompositional);

    /// The image→canonical transform refined so that `grey` (8-bit, the whole frame) warped by it matches the
    /// reference over referenceMask(). Returns `imageToCanonical` unchanged when the registration fails (it does not
    /// converge, the correction moves a canonical corner further than a tenth of the width, or the registered face
    /// correlates poorly with the reference, as when a hand covers it).
    cv::Matx23d registerFrame(const cv::Mat& grey, const cv::Matx23d& imageToCanonical);

    /// Forget the previous frame's correction (the next frame starts from the landmark pose).
    void reset() { warm_ = false; }

    RegistrationMethod method() const { return method_; }
    /// Lucas–Kanade iterations the last registerFrame() ran, all levels together (0 with Ecc).
    int lastIterations() const { return iterations_; }

private:
    /// One pyramid level of the reference: the masked pixels' positions, normalised intensities and steepest-descent
    /// rows, and the inverse of their Gauss–Newton Hessian.
    struct Level {
        double scale = 1;                       ///< this level's pixels per canonical pixel
        std::vector<cv::Point2f> points;        ///< masked pixels, this level's coordinates
        std::vector<float> values;              ///< T(x), zero-mean unit-variance over the mask
        std::vector<std::array<float, 6>> steepest; ///< ∇T(x) ∂W/∂p for the affine warp's six parameters
        cv::Matx66d inverseHessian;
    };

    cv::Matx23d registerEcc(const cv::Mat& canonical) const;
    cv::Matx23d registerLucasKanade(const cv::Mat& canonical);

    RegistrationMethod method_;
    cv::Mat smoothed_; ///< CV_32F, blurred as every frame is
    cv::Mat mask_;
    std::vector<Level> levels_; ///< finest first
    bool warm_ = false;
    cv::Matx23d previous_ = cv::Matx23d::eye(); ///< the last frame's correction W (reference → current canonical)
    int iterations_ = 0;
    // Per-frame buffers, kept so that a stream allocates them once.
    cv::Mat canonical_;             ///< the frame warped by the landmark pose
    std::vector<cv::Mat> pyramid_;  ///< canonical_ blurred, finest first
    std::vector<float> warped_;     ///< a level's samples
};

/// The pixel-wise mean of 8-bit canonical frames (empty entries are skipped): the reference a session's neutral clip
/// gives. Throws coart::Error when no frame is given or their sizes differ.
cv::Mat meanCanonical(const std::vector<cv::Mat>& frames);

} // namespace coart
