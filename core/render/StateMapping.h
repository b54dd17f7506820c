#pragma once
// From an actor's muscle levels to a character's region states (paper §6 and §8).
//
// The artist discretises each muscle into n states (state 0 = neutral, state k ≙ level k/n), so the same
// trained actor drives any character and one character can be driven by any actor: the 16 muscle levels are the
// only interface between them. A region shows the state of its most active muscle (the analysis forces a single
// active muscle per region anyway, §5.1.1). Beyond the paper (its §8 asks for it), the two nearest states can be
// blended by the fractional level instead of switching hard.
#include "core/render/Character.h"

#include <vector>

namespace coart {

enum class BlendMode {
    Hard,   ///< the nearest state (flip-book, as the paper)
    Linear, ///< the two nearest states weighted by the fractional level
};

/// "hard" | "linear"; throws coart::Error naming the value otherwise.
BlendMode parseBlendMode(const std::string& name);

/// One state's share of a region's element. State 0 is the neutral face (its muscle is then -1).
struct StateWeight {
    int muscle = -1;
    int state = 0;
    double weight = 1.0;
};

/// A region's element as a weighted sum of its states; weights are positive and add up to 1. Empty = neutral.
using RegionMix = std::vector<StateWeight>;

/// A muscle level's position between states: level·n lies in [lower, upper], `fraction` of the way.
struct StatePosition {
    int lower = 0;
    int upper = 0;
    double fraction = 0.0;
};

/// `level` is clamped to [0,1] (NaN counts as 0); `states` >= 1. Hard mapping = the nearest state, which is
/// lower when fraction < 0.5 and upper otherwise.
StatePosition statePosition(double level, int states);

/// The nearest state of a level (what BlendMode::Hard shows).
int nearestState(double level, int states);

/// The element of one region for the muscle levels (indexed by template muscle; must cover the region's
/// muscles, else coart::Error naming the region).
RegionMix regionMix(const CharacterRegion& region, const std::vector<double>& levels, BlendMode mode);

/// regionMix for every region of the character, in its order.
std::vector<RegionMix> characterMix(const Character& character, const std::vector<double>& levels,
                                    BlendMode mode);

} // namespace coart
