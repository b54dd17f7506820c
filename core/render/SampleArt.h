#pragma once
// SampleArt — turning an artist's picture into a state sample of one region (paper §6: a reconstruction element
// is the size of the region's placement). Art comes in two sizes that need no question: drawn at the whole
// canvas (the bundled character's SVGs, a layer of a layered file), which is cropped to the placement, or drawn
// at the placement's size, used as it is. Any other size is the artist's call: scale it to the placement, or not.
#include <opencv2/core.hpp>

namespace coart {

enum class ArtFit {
    Canvas,    ///< the art is the canvas' size: crop it to the placement
    Placement, ///< the art is the placement's size: use it as it is
    Other,     ///< any other size: it fits only scaled (ask the artist)
};

/// How art of `art` pixels fits a region placed at `placement` on a `canvas`-sized character. A placement that
/// fills the whole canvas counts as Canvas.
ArtFit classifyArt(cv::Size art, cv::Size canvas, const cv::Rect& placement);

/// The state sample (CV_8UC4, the placement's size) made from `art` (8-bit, 1, 3 or 4 channels; no alpha means
/// opaque). Canvas art is cropped, placement-sized art copied; art of another size is scaled to the placement
/// when `scale` is true (premultiplied: core/render/AlphaResize.h) and refused with coart::Error otherwise, as is
/// an empty or non-8-bit image. `what` names the art in errors ("smile.png").
cv::Mat sampleFromArt(const cv::Mat& art, cv::Size canvas, const cv::Rect& placement, bool scale,
                      const std::string& what);

/// Any 8-bit image as BGRA (grey and BGR get an opaque alpha). Throws coart::Error naming `what` otherwise.
cv::Mat toBgra(const cv::Mat& image, const std::string& what);

} // namespace coart

#include "core/render/Character.h"

namespace coart {

/// The sample of (muscle, state) of `region` made from art read from `file` (sampleFromArt, with the file's
/// name as its provenance): what a drop on a state slot and `coart character set-sample` both store.
StateSample fileSample(const cv::Mat& art, const Character& character, const CharacterRegion& region, int muscle,
                       int state, bool scale, const std::string& file);

/// The region of the character that has template muscle `muscle`; coart::Error naming the character otherwise.
const CharacterRegion& regionOfMuscle(const Character& character, int muscle);

} // namespace coart
