#include "core/render/Character.h"

#include "core/Error.h"
#include "core/io/EnumNames.h"
#include "core/model/RegionMask.h"
#include "core/render/MouthShapes.h"

#include <opencv2/imgproc.hpp>

#include <set>
#include <utility>

namespace coart {

int CharacterRegion::statesOf(int muscle) const
{
    for (std::size_t i = 0; i < muscles.size() && i < states.size(); ++i)
        if (muscles[i] == muscle)
            return states[i];
    return 0;
}

const StateSample* CharacterRegion::sample(int muscle, int state) const
{
    for (const auto& s : samples)
        if (s.muscle == muscle && s.state == state)
            return &s;
    return nullptr;
}

CharacterRegion placeTemplateRegion(const Region& region, cv::Size canvas)
{
    CharacterRegion r;
    r.name = region.name;
    const cv::Mat1b full = regionMask(region, canvas);
    r.placement = cv::boundingRect(full);
    r.mask = full(r.placement).clone();
    r.muscles = region.muscles;
    return r;
}

void validateCharacter(const Character& c)
{
    const std::string who = "character \"" + c.name + "\"";
    if (c.name.empty())
        throw Error("a character needs a name");
    if (c.neutral.empty() || c.neutral.type() != CV_8UC4)
        throw Error(who + ": the neutral image must be a non-empty 8-bit BGRA image");
    if (c.featherPixels < 0)
        throw Error(who + ": feather of " + std::to_string(c.featherPixels) + " pixels is negative");
    const cv::Rect canvas({0, 0}, c.neutral.size());
    std::set<std::string> names;
    for (const auto& r : c.regions) {
        const std::string where = who + ", region \"" + r.name + "\"";
        if (!names.insert(r.name).second)
            throw Error(who + ": region \"" + r.name + "\" appears twice");
        if (r.placement.empty() || (r.placement & canvas) != r.placement)
            throw Error(where + ": placement " + std::to_string(r.placement.x) + "," + std::to_string(r.placement.y) +
                        " " + std::to_string(r.placement.width) + "x" + std::to_string(r.placement.height) +
                        " is outside the " + std::to_string(canvas.width) + "x" + std::to_string(canvas.height) +
                        " image");
        if (r.mask.size() != r.placement.size())
            throw Error(where + ": the mask is not the size of the placement");
        if (cv::countNonZero(r.mask) == 0)
            throw Error(where + ": the mask is empty");
        if (r.muscles.empty() || r.muscles.size() != r.states.size())
            throw Error(where + ": needs one state count per muscle");
        std::set<std::pair<int, int>> seen;
        for (const auto& s : r.samples) {
            if (!seen.insert({s.muscle, s.state}).second)
                throw Error(where + ", muscle " + std::to_string(s.muscle) + " state " + std::to_string(s.state) +
                            ": two samples");
            if (s.state < 1 || s.state > r.statesOf(s.muscle))
                throw Error(where + ", muscle " + std::to_string(s.muscle) + ": state " + std::to_string(s.state) +
                            " is not one of the region's states");
        }
        for (std::size_t i = 0; i < r.muscles.size(); ++i) {
            if (r.states[i] < 1)
                throw Error(where + ", muscle " + std::to_string(r.muscles[i]) + ": needs at least one state");
            for (int k = 1; k <= r.states[i]; ++k) {
                const StateSample* s = r.sample(r.muscles[i], k);
                const std::string state = where + ", muscle " + std::to_string(r.muscles[i]) + " state " +
                                          std::to_string(k);
                if (!s)
                    throw Error(state + ": no sample");
                if (s->image.type() != CV_8UC4 || s->image.size() != r.placement.size())
                    throw Error(state + ": the sample must be a BGRA image of the placement's size " +
                                std::to_string(r.placement.width) + "x" + std::to_string(r.placement.height));
            }
        }
    }
    validateMouthShapes(c);
}

namespace {
constexpr EnumNames<SampleProvenance::Kind, 3> kProvenanceKinds{{{SampleProvenance::Kind::File, "file"},
                                                                 {SampleProvenance::Kind::Clip, "clip"},
                                                                 {SampleProvenance::Kind::Generated, "generated"}}};
} // namespace

const char* provenanceKindName(SampleProvenance::Kind kind) { return enumName(kProvenanceKinds, kind); }

bool provenanceKindFromName(const std::string& name, SampleProvenance::Kind& kind)
{
    const auto k = findEnum(kProvenanceKinds, name);
    if (k)
        kind = *k;
    return k.has_value();
}

} // namespace coart
