#include "core/analyze/VoiceMouth.h"

#include <algorithm>

namespace coart {

double jawDropOfOpenness(double openness) { return std::clamp((openness - 0.3) / 0.7, 0.0, 1.0); }

void openMouthWithVoice(const FaceTemplate& t, MouthShape shape, std::vector<double>& levels)
{
    const double open = shapeOpenness(shape);
    for (size_t m = 0; m < t.muscles.size() && m < levels.size(); ++m) {
        if (t.muscles[m].name.starts_with("lips-apart"))
            levels[m] = std::max(levels[m], open);
        else if (t.muscles[m].name == "jaw-drop")
            levels[m] = std::max(levels[m], jawDropOfOpenness(open));
    }
}

void applyMouthCues(const FaceTemplate& t, const MouthCueTrack& cues, double fps, std::vector<CurveFrame>& frames)
{
    const double frame = fps > 0 ? 1.0 / fps : 0.0;
    for (CurveFrame& f : frames) {
        f.mouthCue = shapeForFrame(cues, f.time, frame);
        openMouthWithVoice(t, *f.mouthCue, f.analysis.levels);
    }
}

} // namespace coart
