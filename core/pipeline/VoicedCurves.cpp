#include "core/pipeline/VoicedCurves.h"

#include "core/analyze/VoiceMouth.h"

namespace coart {

void voiceTheCurves(const Character& character, const FaceTemplate& t, const MouthCueTrack& cues, MuscleCurves& curves)
{
    const double frame = 1.0 / curves.framesPerSecond();
    curves.mouth.clear();
    for (std::size_t i = 0; i < curves.levels.size(); ++i) {
        const MouthShape shape = shapeForFrame(cues, curves.times[i], frame);
        curves.mouth.push_back(shape);
        curves.levels[i] = voicedLevels(character, t, shape, std::move(curves.levels[i]));
    }
}

std::vector<double> voicedLevels(const Character& character, const FaceTemplate& t, MouthShape shape,
                                 std::vector<double> levels)
{
    if (!character.mouth.talks())
        openMouthWithVoice(t, shape, levels);
    return levels;
}

} // namespace coart
