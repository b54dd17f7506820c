#pragma once
// CrossValidation — the training report's estimate of how a model will do on a performance it has not seen: each
// region's training set split into folds, a model trained without each fold and its frames classified, scored the
// way `coart eval` scores a performance against its truth (core/model/ActivityLevels.h), so the report's figures
// predict `coart eval`'s.
//
// Why the figures once said 0.5 for a model that `coart eval` put at 0.8-0.9 (issue 27; measured in
// docs/accuracy-and-benchmarks.md, "Cross-validation"): every held-out frame of a gesture ramp counted as a miss
// unless its muscle was found, including the first fifth of the ramp, whose levels (0.04-0.2) the neutral gate
// rightly reads as rest and `coart eval` never counts as active. Now a frame counts for accuracy only from
// kActiveLevel, as in eval, and the neutral clip is held out too, for the neutral accuracy eval also reports.
//
// How the folds are cut:
//   - Interleaved (the default): fold f holds out every F-th frame of each gesture ramp and of the neutral clip.
//     Every actuation level stays represented in training, as in the final model, which is trained on all of
//     them: what is tested is a new frame between trained states, which is what a new performance brings.
//   - Blocks: fold f holds out the contiguous block [f·n/F, (f+1)·n/F) of each ramp, so the last fold removes the
//     peak levels and tests extrapolation past the trained range, which the final model never has to do. With the
//     wizard's short clips (7-10 ramp frames at 15 fps) and 3 folds that costs 8 points of accuracy and half
//     again of level error against eval.
#include "core/train/SignatureBasis.h"

#include <nlohmann/json.hpp>

#include <string>

namespace coart {

enum class FoldScheme { Interleaved, Blocks };

/// `folds` >= 2. JSON, per region and per entry:
///   accuracy        over held-out frames whose true level is >= kActiveLevel: the fraction classified as the
///                   right muscle (`coart eval`'s active-muscle accuracy); lower frames are not counted (neither
///                   are they in eval: a level that small reads as rest);
///   active          how many frames that is;
///   actuation_mae   mean |found level − true level| of the gesture's muscle over all its held-out frames (0 found
///                   when another muscle or rest is read);
///   held_out        every held-out gesture frame;
/// and per region: neutral_accuracy over the held-out neutral frames (read as rest, or below
/// kPredictedNeutralLevel: eval's neutral accuracy) and neutral_held_out.
nlohmann::json crossValidate(const RegionTrainingSet& set, const BasisOptions& basis, int folds,
                             FoldScheme scheme = FoldScheme::Interleaved);

/// The regions' cross-validation reports under `key` ("cross_validation", …) summed into one: each figure weighted
/// by the frames it counts. Null when no region has `key`.
nlohmann::json summariseCrossValidation(const nlohmann::json& regions, const std::string& key);

} // namespace coart
