#pragma once
// VideoSamples — state samples taken from an actor's video (paper §6, "video rewrite": "the region under each CR
// is used as a mask to extract reconstruction pixel data from each discrete CR state"). A clip's frames arrive as
// canonical face images with a muscle level each (from the bounded gesture's ramp, or analysed:
// core/pipeline/ClipFrames.h); these functions pick frames for states and crop them. The demo's video character
// (VideoCharacter.h) and `coart character extract` (the studio's "Suggest") both use them.
#include "core/lipsync/MouthShape.h"
#include "core/model/FaceTemplate.h"
#include "core/render/Character.h"

#include <string>
#include <vector>

namespace coart {

/// One canonical-frame image of a clip and the muscle levels known for it, indexed by template muscle.
struct CanonicalFrame {
    cv::Mat image;              ///< the canonical face frame: CV_8UC1, CV_8UC3 or CV_8UC4, all the same size
    std::vector<double> levels; ///< one per template muscle, in [0,1]
    long long clip = 0;         ///< the project's clip id, kept as the sample's provenance
    int frame = 0;              ///< the frame's index in its clip
};

/// The frame chosen for one state.
struct StateSuggestion {
    int state = 0;          ///< 1..n
    double target = 0;      ///< k/n
    std::size_t frame = 0;  ///< index into the frames given
    double level = 0;       ///< that frame's level of the muscle
    double others = 0;      ///< the sum of the region's other muscles' levels in it
};

/// "Suggest" (paper §6): for each state k of `states` of template muscle `muscle` in `region`, the frame whose
/// level of that muscle is nearest k/n while the region's other muscles are as relaxed as possible (the least
/// |level − k/n| + Σ other levels; the first such frame among equals). Throws coart::Error naming the region when
/// there are no frames, `states` < 1, the region does not have the muscle, or a frame's levels do not cover it.
std::vector<StateSuggestion> suggestStates(const std::vector<CanonicalFrame>& frames, const Region& region,
                                           int muscle, int states);

/// A frame's mouth opening: the highest of its levels of the template's lips-apart and jaw-drop muscles.
double mouthOpening(const CanonicalFrame& frame, const FaceTemplate& faceTemplate);
/// "Suggest" for a mouth shape: the frame whose mouth opening is nearest the shape's openness (shapeOpenness: A 0 …
/// D 1), the first among equals. Throws coart::Error when there are no frames.
std::size_t suggestMouthFrame(const std::vector<CanonicalFrame>& frames, const FaceTemplate& faceTemplate,
                              MouthShape shape);

/// The frame with the lowest maximum level: the neutral face of a clip (or of a whole session).
std::size_t mostNeutralFrame(const std::vector<CanonicalFrame>& frames);

/// The region's canonical crop of `frame` as the sample of (muscle, state) of `region` on `character`, with the
/// frame as provenance. On a character whose canvas is the canonical face (a video character) the crop is the
/// character region's placement; on any other canvas it is the template region's canonical placement, scaled to
/// the character's placement (core/render/SampleArt.h). Throws coart::Error naming the clip and frame.
StateSample frameSample(const CanonicalFrame& frame, const Character& character, const CharacterRegion& region,
                        const Region& templateRegion, int muscle, int state);

/// The mouth area's crop of `frame` as a mouth-shape drawing of `character` (its default mouth area when it has
/// none), with the frame as provenance. On a canonical-face canvas the crop is the area itself; on any other canvas
/// the area is carried to the face by the map that takes the character's mouth regions' placements (their union)
/// to the template's (`faceTemplate`), and that crop is scaled to the area. Throws coart::Error naming the clip and
/// frame (no mouth region, an area outside the face).
MouthDrawing mouthFrameDrawing(const CanonicalFrame& frame, const Character& character, const FaceTemplate& faceTemplate);

} // namespace coart
