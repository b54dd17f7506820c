#include "core/render/StateMapping.h"

#include "core/Error.h"
#include "core/io/EnumNames.h"

#include <algorithm>
#include <cmath>

namespace coart {

namespace {
constexpr EnumNames<BlendMode, 2> kBlendModes{{{BlendMode::Hard, "hard"}, {BlendMode::Linear, "linear"}}};
} // namespace

BlendMode parseBlendMode(const std::string& name) { return enumFromName(kBlendModes, name, "blend mode"); }

StatePosition statePosition(double level, int states)
{
    if (states < 1)
        throw Error("state mapping: a muscle needs at least one state, got " + std::to_string(states));
    const double position = (level > 0.0 ? std::min(level, 1.0) : 0.0) * states; // NaN → 0
    StatePosition p;
    p.lower = std::min(static_cast<int>(std::floor(position)), states);
    p.upper = std::min(p.lower + 1, states);
    p.fraction = p.upper == p.lower ? 0.0 : position - p.lower;
    return p;
}

int nearestState(double level, int states)
{
    const StatePosition p = statePosition(level, states);
    return p.fraction < 0.5 ? p.lower : p.upper;
}

RegionMix regionMix(const CharacterRegion& region, const std::vector<double>& levels, BlendMode mode)
{
    int best = -1;
    double bestLevel = 0.0;
    for (std::size_t i = 0; i < region.muscles.size(); ++i) {
        const int m = region.muscles[i];
        if (m < 0 || static_cast<std::size_t>(m) >= levels.size())
            throw Error("region \"" + region.name + "\": no level for muscle " + std::to_string(m) + " (got " +
                        std::to_string(levels.size()) + " levels)");
        if (levels[static_cast<std::size_t>(m)] > bestLevel) { // first muscle wins ties
            bestLevel = levels[static_cast<std::size_t>(m)];
            best = static_cast<int>(i);
        }
    }
    if (best < 0)
        return {};
    const int muscle = region.muscles[static_cast<std::size_t>(best)];
    const StatePosition p = statePosition(bestLevel, region.states[static_cast<std::size_t>(best)]);
    auto weight = [&](int state, double w) {
        return state == 0 ? StateWeight{-1, 0, w} : StateWeight{muscle, state, w};
    };
    if (mode == BlendMode::Hard) {
        const int s = p.fraction < 0.5 ? p.lower : p.upper;
        return s == 0 ? RegionMix{} : RegionMix{weight(s, 1.0)};
    }
    RegionMix mix; // fraction is < 1 by construction; the lower state may be neutral
    mix.push_back(weight(p.lower, 1.0 - p.fraction));
    if (p.fraction > 0.0)
        mix.push_back(weight(p.upper, p.fraction));
    return mix;
}

std::vector<RegionMix> characterMix(const Character& character, const std::vector<double>& levels, BlendMode mode)
{
    std::vector<RegionMix> mixes;
    mixes.reserve(character.regions.size());
    for (const auto& r : character.regions)
        mixes.push_back(regionMix(r, levels, mode));
    return mixes;
}

} // namespace coart
