#include "core/analyze/CoarticulationSeparation.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coart {

namespace {

bool shareMuscle(const SignatureEntry& a, const SignatureEntry& b)
{
    for (int m : a.muscles)
        if (std::find(b.muscles.begin(), b.muscles.end(), m) != b.muscles.end())
            return true;
    return false;
}

} // namespace

SeparatedState separateRegion(const RegionModel& model, const Eigen::Ref<const Eigen::VectorXd>& x,
                              const SeparationOptions& o)
{
    for (const auto& e : model.entries)
        if (e.norms.size() != e.phi.cols())
            throw Error("region \"" + model.region + "\": the model has no signature norms; retrain it to use "
                        "co-articulation separation");
    SeparatedState out;
    out.primary = classifyRegion(model, x); // validates x, applies the neutral gate
    if (out.primary.neutral())
        return out;

    const Eigen::VectorXd c = model.M * (x - model.neutralMean);
    // Training-state coordinates ĉ_a(n) and their pixel-space inner products via the Gram matrix:
    // ‖B(ĉ − p)‖² = ĉᵀGĉ − 2 ĉᵀG p + pᵀG p.
    const Eigen::VectorXd Gc = model.gram * c;
    const double cc = c.dot(Gc);
    struct Coords {
        Eigen::MatrixXd P;   // k x n
        Eigen::VectorXd cGp; // n: ĉᵀ G p_n
        Eigen::MatrixXd GP;  // k x n: G p_n
        Eigen::VectorXd pGp; // n
    };
    std::vector<Coords> coords;
    for (const auto& e : model.entries) {
        Coords k;
        k.P = e.phi * e.norms.asDiagonal();
        k.GP = model.gram * k.P;
        k.cGp = k.GP.transpose() * c;
        k.pGp = (k.P.array() * k.GP.array()).colwise().sum().transpose();
        coords.push_back(std::move(k));
    }

    double best = std::numeric_limits<double>::infinity();
    ActiveEntry bestSingle;
    for (std::size_t a = 0; a < coords.size(); ++a)
        for (Eigen::Index n = 0; n < coords[a].P.cols(); ++n) {
            const double r = cc - 2 * coords[a].cGp[n] + coords[a].pGp[n];
            if (r < best) {
                best = r;
                bestSingle = {static_cast<int>(a), static_cast<int>(n), model.entries[a].levels[n]};
            }
        }
    double bestPair = std::numeric_limits<double>::infinity();
    ActiveEntry pairA, pairB;
    for (std::size_t a = 0; a < coords.size(); ++a)
        for (std::size_t b = a + 1; b < coords.size(); ++b) {
            if (shareMuscle(model.entries[a], model.entries[b]))
                continue;
            // ‖B(ĉ − p − q)‖² = r_p + r_q − ĉᵀGĉ + 2 pᵀG q, for all n, m at once.
            const Eigen::MatrixXd cross = coords[a].P.transpose() * coords[b].GP; // n x m: pᵀ G q
            for (Eigen::Index n = 0; n < cross.rows(); ++n)
                for (Eigen::Index m = 0; m < cross.cols(); ++m) {
                    const double r = cc - 2 * coords[a].cGp[n] - 2 * coords[b].cGp[m] + coords[a].pGp[n] +
                                     coords[b].pGp[m] + 2 * cross(n, m);
                    if (r < bestPair) {
                        bestPair = r;
                        pairA = {static_cast<int>(a), static_cast<int>(n), model.entries[a].levels[n]};
                        pairB = {static_cast<int>(b), static_cast<int>(m), model.entries[b].levels[m]};
                    }
                }
        }
    const double norm = std::sqrt(std::max(cc, 1e-300));
    const double singleResidual = std::sqrt(std::max(best, 0.0)) / norm;
    const double pairResidual = std::sqrt(std::max(bestPair, 0.0)) / norm;
    if (std::isfinite(bestPair) && pairResidual < o.pairImprovement * singleResidual) {
        out.active = {pairA, pairB};
        out.residual = pairResidual;
    } else {
        out.active = {bestSingle};
        out.residual = singleResidual;
    }
    return out;
}

void applySeparatedState(const RegionModel& model, const SeparatedState& state, std::vector<double>& levels)
{
    applyRegionState(model, RegionState{}, levels); // the region's muscles to 0
    for (const auto& a : state.active)
        for (int m : model.entries[static_cast<std::size_t>(a.entry)].muscles)
            if (m >= 0 && static_cast<std::size_t>(m) < levels.size())
                levels[static_cast<std::size_t>(m)] = std::max(levels[static_cast<std::size_t>(m)], a.level);
}

} // namespace coart
