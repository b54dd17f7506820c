#pragma once
// StateCrossFade — softens flip-book switches over time (beyond the paper; its §8 asks for blending between
// states): each region's displayed mix moves towards the target mix by at most 1/frames of total weight per
// frame, so a hard switch between two states becomes a linear cross-fade over `frames` frames, and a target
// that drifts slowly (BlendMode::Linear) is followed exactly once it moves less than that per frame.
#include "core/render/StateMapping.h"

#include <vector>

namespace coart {

class StateCrossFade {
public:
    /// `frames` >= 0; 0 or 1 = no fade (the target is shown at once). Throws coart::Error when negative.
    explicit StateCrossFade(int frames);

    /// The mixes to show this frame for the target mixes (one per region, the same count every frame;
    /// the first call, or a call with a different count, starts from the targets).
    const std::vector<RegionMix>& step(const std::vector<RegionMix>& targets);

    void reset() { shown_.clear(); }
    int frames() const { return frames_; }

private:
    int frames_;
    std::vector<RegionMix> shown_;
};

} // namespace coart
