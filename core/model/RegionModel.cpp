#include "core/model/RegionModel.h"

#include "core/Error.h"
#include "core/io/EnumNames.h"

#include <algorithm>

#include <cmath>

namespace coart {

namespace {
constexpr EnumNames<BasisKind, 2> kBasisKinds{{{BasisKind::Ica, "ica"}, {BasisKind::Pca, "pca"}}};
} // namespace

const char* basisKindName(BasisKind kind) { return enumName(kBasisKinds, kind); }

BasisKind basisKindFromName(const std::string& name) { return enumFromName(kBasisKinds, name, "basis"); }

void validateRegionModel(const RegionModel& m)
{
    const std::string who = "region model \"" + m.region + "\": ";
    const auto d = m.neutralMean.size();
    const auto k = m.B.cols();
    if (d == 0)
        throw Error(who + "empty neutral mean");
    // An untrained region (no clip of the session actuated it) has no basis and no entries: always neutral.
    if (k == 0 && !m.entries.empty())
        throw Error(who + "empty basis");
    if (k != 0 && m.entries.empty())
        throw Error(who + "no muscles");
    if (m.B.rows() != d || m.M.rows() != k || m.M.cols() != d || m.gram.rows() != k || m.gram.cols() != k)
        throw Error(who + "matrix shapes disagree (d=" + std::to_string(d) + ", k=" + std::to_string(k) + ")");
    if (!m.neutralMean.allFinite() || !m.B.allFinite() || !m.M.allFinite() || !m.gram.allFinite())
        throw Error(who + "non-finite values in the basis");
    if (!std::isfinite(m.gate.threshold) || m.gate.threshold < 0)
        throw Error(who + "bad neutral gate");
    for (const auto& e : m.entries) {
        const std::string ewho = who + "entry \"" + e.name + "\": ";
        if (e.muscles.empty())
            throw Error(ewho + "no muscles");
        if (e.phi.rows() != k || e.phi.cols() == 0 || e.levels.size() != e.phi.cols())
            throw Error(ewho + "signature set has the wrong shape");
        if (e.norms.size() != 0 && (e.norms.size() != e.phi.cols() || !e.norms.allFinite() || (e.norms.array() <= 0).any()))
            throw Error(ewho + "bad signature norms");
        if (!e.phi.allFinite() || !e.levels.allFinite())
            throw Error(ewho + "non-finite signatures");
        for (Eigen::Index n = 0; n < e.phi.cols(); ++n)
            if (std::abs(e.phi.col(n).norm() - 1.0) > 1e-6)
                throw Error(ewho + "signature " + std::to_string(n) + " is not unit length");
        for (Eigen::Index n = 0; n < e.levels.size(); ++n)
            if (e.levels[n] < 0 || e.levels[n] > 1 + 1e-9)
                throw Error(ewho + "level outside [0,1]");
    }
}

double gateStatistic(const RegionModel& model, const Eigen::Ref<const Eigen::VectorXd>& c)
{
    double best = 0;
    for (const auto& e : model.entries)
        best = std::max(best, (e.phi.transpose() * c).maxCoeff());
    return best;
}

} // namespace coart
