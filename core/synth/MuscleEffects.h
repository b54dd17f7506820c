#pragma once
// MuscleEffects — how the 19 muscle groups of the default template (DESIGN.md numbering; 16–18 the jaw) change the face, as displacement fields and
// shading on the canonical frame, in the spirit of Waters' muscle model: skin in a muscle's zone of influence
// is pulled along its line of action with a smooth fall-off, sphincters squeeze (the lids slide over the eye),
// and creases deepen nonlinearly with contraction. Every effect of a muscle is multiplied by a soft window
// inside its default-template region mask (defaultTemplate(), regionMask()), so the region classifier sees
// each muscle only in its own co-articulation region. Muscles sharing a region combine nonlinearly (their
// pulls and crease depths depend on each other's levels); left and right muscles are independent.
#include "core/synth/FaceGeometry.h"
#include "core/synth/SynthIdentity.h"

#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

namespace coart {

/// The default template's muscles: the paper's 16 and the jaw's three (lips-apart-left/-right, jaw-drop).
inline constexpr int kSynthMuscles = 19;
using MuscleLevels = std::array<double, kSynthMuscles>;

class MuscleEffects {
public:
    /// `k` raster pixels per canonical pixel; fields cover the canonical frame at 160k x 200k.
    MuscleEffects(const SynthIdentity& identity, const FaceGeometry& geometry, int k);

    /// Adds the muscles' effect to `displacement` (raster pixels the content moves by; CV_32FC2) and `shade`
    /// (relative brightness change; CV_32FC1), both of the frame's raster size and zeroed by the caller.
    /// Returns the bounding boxes that were touched (for the renderer to limit its work). Levels in [0,1].
    /// `gaze`: where the eyes look, the irises' offset from straight ahead in canonical pixels (+ right, + down).
    std::vector<cv::Rect> apply(const MuscleLevels& levels, cv::Mat2f& displacement, cv::Mat1f& shade,
                                cv::Point2d gaze = {0, 0}) const;

    cv::Size frameSize() const { return {160 * k_, 200 * k_}; }

private:
    struct Pull {    // skin near `centre` moves by `move` with a Gaussian fall-off (pixels, canonical)
        cv::Point2d centre;
        double rx, ry;
        cv::Point2d move;
    };
    struct Crease {  // a groove from a to b, bowed by `sag` along its normal; darker below, lit above
        cv::Point2d a, b;
        double sag, width, depth;
    };
    struct Work {
        std::vector<Pull> pulls;
        std::vector<Crease> creases;
        double chinTexture = 0;   // weight of the chin's dimpling
        int eye = -1;             // eye index whose lid map applies
        double squint = 0, blink = 0;
        cv::Point2d gaze;         // the iris's offset inside the eye opening (canonical pixels)
        double gap = 0;           // how far the lips are apart in this mouth region (0..1: the jaw map)
    };

    void regionWork(int region, const MuscleLevels& v, Work& w) const;
    void render(int region, const Work& w, cv::Mat2f& d, cv::Mat1f& s) const;

    int k_;
    SynthIdentity identity_;
    FaceGeometry g_;
    std::vector<cv::Mat1f> windows_; // per default-template region, frame-sized
    std::vector<cv::Rect> boxes_;    // their bounding boxes
    std::vector<std::vector<int>> regionMuscles_; // muscles of each region (from the template)
    std::vector<std::string> muscleNames_;
    cv::Mat1f chinTexture_;
};

} // namespace coart
