#include "core/analyze/FrameAnalyzer.h"

#include "core/Error.h"
#include "core/io/EnumNames.h"
#include "core/model/RegionMask.h"

namespace coart {

namespace {
constexpr EnumNames<SeparationMode, 2> kModes{{{SeparationMode::Single, "single"}, {SeparationMode::Separate, "separate"}}};
} // namespace

const char* separationModeName(SeparationMode mode) { return enumName(kModes, mode); }

SeparationMode separationModeFromName(const std::string& name) { return enumFromName(kModes, name, "analysis mode"); }

FrameAnalyzer::FrameAnalyzer(ActorModel model, SeparationMode mode, LevelRule level)
    : model_(std::move(model)), mode_(mode), level_(level)
{
    const FaceTemplate& t = model_.faceTemplate;
    if (model_.regions.size() != t.regions.size())
        throw Error("actor \"" + model_.actor + "\": the model has " + std::to_string(model_.regions.size()) +
                    " regions, its template " + std::to_string(t.regions.size()));
    for (std::size_t j = 0; j < t.regions.size(); ++j) {
        const RegionModel& rm = model_.regions[j];
        validateRegionModel(rm);
        samplers_.emplace_back(t.regions[j].name, regionMask(t.regions[j], t.canonicalSize));
        if (samplers_.back().dimension() != rm.dimension())
            throw Error("region \"" + t.regions[j].name + "\": the mask has " +
                        std::to_string(samplers_.back().dimension()) + " pixels, the model " +
                        std::to_string(rm.dimension()));
        for (const auto& e : rm.entries)
            for (int m : e.muscles)
                if (m < 0 || static_cast<std::size_t>(m) >= t.muscles.size())
                    throw Error("region \"" + rm.region + "\": entry \"" + e.name + "\" names unknown muscle " +
                                std::to_string(m));
    }
    validateMouthCalibration(model_.mouthCalibration, static_cast<int>(t.muscles.size()),
                             "actor \"" + model_.actor + "\"");
    partners_.assign(t.muscles.size(), std::vector<bool>(t.muscles.size(), false));
    for (const Gesture& g : t.gestures)
        for (int m : g.muscles)
            for (int n : g.muscles)
                if (m != n && m >= 0 && n >= 0 && static_cast<std::size_t>(m) < t.muscles.size() &&
                    static_cast<std::size_t>(n) < t.muscles.size())
                    partners_[static_cast<std::size_t>(m)][static_cast<std::size_t>(n)] = true;
}

FrameAnalysis FrameAnalyzer::neutral() const
{
    FrameAnalysis a;
    a.levels.assign(model_.faceTemplate.muscles.size(), 0.0);
    a.regions.resize(model_.regions.size());
    for (auto& r : a.regions)
        r.confidence = 1.0;
    return a;
}

FrameAnalysis FrameAnalyzer::analyze(const cv::Mat& normalised) const
{
    FrameAnalysis a = neutral();
    Eigen::VectorXd x;
    std::vector<std::pair<std::size_t, Eigen::VectorXd>> nearGate; // neutral regions a partner may lower
    for (std::size_t j = 0; j < samplers_.size(); ++j) {
        x.resize(samplers_[j].dimension());
        samplers_[j].sample(normalised, x);
        const RegionModel& rm = model_.regions[j];
        if (mode_ == SeparationMode::Single) {
            a.regions[j] = classifyRegion(rm, x, level_);
            applyRegionState(rm, a.regions[j], a.levels);
        } else {
            const SeparatedState s = separateRegion(rm, x);
            a.regions[j] = s.primary;
            applySeparatedState(rm, s, a.levels);
        }
        if (a.regions[j].neutral() && rm.trained() && a.regions[j].energy > kPartnerGate * rm.gate.threshold)
            nearGate.emplace_back(j, x);
    }
    if (!nearGate.empty())
        readPartners(nearGate, a);
    return a;
}

void FrameAnalyzer::readPartners(const std::vector<std::pair<std::size_t, Eigen::VectorXd>>& nearGate,
                                 FrameAnalysis& a) const
{
    // Only what passed its own full gate in the first pass makes a partner, so a lowered reading never lowers
    // another: the partner pass does not chain.
    std::vector<std::size_t> active; // muscles of the regions' winning entries
    for (std::size_t j = 0; j < a.regions.size(); ++j)
        if (!a.regions[j].neutral())
            for (int m : model_.regions[j].entries[static_cast<std::size_t>(a.regions[j].entry)].muscles)
                active.push_back(static_cast<std::size_t>(m));
    if (active.empty())
        return;
    for (const auto& [j, x] : nearGate) {
        const RegionModel& rm = model_.regions[j];
        const RegionState s = classifyRegion(rm, x, level_, kPartnerGate);
        if (s.neutral())
            continue;
        bool partnered = false;
        for (int m : rm.entries[static_cast<std::size_t>(s.entry)].muscles)
            for (std::size_t n : active)
                partnered = partnered || partners_[static_cast<std::size_t>(m)][n];
        if (!partnered)
            continue;
        a.regions[j] = s;
        applyRegionState(rm, s, a.levels);
    }
}

} // namespace coart
