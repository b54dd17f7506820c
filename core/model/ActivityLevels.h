#pragma once
// ActivityLevels — when a muscle counts as acting and a region as at rest, in every accuracy figure the project
// reports: `coart eval` against a performance's truth (core/analyze/Evaluation.h) and the training report's
// cross-validation (core/train/CrossValidation.h). One set of thresholds, so the two figures measure the same thing.
namespace coart {

/// A true level at or above this is an actuated muscle (the "active-muscle accuracy" counts these frames).
inline constexpr double kActiveLevel = 0.2;
/// A region whose true levels are all below this is at rest (the "neutral accuracy" counts these frames).
inline constexpr double kTrueNeutralLevel = 0.05;
/// A predicted level below this reads as rest.
inline constexpr double kPredictedNeutralLevel = 0.1;

} // namespace coart
