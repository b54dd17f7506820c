#include "core/analyze/VoiceMouth.h"

#include <algorithm>

namespace coart {

double jawDropOfOpenness(double openness) { return std::clamp((openness - 0.3) / 0.7, 0.0, 1.0); }

void openMouthWithVoice(const FaceTemplate& t, MouthShape shape, std::vector<double>& levels)
{
    const double open = shapeOpenness(shape);
    for (size_t m = 0; m < t.muscles.size() && m < levels.size(); ++m) {
        if (isLipsApartMuscle(t.muscles[m].name))
            levels[m] = std::max(levels[m], open);
        else if (isJawDropMuscle(t.muscles[m].name))
            levels[m] = std::max(levels[m], jawDropOfOpenness(open));
    }
}

void applyMouthCue(const FaceTemplate& t, const MouthCueTrack& cues, double fps, CurveFrame& frame)
{
    frame.mouthCue = shapeForFrame(cues, frame.time, fps > 0 ? 1.0 / fps : 0.0);
    openMouthWithVoice(t, *frame.mouthCue, frame.analysis.levels);
}

void applyMouthCues(const FaceTemplate& t, const MouthCueTrack& cues, double fps, std::vector<CurveFrame>& frames)
{
    for (CurveFrame& f : frames)
        applyMouthCue(t, cues, fps, f);
}

} // namespace coart
