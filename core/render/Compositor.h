#pragma once
// Compositor — reconstructs a frame of a character from one mix of states per region (paper §6): "reconstruction
// elements are composited into the final image using simple alpha blending with the neutral image as a base".
//
// Per region, in the character's order, the element E = Σ_k w_k·S_k (premultiplied by each sample's own alpha;
// S_0 is the neutral image under the placement) is laid over the frame with the feathered mask F:
//     out = (1 − F·A)·dst + F·P,  P = Σ w_k·α_k·c_k,  A = Σ w_k·α_k       (per channel, α in [0,1])
// and the frame's alpha becomes dst_α + F·A·(1 − dst_α). With an opaque hard-switched sample this is plain alpha
// blending dst + F·(c − dst). A region whose mix is pure neutral is skipped: its element equals the base, and
// drawing it would erase an earlier overlapping region.
//
// The voice (issue 25): while a mouth cue other than Ⓧ is given and the character talks (MouthShapes::talks), the
// cue's drawing, feathered by the mouth area's mask, replaces the blend of the mouth regions (isMouthRegion); the
// other regions follow their mixes. Without a cue, in silence (Ⓧ), or for a character without its drawings, the
// frame is exactly what the mixes alone give. A mouth cross-fade (MouthMix with weights, core/render/MouthShapes.h:
// MouthCrossFade) lays the drawings' weighted sum as one element, with the same equation: drawings adding up to 1
// replace the mouth regions as one drawing does; less than 1 lies over the face's mouth (the mouth regions drawn as
// their mixes say, the drawings after the last of them), so the face shows through by the weight left.
#include "core/render/Character.h"
#include "core/render/MouthShapes.h"
#include "core/render/StateMapping.h"

#include <optional>
#include <vector>

namespace coart {

class Compositor {
public:
    /// Validates the character (validateCharacter) and precomputes each region's feathered mask. The
    /// character must outlive the compositor.
    explicit Compositor(const Character& character);

    /// The frame at the character's canvas size, CV_8UC4. `mixes` has one entry per region (coart::Error
    /// otherwise); an unknown (muscle, state) names the region and state. `voice`: the mouth cue of the frame, if
    /// the voice drives the mouth (see above).
    cv::Mat compose(const std::vector<RegionMix>& mixes, std::optional<MouthShape> voice = {}) const;

    /// The frame at `size`: composed at the canvas size, then scaled to fit inside `size` keeping the aspect
    /// ratio (INTER_AREA down, INTER_CUBIC up) and centred on transparent pixels.
    cv::Mat compose(const std::vector<RegionMix>& mixes, cv::Size size, std::optional<MouthShape> voice = {}) const;

    /// The same with the mouth as a mix of drawings (a cross-fade between them, or between a drawing and the face).
    cv::Mat compose(const std::vector<RegionMix>& mixes, const MouthMix& mouth) const;
    cv::Mat compose(const std::vector<RegionMix>& mixes, cv::Size size, const MouthMix& mouth) const;

    const Character& character() const { return character_; }
    const cv::Mat1f& alpha(std::size_t region) const { return alpha_[region]; }

private:
    const Character& character_;
    std::vector<cv::Mat1f> alpha_;
    cv::Mat1f mouthAlpha_; ///< the mouth area's feathered mask, for a character that talks
};

/// Scale a BGRA image to fit inside `size`, keeping its aspect ratio, centred on transparent pixels.
cv::Mat fitInto(const cv::Mat& image, cv::Size size);

/// A BGRA frame over an opaque background colour (BGR), for video and sheets.
cv::Mat flatten(const cv::Mat& bgra, const cv::Scalar& background);

} // namespace coart
