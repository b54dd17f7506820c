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
    }
    return a;
}

} // namespace coart
