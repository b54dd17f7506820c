#pragma once
// LandmarkAligner — the markerless default: dlib's HOG detector finds the face once, then dlib's 68-point shape
// predictor is fitted each frame in the box predicted from the previous frame's landmarks (≈1 ms instead of
// ≈17 ms for a 640x480 detection). A similarity (Umeyama) from the stable points — the four eye corners and the
// nose bridge, which expressions barely move — maps the face onto the canonical frame, and a One Euro filter
// removes the frame-to-frame jitter of the fit without adding lag.
//
// The track is checked cheaply every frame (the box must stay in the image and keep its size; the canonical
// crop must still correlate with the face seen at detection) and with the detector in a small window every
// AlignerOptions::verifyEvery frames; when a check fails the face is detected again in the whole frame, and
// when that finds nothing the frame is lost.
#include "core/face/FaceAligner.h"
#include "core/face/FaceLandmarker.h"

#include <optional>

namespace coart {

/// dlib landmark indices used for the alignment, and their canonical positions (normalised, CanonicalFace.h).
/// 36/39 are the outer/inner corner of the eye on the image's left, 42/45 the inner/outer of the right one;
/// 27–30 run down the nose bridge from between the eyes towards the tip.
struct StablePoint {
    int landmark;
    cv::Point2d canonical;
};
const std::vector<StablePoint>& stableLandmarks();

class LandmarkAligner : public FaceAligner {
public:
    explicit LandmarkAligner(AlignerOptions options = {});
    AlignedFace align(const cv::Mat& frame) override;
    void reset() override;
    std::string name() const override { return "landmarks"; }

    /// Full-frame detections run so far (the track re-detects only when it is lost).
    int detections() const { return detections_; }

private:
    struct Fit {
        std::vector<cv::Point2f> points;
        cv::Matx23d transform;
    };
    std::optional<Fit> detectAndFit(const cv::Mat& grey, double& score);
    Fit fitIn(const cv::Mat& grey, const cv::Rect2d& box) const;
    cv::Rect2d predictedBox(const std::vector<cv::Point2f>& points) const;
    bool plausible(const Fit& fit, cv::Size frame) const;
    bool verifiedByDetector(const cv::Mat& grey, const Fit& fit, double& score);
    double appearance(const cv::Mat& canonical) const;
    void rememberAppearance(const cv::Mat& canonical);

    FaceLandmarker landmarker_;
    TransformFilter filter_;
    bool tracking_ = false;
    std::vector<cv::Point2f> previous_;
    cv::Vec4d boxFromLandmarks_;  ///< the detector's box relative to the landmarks' bounding box
    cv::Mat reference_;           ///< small, zero-mean, unit-norm canonical crop at detection
    double detectorConfidence_ = 0;
    int sinceVerified_ = 0;
    int detections_ = 0;
    cv::Matx23d lastGood_ = cv::Matx23d::eye();
};

} // namespace coart
