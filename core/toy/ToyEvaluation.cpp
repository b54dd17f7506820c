#include "core/toy/ToyEvaluation.h"

#include "core/model/RegionClassifier.h"
#include "core/synth/ToyRegion.h"

#include <cmath>

namespace coart {

RegionTrainingSet makeToyTrainingSet(const ToyRegion& region, int neutralFrames, int framesPerGesture, double noise,
                                     std::mt19937_64& rng, int muscles)
{
    RegionTrainingSet set;
    set.region = "toy";
    set.neutral.resize(region.dimension(), neutralFrames);
    const std::vector<double> relaxed(static_cast<std::size_t>(region.muscles()), 0.0);
    for (int t = 0; t < neutralFrames; ++t)
        set.neutral.col(t) = region.sample(relaxed, noise, rng);
    const int count = muscles < 0 ? region.muscles() : muscles;
    for (int m = 0; m < count; ++m)
        set.entries.push_back({"m" + std::to_string(m), {m}, region.gesture(m, framesPerGesture, noise, rng), {}});
    return set;
}

ToyEvaluationResult evaluateToyClassifier(const ToyEvaluationOptions& o)
{
    const ToyRegion region({o.width, o.height}, o.muscles, o.seed);
    std::mt19937_64 rng(o.seed + 1);

    const RegionTrainingSet set = makeToyTrainingSet(region, o.neutralFrames, o.framesPerGesture, o.trainNoise, rng);
    const std::vector<double> relaxed(static_cast<std::size_t>(o.muscles), 0.0);

    ToyEvaluationResult r;
    const RegionModel model = trainRegion(set, o.basis, &r.report);

    for (int m = 0; m < o.muscles; ++m)
        for (int t = 0; t < o.framesPerGesture; ++t) {
            const RegionState s = classifyRegion(model, set.entries[static_cast<std::size_t>(m)].samples.col(t));
            ++r.trainingSamples;
            r.trainingExact += s.entry == m && s.state == t;
        }

    std::uniform_int_distribution<int> pickMuscle(0, o.muscles - 1), pickState(0, o.framesPerGesture - 1);
    double levelError = 0;
    for (int i = 0; i < o.heldOut; ++i) {
        std::vector<double> levels = relaxed;
        if (i % 10 == 0) {
            ++r.heldOutNeutral;
            r.heldOutNeutralRight += classifyRegion(model, region.sample(levels, o.testNoise, rng)).neutral();
            continue;
        }
        const int m = pickMuscle(rng), t = pickState(rng);
        const double level = (t + 1.0) / o.framesPerGesture;
        levels[static_cast<std::size_t>(m)] = level;
        const RegionState s = classifyRegion(model, region.sample(levels, o.testNoise, rng));
        ++r.heldOutActive;
        r.heldOutMuscleRight += s.entry == m;
        r.heldOutStateWithin1 += s.entry == m && std::abs(s.state - t) <= 1;
        levelError += std::abs(s.level - level);
    }
    r.meanLevelError = r.heldOutActive ? levelError / r.heldOutActive : 0;
    return r;
}

} // namespace coart
