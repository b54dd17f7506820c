#include "core/live/BlendshapeMapping.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace coart {

BlendshapeMapping defaultBlendshapeMapping()
{
    // Closest ARKit shape per muscle of defaultTemplate() (FACS action units in brackets). Image-left muscles
    // are on the actor's right, hence the crossed sides. The jaw drives jawOpen and the lips' lower-down shapes;
    // the visemes (mouth shapes of particular sounds) stay with the rig's own lip sync.
    return {{
        {"frontalis-left", {{"browOuterUpRight", 1.0}}},                      // outer brow raiser (AU2)
        {"frontalis-centre", {{"browInnerUp", 1.0}}},                         // inner brow raiser (AU1)
        {"frontalis-right", {{"browOuterUpLeft", 1.0}}},
        {"corrugator-supercilii", {{"browDownLeft", 1.0}, {"browDownRight", 1.0}}}, // brow lowerer (AU4)
        {"orbicularis-oculi-left", {{"eyeSquintRight", 1.0}, {"cheekSquintRight", 0.5}}}, // cheek raiser (AU6)
        {"orbicularis-oculi-right", {{"eyeSquintLeft", 1.0}, {"cheekSquintLeft", 0.5}}},
        {"eyelid-left", {{"eyeBlinkRight", 1.0}}},                            // blink (AU45)
        {"eyelid-right", {{"eyeBlinkLeft", 1.0}}},
        {"levator-labii-superioris",                                           // upper lip raiser, nose (AU9/10)
         {{"noseSneerLeft", 1.0}, {"noseSneerRight", 1.0}, {"mouthUpperUpLeft", 0.5}, {"mouthUpperUpRight", 0.5}}},
        {"zygomaticus-major-left", {{"mouthSmileRight", 1.0}}},               // lip corner puller (AU12)
        {"zygomaticus-major-right", {{"mouthSmileLeft", 1.0}}},
        {"buccinator-left", {{"mouthDimpleRight", 1.0}, {"mouthPressRight", 0.5}}}, // dimpler (AU14)
        {"buccinator-right", {{"mouthDimpleLeft", 1.0}, {"mouthPressLeft", 0.5}}},
        {"depressor-anguli-oris-left", {{"mouthFrownRight", 1.0}}},           // lip corner depressor (AU15)
        {"depressor-anguli-oris-right", {{"mouthFrownLeft", 1.0}}},
        {"mentalis", {{"mouthShrugLower", 1.0}}},                              // chin raiser (AU17)
        {"lips-apart-left", {{"mouthLowerDownRight", 1.0}}},                   // lips part (AU25)
        {"lips-apart-right", {{"mouthLowerDownLeft", 1.0}}},
        {"jaw-drop", {{"jawOpen", 1.0}}},                                      // jaw drop, mouth stretch (AU26/27)
    }};
}

BlendshapeMapping defaultBlendshapeMapping(const FaceTemplate& t)
{
    const BlendshapeMapping defaults = defaultBlendshapeMapping();
    BlendshapeMapping mapping;
    for (const auto& muscle : t.muscles) {
        const auto it = std::find_if(defaults.muscles.begin(), defaults.muscles.end(),
                                     [&](const MuscleBlendshapes& m) { return m.muscle == muscle.name; });
        mapping.muscles.push_back(it != defaults.muscles.end() ? *it : MuscleBlendshapes{muscle.name, {}});
    }
    return mapping;
}

void validateBlendshapeMapping(const BlendshapeMapping& mapping, const FaceTemplate& t, const std::string& source)
{
    std::set<std::string> seen;
    for (const auto& m : mapping.muscles) {
        const std::string owner = source + ": muscle \"" + m.muscle + "\"";
        if (t.muscleIndex(m.muscle) < 0)
            throw Error(owner + " is not in template \"" + t.name + "\"");
        if (!seen.insert(m.muscle).second)
            throw Error(owner + " is listed twice");
        std::set<std::string> shapes;
        for (const auto& target : m.targets) {
            if (target.blendshape.empty())
                throw Error(owner + ": a blendshape name is empty");
            if (!shapes.insert(target.blendshape).second)
                throw Error(owner + ": blendshape \"" + target.blendshape + "\" is listed twice");
            if (!std::isfinite(target.weight) || target.weight < -1 || target.weight > 1)
                throw Error(owner + ": blendshape \"" + target.blendshape + "\" has weight " +
                            std::to_string(target.weight) + ", outside [-1, 1]");
        }
    }
}

BlendshapeEvaluator::BlendshapeEvaluator(const BlendshapeMapping& mapping, const FaceTemplate& t,
                                         const std::string& source)
    : muscleCount_(t.muscles.size())
{
    validateBlendshapeMapping(mapping, t, source);
    for (const auto& m : mapping.muscles) {
        const int muscle = t.muscleIndex(m.muscle);
        for (const auto& target : m.targets) {
            auto it = std::find(names_.begin(), names_.end(), target.blendshape);
            if (it == names_.end()) {
                names_.push_back(target.blendshape);
                terms_.emplace_back();
                it = names_.end() - 1;
            }
            terms_[static_cast<std::size_t>(it - names_.begin())].push_back({muscle, target.weight});
        }
    }
}

std::vector<double> BlendshapeEvaluator::evaluate(const std::vector<double>& levels) const
{
    if (levels.size() != muscleCount_)
        throw Error("blendshape mapping: " + std::to_string(levels.size()) + " muscle levels, the template has " +
                    std::to_string(muscleCount_));
    std::vector<double> values(names_.size(), 0.0);
    for (std::size_t b = 0; b < names_.size(); ++b) {
        double sum = 0;
        for (const Term& term : terms_[b]) {
            const double level = levels[static_cast<std::size_t>(term.muscle)];
            if (std::isfinite(level))
                sum += term.weight * level;
        }
        values[b] = std::clamp(sum, 0.0, 1.0);
    }
    return values;
}

} // namespace coart
