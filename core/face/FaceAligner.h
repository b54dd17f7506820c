#pragma once
// FaceAligner — paper §4's head-pose normalisation: a frame in, the canonical face image out (the fixed-size
// frame of core/model/CanonicalFace.h in which the region masks are defined), with the transform, a confidence
// and a lost flag. Created by name, in the manner of OpenCV's createX() factories:
//
//     auto aligner = coart::createAligner("landmarks");        // dlib 68 landmarks (default)
//     auto aligner = coart::createAligner("markers", options); // the paper's four head-frame markers
//     AlignedFace face = aligner->align(frame);                // one call per video frame, in order
//
// Aligners are stateful (they track from frame to frame and may smooth the transform): use one per stream and
// reset() it between unrelated clips.
#include "core/face/Lighting.h"
#include "core/face/NeutralReference.h"
#include "core/face/OneEuroFilter.h"
#include "core/model/CanonicalFace.h"
#include "core/model/TransformSmoothing.h"

#include <opencv2/core.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace coart {

/// Everything either aligner can be told. Fields a given aligner does not use are ignored.
struct AlignerOptions {
    cv::Size canonicalSize{canonical::kWidth, canonical::kHeight};
    Lighting lighting = Lighting::DoG; ///< applied to the canonical image → AlignedFace::normalised
    double fps = 30;                         ///< frame rate of the stream (for the temporal filter)
    /// One Euro filtering of the transform over time; unset: the aligner's own default (smoothsByDefault()).
    std::optional<bool> smooth;
    OneEuroParameters smoothing;
    /// CV_8UC1 of canonicalSize: the actor's neutral canonical face. When set, every frame's transform is refined
    /// onto it (NeutralReference.h) before the canonical image is made; empty: no refinement.
    cv::Mat reference;

    // landmarks
    std::string modelPath;     ///< the dlib 68-point model; empty → defaultDlibModelPath()
    double detectWidth = 640;  ///< frames are resampled to this width for detection (0: native size)
    double fitResolution = 320; ///< faces narrower are fitted upsampled 2x, for half-pixel landmarks (0: off)
    int verifyEvery = 30;      ///< re-check the tracked box with the detector every N frames (0: never)
    double minAppearance = 0.5; ///< correlation with the face at detection below which the track is re-checked

    // markers
    std::string markerTransform = "affine"; ///< "affine" | "similarity" (see MarkerAligner.h)
    int markerThreshold = 200;  ///< grey level above which a pixel can belong to a marker
    int holdFrames = 3;         ///< frames the last pose is held when markers are missing, before "lost"
};

/// One aligned frame.
struct AlignedFace {
    bool found = false;       ///< the face (all markers) was measured in this frame
    bool lost = true;         ///< no usable pose: canonical/normalised are empty; downstream holds its last state
    double confidence = 0;    ///< [0, 1]
    cv::Matx23d transform = cv::Matx23d::eye(); ///< input image → canonical pixels (the last good one when lost)
    cv::Mat canonical;        ///< CV_8UC1, AlignerOptions::canonicalSize (empty when lost)
    cv::Mat normalised;       ///< CV_32FC1, the canonical image after lighting normalisation (empty when lost)
    std::vector<cv::Point2f> points; ///< landmarks (68) or markers (4, ordered as canonical::kMarkers), image px
};

/// Whether the aligner named filters its transform over time unless told otherwise. Not the markers: their
/// sub-pixel centroids hardly jitter, so a filter only adds lag, and lag is misregistration whenever the head
/// moves (≈2.6 px at 200 px/s with the One Euro defaults; on the synthetic actor it was most of the rest-pose
/// nuisance, and active-muscle accuracy went 0.82–0.92 → 0.97 without it: the README's "Accuracy"). The
/// landmarks, yes: dlib's points jitter by about a pixel on a still face. Throws coart::Error for an unknown name.
bool smoothsByDefault(const std::string& aligner);

class FaceAligner {
public:
    virtual ~FaceAligner() = default;
    FaceAligner(const FaceAligner&) = delete; // its buffers are its own: one aligner per stream
    FaceAligner& operator=(const FaceAligner&) = delete;

    /// `frame`: CV_8UC1 or CV_8UC3 (BGR), at least 16x16. Throws coart::Error on an empty, too small,
    /// 4-channel or non-8-bit image. A frame with no face is not an error: the result is lost.
    virtual AlignedFace align(const cv::Mat& frame) = 0;
    /// Forget the track and the smoothing state (the next frame is treated as the first).
    virtual void reset() = 0;
    virtual std::string name() const = 0;
    const AlignerOptions& options() const { return options_; }
    /// Whether this aligner filters its transform: AlignerOptions::smooth, else smoothsByDefault(name()).
    bool smoothsTransform() const { return options_.smooth.value_or(smoothsByDefault(name())); }

protected:
    explicit FaceAligner(AlignerOptions options);
    /// Checks the frame (see align()) and returns it as 8-bit grey: `frame` itself, or its conversion in a buffer
    /// that the next call overwrites.
    cv::Mat toGrey(const cv::Mat& frame);
    /// Fills canonical + normalised from `grey` warped by `transform` (refined onto the reference first, if any).
    void warp(const cv::Mat& grey, AlignedFace& face);
    /// Forget the reference registration's warm start (for reset()).
    void forgetRegistration();

    AlignerOptions options_;

private:
    std::optional<NeutralReference> reference_; ///< options_.reference prepared once, when set
    cv::Mat grey_; ///< toGrey()'s conversion, allocated once per stream
};

/// "landmarks" | "markers". Throws coart::Error for another name, bad options, or (landmarks) a missing model.
std::unique_ptr<FaceAligner> createAligner(const std::string& name, const AlignerOptions& options = {});
std::vector<std::string> alignerNames();

} // namespace coart
