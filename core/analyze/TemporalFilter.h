#pragma once
// TemporalFilter — per-region smoothing and hysteresis of the frame-by-frame analysis, and hold-last-pose when
// tracking is lost (what users of every face tracker ask for: less jitter without lag, eyes faster than the
// mouth, no garbage and no freeze when the face is lost).
#include "core/analyze/FrameAnalyzer.h"

#include <string>
#include <vector>

namespace coart {

struct RegionSmoothing {
    double levelAlpha = 0.6; ///< weight of the new level in the exponential smoothing (1: no smoothing)
    int switchFrames = 2;    ///< frames a new set of active muscles must persist before the region switches
};

struct TemporalFilterOptions {
    /// Per template region (by index); empty: defaultSmoothing() for each region's name.
    std::vector<RegionSmoothing> perRegion;
    int holdFrames = 30;       ///< lost frames during which the last pose is held unchanged …
    double relaxAlpha = 0.1;   ///< … after which levels ease towards neutral by this factor per frame
};

/// Eyes blink fast and need no smoothing; the mouth and brows benefit from some.
RegionSmoothing defaultSmoothing(const std::string& regionName);

class TemporalFilter {
public:
    TemporalFilter(const FaceTemplate& t, TemporalFilterOptions options = {});

    /// A frame where the face was found (its raw analysis) → the smoothed analysis.
    FrameAnalysis update(const FrameAnalysis& raw);
    /// A frame where the face was lost → the held (later relaxing) last analysis, with found = false.
    FrameAnalysis lost();
    void reset();

private:
    struct RegionTrack {
        std::vector<int> accepted, candidate; // active muscle sets
        int count = 0;
        RegionState state;
    };
    FaceTemplate template_;
    TemporalFilterOptions options_;
    std::vector<RegionTrack> tracks_;
    FrameAnalysis last_;
    int lostFrames_ = 0;
};

} // namespace coart
