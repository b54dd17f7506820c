#pragma once
// Evaluation — predicted muscle curves against ground truth (the synthetic actor's), with the metrics
// `coart eval` reports.
#include "core/model/ActivityLevels.h"
#include "core/model/FaceTemplate.h"

#include <nlohmann/json.hpp>

#include <vector>

namespace coart {

struct RegionMetrics {
    int activePairs = 0, activeRight = 0;   ///< frames where the truth has a muscle >= 0.2 / strongest matched
    int neutralPairs = 0, neutralRight = 0; ///< frames where all true levels < 0.05 / all predicted < 0.1
    double mae = 0;                         ///< mean |predicted − true| over the region's muscles and frames
};

/// Frame x region pairs where the truth has two or more of the region's muscles >= kActiveLevel at once: what the
/// paper's single-muscle rule cannot represent and the separation mode tries to (issue: "the separation mode's
/// numbers on co-articulated frames").
struct CoarticulationMetrics {
    int pairs = 0;
    double mae = 0;     ///< mean |predicted − true| over those pairs' region muscles
    int bothFound = 0;  ///< pairs where every co-active true muscle is predicted >= kPredictedNeutralLevel
};

struct EvaluationMetrics {
    int frames = 0;
    double actuationMae = 0;          ///< mean |predicted − true| over frames x muscles
    double activeMuscleAccuracy = 0;  ///< over frame x region pairs with a true muscle >= 0.2
    double neutralAccuracy = 0;       ///< over frame x region pairs with every true level < 0.05
    std::vector<double> perMuscleMae;
    std::vector<RegionMetrics> perRegion;
    CoarticulationMetrics coarticulated;
};

/// `predicted` and `truth`: one vector of template-muscle levels per frame, the same number of frames and
/// muscles. Throws coart::Error when they differ or are empty.
EvaluationMetrics evaluateCurves(const FaceTemplate& t, const std::vector<std::vector<double>>& predicted,
                                 const std::vector<std::vector<double>>& truth);

/// The JSON object `coart eval` prints: frames, actuation_mae, active_muscle_accuracy, neutral_accuracy,
/// per_muscle_mae (by muscle name), per_region (by region name), coarticulated {pairs, mae, both_found}.
nlohmann::json evaluationToJson(const FaceTemplate& t, const EvaluationMetrics& m);

} // namespace coart
