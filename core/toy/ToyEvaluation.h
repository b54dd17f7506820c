#pragma once
// ToyEvaluation — train and test the region classifier on a generated ToyRegion with known truth: the quickest
// end-to-end check of §5.1 (signature basis → M → Φ → eqs 3–4), used by tests, benchmarks and `coart demo`.
#include "core/train/SignatureBasis.h"

#include <cstdint>
#include <random>

namespace coart {

class ToyRegion;

struct ToyEvaluationOptions {
    int width = 24, height = 24;  ///< region patch size
    int muscles = 3;
    int framesPerGesture = 12;    ///< bounded gesture length (states per muscle)
    int neutralFrames = 30;
    int heldOut = 200;            ///< held-out samples (a tenth of them neutral)
    double trainNoise = 0.01;     ///< noise std of training frames (patch values are around 0.5)
    double testNoise = 0.01;     ///< the same sensor as in training
    std::uint64_t seed = 7;
    BasisOptions basis;
};

struct ToyEvaluationResult {
    RegionTrainingReport report;
    int trainingSamples = 0;
    int trainingExact = 0;     ///< training samples classified as exactly their own muscle and state
    int heldOutActive = 0;
    int heldOutMuscleRight = 0;
    int heldOutStateWithin1 = 0; ///< right muscle and state within ±1
    int heldOutNeutral = 0;
    int heldOutNeutralRight = 0;
    double meanLevelError = 0;   ///< mean |level − true level| over active held-out samples
};

ToyEvaluationResult evaluateToyClassifier(const ToyEvaluationOptions& options);

/// A training set for `region`: `neutralFrames` neutral samples, then one bounded gesture of `framesPerGesture`
/// samples for each of the first `muscles` muscles (all when < 0), named "m0", "m1", …
RegionTrainingSet makeToyTrainingSet(const ToyRegion& region, int neutralFrames, int framesPerGesture,
                                     double noise, std::mt19937_64& rng, int muscles = -1);

} // namespace coart
