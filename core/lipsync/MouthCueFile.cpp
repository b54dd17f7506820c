#include "core/lipsync/MouthCueFile.h"

#include "core/Error.h"
#include "core/io/JsonFields.h"
#include "core/io/TextFile.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace coart {

namespace {

// Rhubarb's formatDuration: seconds, fixed two decimals.
std::string seconds(double t)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", std::round(t * 100) / 100 + 0.0); // + 0.0: no "-0.00"
    return text;
}

MouthShape shapeAt(const std::string& value, const std::string& where)
{
    if (value.size() != 1)
        throw Error(where + ": \"" + value + "\" is not a mouth shape (A-H or X)");
    try {
        return shapeFromLetter(value[0]);
    } catch (const Error& e) {
        throw Error(where + ": " + e.what());
    }
}

// A cue list read from a file must be usable as a track: times finite, ascending, each cue non-empty.
void checkTrack(const MouthCueTrack& cues, const std::string& file)
{
    for (size_t i = 0; i < cues.size(); ++i) {
        const MouthCue& c = cues[i];
        if (!std::isfinite(c.start) || !std::isfinite(c.end) || c.start < 0 || c.end <= c.start ||
            (i > 0 && c.start < cues[i - 1].end - 1e-9))
            throw Error(file + ": cue " + std::to_string(i + 1) + " (" + seconds(c.start) + "-" + seconds(c.end) +
                        " s) is not after the one before it, or is empty");
    }
}

MouthCueTrack readJson(const std::string& text, const std::string& file)
{
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw Error(file + ": not JSON (" + e.what() + ")");
    }
    MouthCueTrack cues;
    const nlohmann::json& list = jsonArray(j, "mouthCues", file, false);
    for (size_t i = 0; i < list.size(); ++i) {
        const std::string where = file + ": mouthCues[" + std::to_string(i) + "]";
        cues.push_back({jsonField<double>(list[i], "start", where), jsonField<double>(list[i], "end", where),
                        shapeAt(jsonField<std::string>(list[i], "value", where), where)});
    }
    return cues;
}

MouthCueTrack readTsv(const std::string& text, const std::string& file)
{
    // start<TAB>value lines; each cue ends where the next starts, and the last line only closes the track.
    std::vector<std::pair<double, MouthShape>> starts;
    std::istringstream in(text);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.empty())
            continue;
        const std::string where = file + ": line " + std::to_string(number);
        const auto tab = line.find('\t');
        if (tab == std::string::npos)
            throw Error(where + ": expected \"start<TAB>shape\"");
        size_t used = 0;
        double t = 0;
        try {
            t = std::stod(line.substr(0, tab), &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != tab)
            throw Error(where + ": \"" + line.substr(0, tab) + "\" is not a time in seconds");
        starts.emplace_back(t, shapeAt(line.substr(tab + 1), where));
    }
    MouthCueTrack cues;
    for (size_t i = 0; i + 1 < starts.size(); ++i)
        cues.push_back({starts[i].first, starts[i + 1].first, starts[i].second});
    return cues;
}

} // namespace

std::string mouthCueFormat(const std::filesystem::path& path)
{
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".json" || ext == ".tsv")
        return ext.substr(1);
    throw Error(path.string() + ": unknown mouth-cue format \"" + ext + "\" (use .json or .tsv, Rhubarb's formats)");
}

std::string mouthCuesJson(const MouthCueTrack& cues, const MouthCueMetadata& metadata)
{
    // Rhubarb's layout, one cue a line, so diffs of two takes' cues stay readable.
    std::string out = "{\n  \"metadata\": {\n    \"soundFile\": " + nlohmann::json(metadata.soundFile).dump() +
                      ",\n    \"duration\": " + seconds(metadata.duration) + "\n  },\n  \"mouthCues\": [\n";
    for (size_t i = 0; i < cues.size(); ++i)
        out += "    { \"start\": " + seconds(cues[i].start) + ", \"end\": " + seconds(cues[i].end) +
               ", \"value\": \"" + shapeLetter(cues[i].shape) + "\" }" + (i + 1 < cues.size() ? "," : "") + "\n";
    return out + "  ]\n}\n";
}

std::string mouthCuesTsv(const MouthCueTrack& cues, double duration)
{
    std::string out;
    for (const MouthCue& c : cues)
        out += seconds(c.start) + "\t" + shapeLetter(c.shape) + "\n";
    return out + seconds(cues.empty() ? duration : cues.back().end) + "\tX\n";
}

void writeMouthCueFile(const std::filesystem::path& path, const MouthCueTrack& cues, const MouthCueMetadata& metadata)
{
    const std::string format = mouthCueFormat(path);
    writeTextFileAtomic(path, format == "json" ? mouthCuesJson(cues, metadata) : mouthCuesTsv(cues, metadata.duration),
                        "mouth cues");
}

MouthCueTrack readMouthCueFile(const std::filesystem::path& path)
{
    const std::string format = mouthCueFormat(path);
    const std::string text = readTextFile(path, "mouth cues");
    MouthCueTrack cues = format == "json" ? readJson(text, path.string()) : readTsv(text, path.string());
    checkTrack(cues, path.string());
    return cues;
}

} // namespace coart
