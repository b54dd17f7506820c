#include "core/analyze/Curves.h"

#include "core/Error.h"
#include "core/io/Csv.h"
#include "core/io/TextFile.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace coart {

namespace {

std::string entryName(const std::vector<std::vector<std::string>>& entries, std::size_t region, int entry)
{
    if (entry < 0)
        return "neutral";
    if (region < entries.size() && static_cast<std::size_t>(entry) < entries[region].size())
        return entries[region][static_cast<std::size_t>(entry)];
    return std::to_string(entry);
}

} // namespace

std::vector<std::vector<std::string>> entryNames(const ActorModel& model)
{
    std::vector<std::vector<std::string>> names;
    for (const auto& r : model.regions) {
        names.emplace_back();
        for (const auto& e : r.entries)
            names.back().push_back(e.name);
    }
    return names;
}

std::string curvesToCsv(const FaceTemplate& t, const std::vector<std::vector<std::string>>& entries,
                        const std::vector<CurveFrame>& frames)
{
    std::ostringstream out;
    const bool cues = std::any_of(frames.begin(), frames.end(), [](const CurveFrame& f) { return f.mouthCue.has_value(); });
    out << "frame,time,found";
    for (const auto& m : t.muscles)
        out << ',' << csvCell(m.name);
    for (const auto& r : t.regions)
        out << ',' << csvCell(r.name + ".entry") << ',' << csvCell(r.name + ".state") << ','
            << csvCell(r.name + ".confidence");
    if (cues)
        out << ",mouth_cue";
    out << '\n' << std::fixed;
    for (const auto& f : frames) {
        out << f.frame << ',' << std::setprecision(4) << f.time << ',' << (f.analysis.found ? 1 : 0);
        out << std::setprecision(5);
        for (double v : f.analysis.levels)
            out << ',' << v;
        for (std::size_t j = 0; j < f.analysis.regions.size(); ++j) {
            const RegionState& s = f.analysis.regions[j];
            out << ',' << csvCell(entryName(entries, j, s.entry)) << ',' << s.state << ',' << s.confidence;
        }
        if (cues)
            out << ',' << shapeLetter(f.mouthCue.value_or(MouthShape::X));
        out << '\n';
    }
    return out.str();
}

nlohmann::json curvesToJson(const FaceTemplate& t, const std::vector<std::vector<std::string>>& entries,
                            const std::vector<CurveFrame>& frames)
{
    nlohmann::json j;
    j["format"] = "coart-curves";
    j["version"] = 1;
    j["muscles"] = nlohmann::json::array();
    for (const auto& m : t.muscles)
        j["muscles"].push_back(m.name);
    j["regions"] = nlohmann::json::array();
    for (const auto& r : t.regions)
        j["regions"].push_back(r.name);
    j["frames"] = nlohmann::json::array();
    for (const auto& f : frames) {
        nlohmann::json regions = nlohmann::json::array();
        for (std::size_t r = 0; r < f.analysis.regions.size(); ++r) {
            const RegionState& s = f.analysis.regions[r];
            regions.push_back({{"entry", entryName(entries, r, s.entry)},
                               {"state", s.state},
                               {"level", s.level},
                               {"confidence", s.confidence}});
        }
        j["frames"].push_back({{"frame", f.frame},
                               {"time", f.time},
                               {"found", f.analysis.found},
                               {"levels", f.analysis.levels},
                               {"regions", regions}});
        if (f.mouthCue)
            j["frames"].back()["mouth_cue"] = std::string(1, shapeLetter(*f.mouthCue));
    }
    return j;
}

void writeCurvesFile(const std::filesystem::path& path, const FaceTemplate& t,
                     const std::vector<std::vector<std::string>>& entries, const std::vector<CurveFrame>& frames)
{
    const std::string ext = path.extension().string();
    std::string text;
    if (ext == ".csv")
        text = curvesToCsv(t, entries, frames);
    else if (ext == ".json")
        text = curvesToJson(t, entries, frames).dump(1) + "\n";
    else
        throw Error(path.string() + ": curves must be written as .csv or .json");
    // Atomic, so a failed write never leaves a half-written file where a previous good one was.
    writeTextFileAtomic(path, text, "the curves file");
}

} // namespace coart
