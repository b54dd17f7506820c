#include "core/train/GatedEntries.h"

namespace coart {

std::vector<GatedEntry> gatedEntries(const ActorModel& model)
{
    std::vector<GatedEntry> out;
    if (!model.report.contains("regions"))
        return out;
    for (const auto& r : model.report["regions"])
        for (const auto& e : r.value("entries", nlohmann::json::array())) {
            if (!e.contains("peak_over_gate") || e["peak_over_gate"].get<double>() > 1.0)
                continue;
            out.push_back({r["region"].get<std::string>(), e["entry"].get<std::string>(), e["clip"].get<std::string>(),
                           e["peak_over_gate"].get<double>(),
                           model.mouthCalibration.drivesAll(e.value("muscles", std::vector<int>()))});
        }
    return out;
}

} // namespace coart
