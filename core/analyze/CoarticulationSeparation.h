#pragma once
// Co-articulation separation (beyond the paper, which forces a single active muscle per region and leaves
// separating co-actuated muscles to future work, §5.1.1 and §8): estimate up to two active muscles of a region
// from the pure-muscle training alone, by searching pairs of training states whose signature-space coordinates
// add up to the sample's.
#include "core/model/RegionClassifier.h"

#include <vector>

namespace coart {

struct SeparationOptions {
    /// A pair is chosen over the best single state only when it explains the sample this much better
    /// (residual ratio), so a pure actuation is not split into two.
    double pairImprovement = 0.7;
};

/// One active entry of a separated region.
struct ActiveEntry {
    int entry = -1;
    int state = -1;
    double level = 0;
};

struct SeparatedState {
    RegionState primary;              ///< the strongest entry, as classifyRegion reports it
    std::vector<ActiveEntry> active;  ///< empty when neutral; one or two entries otherwise
    double residual = 0;              ///< ‖B (ĉ − Σ ĉ_n)‖ / ‖B ĉ‖ of the chosen explanation
};

/// Requires a model trained with signature norms (RegionModel entries' `norms`); throws coart::Error otherwise
/// or on a bad sample. Below the neutral gate the result is neutral, as in classifyRegion.
///
/// With ĉ = M (x − μ), every single state n of entry a predicts ĉ_a(n) = norms_a(n) Φ_a(n), and every pair of
/// states of two entries with different muscles predicts ĉ_a(n) + ĉ_b(m) — the additive approximation of
/// co-actuation. The explanation with the smallest residual in pixel units (through Bᵀ B) wins, pairs only when
/// they beat the best single by the improvement factor.
SeparatedState separateRegion(const RegionModel& model, const Eigen::Ref<const Eigen::VectorXd>& x,
                              const SeparationOptions& options = {});

/// Writes a separated region's levels into a muscle vector (the region's other muscles become 0).
void applySeparatedState(const RegionModel& model, const SeparatedState& state, std::vector<double>& muscleLevels);

} // namespace coart
