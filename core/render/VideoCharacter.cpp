#include "core/render/VideoCharacter.h"

#include "core/Error.h"
#include "core/render/SampleArt.h"

#include <cmath>
#include <sstream>

namespace coart {

Character extractVideoCharacter(const std::string& name, const FaceTemplate& t, const std::vector<CanonicalFrame>& frames,
                                const VideoCharacterOptions& o)
{
    const std::string who = "video character \"" + name + "\"";
    if (frames.empty())
        throw Error(who + ": no frames");
    if (o.statesPerMuscle < 1)
        throw Error(who + ": needs at least one state per muscle");
    const cv::Size size = frames.front().image.size();
    const int type = frames.front().image.type();
    for (const auto& f : frames) {
        if (f.image.empty() || f.image.size() != size || f.image.type() != type || f.image.depth() != CV_8U)
            throw Error(who + ": clip " + std::to_string(f.clip) + " frame " + std::to_string(f.frame) +
                        " is not an 8-bit image of the first frame's size and type");
        if (f.levels.size() != t.muscles.size())
            throw Error(who + ": clip " + std::to_string(f.clip) + " frame " + std::to_string(f.frame) + " has " +
                        std::to_string(f.levels.size()) + " muscle levels, the template has " +
                        std::to_string(t.muscles.size()));
    }

    Character c;
    c.name = name;
    c.featherPixels = o.featherPixels;
    c.neutral = toBgra(frames[mostNeutralFrame(frames)].image, who + ", neutral frame");

    for (const Region& tr : t.regions) {
        CharacterRegion r = placeTemplateRegion(tr, size);
        for (int m : tr.muscles) {
            r.states.push_back(o.statesPerMuscle);
            for (const StateSuggestion& s : suggestStates(frames, tr, m, o.statesPerMuscle)) {
                const CanonicalFrame& f = frames[s.frame];
                if (std::abs(s.level - s.target) > o.maxLevelError) {
                    std::ostringstream msg;
                    msg << who << ", region \"" << tr.name << "\", muscle \"" << t.muscles[static_cast<std::size_t>(m)].name
                        << "\" state " << s.state << ": no frame near level " << s.target << " (closest: " << s.level
                        << " in clip " << f.clip << " frame " << f.frame << ")";
                    throw Error(msg.str());
                }
                r.samples.push_back(frameSample(f, c, r, tr, m, s.state));
            }
        }
        c.regions.push_back(std::move(r));
    }
    validateCharacter(c);
    return c;
}

} // namespace coart
