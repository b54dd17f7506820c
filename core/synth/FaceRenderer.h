#pragma once
// FaceRenderer — the synthetic actor's camera: renders one identity's face for given muscle levels, head pose,
// lighting and sensor noise, optionally wearing the paper's head frame (four bright markers, §4). The neutral
// face is painted once; each frame applies the muscles as displacement fields (cv::remap) plus shading on the
// canonical frame, places the head with the pose transform (PoseTransform.h) and adds light and noise.
// Deterministic: the same identity, parameters and noise seed give bit-identical frames on every platform.
#include "core/model/HeadPose.h"
#include "core/synth/FaceGeometry.h"
#include "core/synth/MuscleEffects.h"
#include "core/synth/NeutralFace.h"
#include "core/synth/SynthIdentity.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <mutex>
#include <vector>

namespace coart {

/// Scene lighting on top of the face's own baked key light: an overall gain and a linear brightness gradient
/// across the image (relative change from the image centre to its right / bottom edge is gradientX/2, /2).
struct SynthLighting {
    double gain = 1.0;
    double gradientX = 0;
    double gradientY = 0;
};

/// Everything that varies per frame.
struct SynthFrame {
    MuscleLevels levels{};      ///< one value in [0,1] per default-template muscle
    cv::Point2d gaze{0, 0};     ///< where the eyes look: the irises' offset, canonical pixels (+ right, + down)
    HeadPose pose;
    SynthLighting light;
    double noise = 0;           ///< sensor noise standard deviation, grey levels (0..255 scale)
    bool markers = false;       ///< draw the head-frame markers at canonical::kMarkers
    std::uint64_t noiseSeed = 0;
};

class FaceRenderer {
public:
    /// Throws coart::Error for a size with a zero or negative side or larger than 4096.
    FaceRenderer(const SynthIdentity& identity, cv::Size image = {360, 240}, bool colour = true);

    /// CV_8UC3 (BGR) or CV_8UC1. Throws coart::Error for a level outside [0,1], a non-positive scale or gain,
    /// or negative noise.
    cv::Mat render(const SynthFrame& frame) const;

    /// The true canonical (160x200 pixels) → image pixel transform for `pose` at this renderer's size.
    cv::Matx23d transform(const HeadPose& pose) const;

    cv::Size size() const { return size_; }
    bool colour() const { return colour_; }
    const SynthIdentity& identity() const { return identity_; }
    const FaceGeometry& geometry() const { return geometry_; }

private:
    SynthIdentity identity_;
    FaceGeometry geometry_;
    cv::Size size_;
    bool colour_;
    SynthRaster raster_;
    cv::Mat4f neutral_;     // head on the raster, BGR + coverage
    cv::Mat3f background_;  // the wall behind, at image size
    MuscleEffects effects_;
    std::vector<float> noiseTable_;
    // Per-frame work buffers, kept between frames so rendering does not allocate (and page-fault) megabytes
    // each time; `scratchMutex_` makes render() safe to call from several threads.
    struct Scratch {
        cv::Mat2f disp, map;
        cv::Mat1f shade;
        cv::Mat4f face, head;
        cv::Mat3f lit;
        std::vector<cv::Rect> dirty; // boxes of `face`, `disp`, `shade` that differ from neutral / zero
    };
    mutable Scratch scratch_;
    mutable std::mutex scratchMutex_;
};

} // namespace coart
