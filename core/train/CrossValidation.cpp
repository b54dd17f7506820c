#include "core/train/CrossValidation.h"

#include "core/model/ActivityLevels.h"
#include "core/model/RegionClassifier.h"

#include <cmath>
#include <cstdlib>
#include <map>

namespace coart {

namespace {

using nlohmann::json;

bool heldOutIn(Eigen::Index t, Eigen::Index n, int fold, int folds, FoldScheme scheme)
{
    if (n < 3) // too few to spare one: always trained on
        return false;
    return scheme == FoldScheme::Interleaved ? t % folds == fold : t * folds / n == fold;
}

// The columns of `m` not held out in `fold`; the held-out ones appended to `held`.
Eigen::MatrixXd split(const Eigen::MatrixXd& m, int fold, int folds, FoldScheme scheme, std::vector<Eigen::Index>* kept,
                      std::vector<Eigen::Index>& held)
{
    std::vector<Eigen::Index> keep;
    for (Eigen::Index t = 0; t < m.cols(); ++t)
        (heldOutIn(t, m.cols(), fold, folds, scheme) ? held : keep).push_back(t);
    Eigen::MatrixXd out(m.rows(), static_cast<Eigen::Index>(keep.size()));
    for (std::size_t i = 0; i < keep.size(); ++i)
        out.col(static_cast<Eigen::Index>(i)) = m.col(keep[i]);
    if (kept)
        *kept = keep;
    return out;
}

struct Tally {
    int heldOut = 0, active = 0, right = 0;
    double error = 0;
};

json figures(const Tally& t)
{
    return {{"accuracy", t.active ? double(t.right) / t.active : 0.0},
            {"active", t.active},
            {"actuation_mae", t.heldOut ? t.error / t.heldOut : 0.0},
            {"held_out", t.heldOut}};
}

} // namespace

json crossValidate(const RegionTrainingSet& set, const BasisOptions& basis, int folds, FoldScheme scheme)
{
    std::map<std::string, Tally> perEntry;
    Tally all;
    int neutralHeld = 0, neutralRight = 0;
    for (int f = 0; f < folds; ++f) {
        RegionTrainingSet train = set;
        struct HeldOut {
            std::size_t entry;
            Eigen::Index column;
            double level;
        };
        std::vector<HeldOut> held;
        for (std::size_t e = 0; e < set.entries.size(); ++e) {
            const auto& src = set.entries[e];
            const Eigen::Index n = src.samples.cols();
            const auto level = [&](Eigen::Index t) { return src.levels.size() ? src.levels[t] : (t + 1.0) / double(n); };
            std::vector<Eigen::Index> keep, out;
            train.entries[e].samples = split(src.samples, f, folds, scheme, &keep, out);
            train.entries[e].levels.resize(static_cast<Eigen::Index>(keep.size()));
            for (std::size_t i = 0; i < keep.size(); ++i)
                train.entries[e].levels[static_cast<Eigen::Index>(i)] = level(keep[i]);
            for (Eigen::Index t : out)
                held.push_back({e, t, level(t)});
        }
        std::vector<Eigen::Index> neutralOut;
        train.neutral = split(set.neutral, f, folds, scheme, nullptr, neutralOut);
        if (held.empty() && neutralOut.empty())
            continue;
        const RegionModel model = trainRegion(train, basis);
        for (const HeldOut& h : held) {
            const auto& entry = set.entries[h.entry];
            const RegionState s = classifyRegion(model, entry.samples.col(h.column));
            const bool ok = s.entry >= 0 && model.entries[static_cast<std::size_t>(s.entry)].muscles == entry.muscles;
            for (Tally* t : {&perEntry[entry.name], &all}) {
                ++t->heldOut;
                t->error += std::abs((ok ? s.level : 0.0) - h.level);
                if (h.level >= kActiveLevel) {
                    ++t->active;
                    t->right += ok;
                }
            }
        }
        for (Eigen::Index t : neutralOut) {
            const RegionState s = classifyRegion(model, set.neutral.col(t));
            ++neutralHeld;
            neutralRight += s.neutral() || s.level < kPredictedNeutralLevel;
        }
    }
    json j = figures(all);
    j["neutral_accuracy"] = neutralHeld ? double(neutralRight) / neutralHeld : 1.0;
    j["neutral_held_out"] = neutralHeld;
    j["folds"] = folds;
    j["scheme"] = scheme == FoldScheme::Interleaved ? "interleaved" : "blocks";
    json per = json::object();
    for (const auto& [name, t] : perEntry)
        per[name] = figures(t);
    j["per_entry"] = per;
    return j;
}

json summariseCrossValidation(const json& regions, const std::string& key)
{
    double heldOut = 0, active = 0, right = 0, error = 0, neutral = 0, neutralRight = 0;
    bool any = false;
    for (const auto& r : regions) {
        if (!r.contains(key))
            continue;
        any = true;
        const json& cv = r[key];
        const double h = cv["held_out"].get<double>(), a = cv.value("active", 0.0), n = cv.value("neutral_held_out", 0.0);
        heldOut += h;
        active += a;
        right += a * cv["accuracy"].get<double>();
        error += h * cv["actuation_mae"].get<double>();
        neutral += n;
        neutralRight += n * cv.value("neutral_accuracy", 1.0);
    }
    if (!any)
        return nullptr;
    return {{"held_out", heldOut},
            {"active", active},
            {"accuracy", active > 0 ? right / active : 0.0},
            {"actuation_mae", heldOut > 0 ? error / heldOut : 0.0},
            {"neutral_held_out", neutral},
            {"neutral_accuracy", neutral > 0 ? neutralRight / neutral : 1.0}};
}

} // namespace coart
