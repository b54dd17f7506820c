#include "core/render/VideoCharacter.h"

#include "core/Error.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace coart {

namespace {

cv::Mat toBgra(const cv::Mat& image)
{
    cv::Mat out;
    switch (image.channels()) {
    case 1: cv::cvtColor(image, out, cv::COLOR_GRAY2BGRA); break;
    case 3: cv::cvtColor(image, out, cv::COLOR_BGR2BGRA); break;
    default: out = image.clone(); break;
    }
    return out;
}

double maxLevel(const CanonicalFrame& f) { return *std::max_element(f.levels.begin(), f.levels.end()); }

} // namespace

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
    const auto neutral = std::min_element(frames.begin(), frames.end(), [](const auto& a, const auto& b) {
        return maxLevel(a) < maxLevel(b);
    });
    c.neutral = toBgra(neutral->image);

    for (const Region& tr : t.regions) {
        CharacterRegion r = placeTemplateRegion(tr, size);
        for (int m : tr.muscles) {
            r.states.push_back(o.statesPerMuscle);
            for (int k = 1; k <= o.statesPerMuscle; ++k) {
                const double target = static_cast<double>(k) / o.statesPerMuscle;
                // Closest level of this muscle; among equals, the frame whose other region muscles rest most.
                std::size_t best = 0;
                double bestError = std::numeric_limits<double>::infinity();
                double bestOthers = std::numeric_limits<double>::infinity();
                for (std::size_t i = 0; i < frames.size(); ++i) {
                    const double error = std::abs(frames[i].levels[static_cast<std::size_t>(m)] - target);
                    double others = 0.0;
                    for (int o2 : tr.muscles)
                        if (o2 != m)
                            others += frames[i].levels[static_cast<std::size_t>(o2)];
                    const double score = error + others, bestScore = bestError + bestOthers;
                    if (score < bestScore - 1e-12) {
                        best = i;
                        bestError = error;
                        bestOthers = others;
                    }
                }
                if (bestError > o.maxLevelError) {
                    std::ostringstream msg;
                    msg << who << ", region \"" << tr.name << "\", muscle \"" << t.muscles[static_cast<std::size_t>(m)].name
                        << "\" state " << k << ": no frame near level " << target << " (closest: "
                        << frames[best].levels[static_cast<std::size_t>(m)] << " in clip " << frames[best].clip
                        << " frame " << frames[best].frame << ")";
                    throw Error(msg.str());
                }
                StateSample s;
                s.muscle = m;
                s.state = k;
                s.image = toBgra(frames[best].image(r.placement));
                s.provenance.kind = SampleProvenance::Kind::Clip;
                s.provenance.clip = frames[best].clip;
                s.provenance.frame = frames[best].frame;
                r.samples.push_back(std::move(s));
            }
        }
        c.regions.push_back(std::move(r));
    }
    validateCharacter(c);
    return c;
}

} // namespace coart
