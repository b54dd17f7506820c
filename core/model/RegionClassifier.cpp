#include "core/model/RegionClassifier.h"

#include "core/Error.h"
#include "core/io/EnumNames.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coart {

namespace {
constexpr EnumNames<LevelRule, 2> kLevelRules{{{LevelRule::Nearest, "nearest"}, {LevelRule::Cosine, "cosine"}}};
} // namespace

const char* levelRuleName(LevelRule rule) { return enumName(kLevelRules, rule); }

LevelRule levelRuleFromName(const std::string& name) { return enumFromName(kLevelRules, name, "level rule"); }

namespace {

/// The state n of `e` whose training coordinates ĉ_n = norms_n Φ(n) lie nearest ĉ in pixel units:
/// ‖B (ĉ − ĉ_n)‖² = ĉᵀGĉ − 2 ĉᵀG ĉ_n + ĉ_nᵀG ĉ_n, the first term the same for all n.
int nearestState(const RegionModel& model, const SignatureEntry& e, const Eigen::VectorXd& c)
{
    const Eigen::VectorXd Gc = model.gram * c;
    int best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (Eigen::Index n = 0; n < e.phi.cols(); ++n) {
        const double r = e.norms[n];
        const double d = -2 * r * e.phi.col(n).dot(Gc) + r * r * e.phi.col(n).dot(model.gram * e.phi.col(n));
        if (d < bestDistance) {
            bestDistance = d;
            best = static_cast<int>(n);
        }
    }
    return best;
}

} // namespace

RegionState classifyRegion(const RegionModel& model, const Eigen::Ref<const Eigen::VectorXd>& x, LevelRule rule,
                           double gateScale)
{
    if (x.size() != model.dimension())
        throw Error("region \"" + model.region + "\": sample has " + std::to_string(x.size()) +
                    " values, the model expects " + std::to_string(model.dimension()));
    if (!x.allFinite())
        throw Error("region \"" + model.region + "\": sample contains NaN or Inf");

    RegionState s;
    if (!model.trained())
        return s; // neutral, confidence 0: the session did not train this region, so nothing is measured
    const Eigen::VectorXd c = model.M * (x - model.neutralMean);
    const double norm = c.norm();
    if (!(norm > 0)) {
        s.confidence = 1.0;
        return s;
    }
    const Eigen::VectorXd sigma = c / norm;

    double best = -2, second = -2;
    int bestEntry = -1, bestState = -1;
    for (std::size_t i = 0; i < model.entries.size(); ++i) {
        const auto& e = model.entries[i];
        Eigen::Index omega = 0;
        const double alpha = (e.phi.transpose() * sigma).maxCoeff(&omega); // eqs 3–4
        if (alpha > best) {
            second = best;
            best = alpha;
            bestEntry = static_cast<int>(i);
            bestState = static_cast<int>(omega);
        } else if (alpha > second) {
            second = alpha;
        }
    }
    // The gate statistic ‖ĉ‖ α: how far ĉ reaches along the best-matching signature (gateStatistic()).
    s.energy = std::max(0.0, norm * best);
    const double tau = model.gate.threshold * gateScale;
    if (s.energy <= tau) {
        s.confidence = tau > 0 ? 1.0 - s.energy / tau : 1.0;
        return s;
    }
    s.entry = bestEntry;
    s.state = bestState;
    const auto& winner = model.entries[static_cast<std::size_t>(s.entry)];
    if (rule == LevelRule::Nearest && winner.norms.size() == winner.phi.cols())
        s.state = nearestState(model, winner, c);
    s.level = winner.levels[s.state];
    s.score = best;
    // Near the gate the direction of ĉ is mostly noise; a close runner-up means the muscle is ambiguous.
    const double gateMargin = tau > 0 ? std::min(1.0, (s.energy - tau) / tau) : 1.0;
    const double separation = model.entries.size() > 1 ? std::clamp((best - second) * 4.0, 0.0, 1.0) : 1.0;
    s.confidence = std::clamp(best, 0.0, 1.0) * gateMargin * (0.5 + 0.5 * separation);
    return s;
}

void applyRegionState(const RegionModel& model, const RegionState& state, std::vector<double>& levels)
{
    for (const auto& e : model.entries)
        for (int m : e.muscles)
            if (m >= 0 && static_cast<std::size_t>(m) < levels.size())
                levels[static_cast<std::size_t>(m)] = 0.0;
    if (state.neutral())
        return;
    for (int m : model.entries[static_cast<std::size_t>(state.entry)].muscles)
        if (m >= 0 && static_cast<std::size_t>(m) < levels.size())
            levels[static_cast<std::size_t>(m)] = state.level;
}

} // namespace coart
