#include "core/synth/GesturePicture.h"

#include "core/Error.h"
#include "core/synth/FaceRenderer.h"

namespace coart {

cv::Mat gesturePicture(const FaceTemplate& t, const std::vector<int>& muscles, cv::Size size, double level,
                       int identity)
{
    // The synthetic actor's muscles are the default template's, in its order: match them by name.
    const FaceTemplate synth = defaultTemplate();
    SynthFrame frame;
    for (int m : muscles) {
        if (m < 0 || static_cast<std::size_t>(m) >= t.muscles.size())
            throw Error("gesture picture: muscle index " + std::to_string(m) + " is not in template \"" + t.name + "\"");
        const int s = synth.muscleIndex(t.muscles[static_cast<std::size_t>(m)].name);
        if (s >= 0 && s < kSynthMuscles)
            frame.levels[static_cast<std::size_t>(s)] = level;
    }
    return FaceRenderer(makeIdentity(identity), size, true).render(frame);
}

} // namespace coart
