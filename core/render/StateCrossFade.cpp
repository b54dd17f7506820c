#include "core/render/StateCrossFade.h"

#include "core/Error.h"

#include <cmath>
#include <map>
#include <utility>

namespace coart {

namespace {

using StateKey = std::pair<int, int>; // (muscle, state); neutral is (-1, 0)

std::map<StateKey, double> weights(const RegionMix& mix)
{
    std::map<StateKey, double> w;
    double total = 0.0;
    for (const auto& s : mix) {
        w[{s.state == 0 ? -1 : s.muscle, s.state}] += s.weight;
        total += s.weight;
    }
    if (total < 1.0)
        w[{-1, 0}] += 1.0 - total; // an empty (or partial) mix is neutral
    return w;
}

RegionMix toMix(const std::map<StateKey, double>& w)
{
    RegionMix mix;
    for (const auto& [key, weight] : w)
        if (weight > 1e-9)
            mix.push_back({key.first, key.second, weight});
    if (mix.size() == 1 && mix.front().state == 0)
        mix.clear(); // pure neutral
    return mix;
}

} // namespace

StateCrossFade::StateCrossFade(int frames) : frames_(frames)
{
    if (frames < 0)
        throw Error("cross-fade: " + std::to_string(frames) + " frames is negative");
}

const std::vector<RegionMix>& StateCrossFade::step(const std::vector<RegionMix>& targets)
{
    if (frames_ <= 1 || shown_.size() != targets.size()) {
        shown_ = targets;
        return shown_;
    }
    const double maxStep = 1.0 / frames_;
    for (std::size_t r = 0; r < targets.size(); ++r) {
        std::map<StateKey, double> current = weights(shown_[r]);
        const std::map<StateKey, double> target = weights(targets[r]);
        for (const auto& [key, w] : target)
            current.try_emplace(key, 0.0);
        // Total variation between the two distributions: the weight that has to move.
        double moving = 0.0;
        for (const auto& [key, w] : current) {
            const auto t = target.find(key);
            moving += std::abs((t == target.end() ? 0.0 : t->second) - w);
        }
        moving /= 2.0;
        const double k = moving <= maxStep ? 1.0 : maxStep / moving;
        for (auto& [key, w] : current) {
            const auto t = target.find(key);
            w += k * ((t == target.end() ? 0.0 : t->second) - w);
        }
        shown_[r] = toMix(current);
    }
    return shown_;
}

} // namespace coart
