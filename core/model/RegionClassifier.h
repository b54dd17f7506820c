#pragma once
// Classifying one region sample into a muscle state (paper §5.1.1, eqs 2–4), with the neutral gate and a
// confidence (beyond the paper).
#include "core/model/RegionModel.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace coart {

/// How the winning entry's actuation level is read.
enum class LevelRule {
    /// Default (beyond the paper): the entry's training state nearest ĉ, ‖B (ĉ − ĉ_n)‖ with ĉ_n = norms_n Φ(n),
    /// so magnitude counts as well as direction. A muscle's states point almost the same way at every level (its
    /// appearance change grows about linearly), so neighbouring states differ in cosine by less than the noise,
    /// while their lengths differ by the level. Needs the model's signature norms; without them, Cosine.
    Nearest,
    Cosine, ///< the paper's rule (eqs 3–4): the state ω of maximum cosine σ·Φ(ω)
};
const char* levelRuleName(LevelRule rule);          ///< "nearest" / "cosine"
LevelRule levelRuleFromName(const std::string& name); ///< throws coart::Error otherwise

/// The state of one region in one frame.
struct RegionState {
    int entry = -1;        ///< the winning entry c (a muscle or pseudo-muscle), -1 when neutral
    int state = -1;        ///< ω_c, index into that entry's signature set, -1 when neutral
    double level = 0;      ///< actuation level v_c in [0,1]
    double score = 0;      ///< α_c, the cosine σ·Φ_c(ω_c) in [−1, 1]
    double confidence = 0; ///< [0,1]: how sure the region is of its state (neutral or not)
    double energy = 0;     ///< the gate statistic ‖ĉ‖ α_c: ĉ's reach along its best-matching signature
    bool neutral() const { return entry < 0; }
};

/// x: the region sample (d values, not centred). Throws coart::Error on a wrong length or NaN/Inf.
///
/// ĉ = M (x − μ) (eq. 2 via eq. 5); σ = ĉ/‖ĉ‖, for each entry ω_i = argmax_n σ·Φ_i(n) (eq. 3) and α_i its score
/// (eq. 4); the entry c = argmax_i α_i wins alone (the paper's single active muscle) — unless the gate statistic
/// ‖ĉ‖ α_c is at or below the neutral gate, when the region is neutral. Its state, and so its level
/// v_c = levels_c[state], is ω_c (LevelRule::Cosine) or the nearest training state (LevelRule::Nearest); score
/// stays α_c. Confidence: the winner's score, scaled down near the gate and when the runner-up scores nearly as well.
/// gateScale multiplies the region's gate τ (FrameAnalyzer lowers it for a gesture partner of an active muscle).
RegionState classifyRegion(const RegionModel& model, const Eigen::Ref<const Eigen::VectorXd>& x,
                           LevelRule rule = LevelRule::Nearest, double gateScale = 1.0);

/// Writes a region's state into a muscle vector: every muscle of the winning entry gets its level; the region's
/// other muscles are set to 0.
void applyRegionState(const RegionModel& model, const RegionState& state, std::vector<double>& muscleLevels);

} // namespace coart
