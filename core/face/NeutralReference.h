#pragma once
// NeutralReference — sub-pixel registration of a landmark-aligned canonical frame onto the actor's own neutral face
// (beyond the paper, whose head-frame markers give a precise pose). dlib's 68 points jitter by about a pixel and move
// with the expressions, so the similarity fitted to them leaves the canonical face wandering under the region masks:
// on the synthetic actor 1.3–2.1 px of varying error at the canonical corners against 0.03–0.28 px for the markers.
// An affine ECC registration (Evangelidis & Psarakis, PAMI 2008; OpenCV findTransformECC) of the rigid part of the
// face onto the mean neutral canonical image of the training session brings it to 0.21–0.25 px.
#include <opencv2/core.hpp>

#include <vector>

namespace coart {

/// The pixels registration looks at, in the canonical frame: the face box without the eye band (lids and squints
/// move) and without the lower face from below the nose (mouth, cheeks and chin move). Measured on the synthetic
/// actor: with the whole face box the varying error is 0.36–0.65 px, with this mask 0.21–0.25 px.
cv::Mat referenceMask(cv::Size canonical);

/// A neutral face prepared once for registering every frame of a stream onto it (its smoothed pixels and mask).
class NeutralReference {
public:
    /// `reference`: CV_8UC1, the canonical neutral face.
    explicit NeutralReference(const cv::Mat& reference);

    /// The image→canonical transform refined so that `grey` (8-bit, the whole frame) warped by it matches the
    /// reference over referenceMask(). Returns `imageToCanonical` unchanged when the registration does not converge
    /// (e.g. the face is covered).
    cv::Matx23d registerFrame(const cv::Mat& grey, const cv::Matx23d& imageToCanonical) const;

private:
    cv::Mat smoothed_; ///< CV_32F, blurred as every frame is
    cv::Mat mask_;
};

/// The pixel-wise mean of 8-bit canonical frames (empty entries are skipped): the reference a session's neutral clip
/// gives. Throws coart::Error when no frame is given or their sizes differ.
cv::Mat meanCanonical(const std::vector<cv::Mat>& frames);

} // namespace coart
