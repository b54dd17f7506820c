#include "core/pipeline/VoicedCurves.h"

#include "core/analyze/VoiceMouth.h"

namespace coart {

void voiceTheCurves(const Character& character, const FaceTemplate& t, const MouthCueTrack& cues, MuscleCurves& curves)
{
    const double frame = 1.0 / curves.framesPerSecond();
    const bool drawn = character.mouth.talks();
    curves.mouth.clear();
    for (std::size_t i = 0; i < curves.levels.size(); ++i) {
        const MouthShape shape = shapeForFrame(cues, curves.times[i], frame);
        curves.mouth.push_back(shape);
        if (!drawn)
            openMouthWithVoice(t, shape, curves.levels[i]);
    }
}

} // namespace coart
