#include "core/model/TemplateJson.h"

#include "core/Error.h"
#include "core/io/JsonFields.h"
#include "core/model/RegionMask.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace coart {

namespace {

constexpr const char* kFormat = "coart-template";
constexpr int kVersion = 1;

using nlohmann::json;

// Muscles may be named by index or by name.
std::vector<int> readMuscleList(const json& list, const FaceTemplate& t, const std::string& owner)
{
    if (!list.is_array())
        throw Error(owner + ": \"muscles\" must be an array");
    std::vector<int> out;
    for (const auto& m : list) {
        if (m.is_number_integer()) {
            out.push_back(jsonInt(m, owner, "muscles")); // an index beyond int is refused, not wrapped
        } else if (m.is_string()) {
            const int i = t.muscleIndex(m.get<std::string>());
            if (i < 0)
                throw Error(owner + ": unknown muscle \"" + m.get<std::string>() + "\"");
            out.push_back(i);
        } else {
            throw Error(owner + ": a muscle must be an index or a name");
        }
    }
    return out;
}

std::string str(const json& obj, const char* key, const std::string& owner, bool required = true)
{
    if (!obj.contains(key)) {
        if (required)
            throw Error(owner + ": missing \"" + key + "\"");
        return {};
    }
    if (!obj[key].is_string())
        throw Error(owner + ": \"" + key + "\" must be a string");
    return obj[key].get<std::string>();
}

} // namespace

FaceTemplate templateFromJson(const json& j, const std::string& source)
{
    try {
        if (!j.is_object())
            throw Error("not a JSON object");
        if (j.value("format", std::string()) != kFormat)
            throw Error(std::string("not a CoArt template (\"format\" must be \"") + kFormat + "\")");
        const int version = j.value("version", 0);
        if (version < 1 || version > kVersion)
            throw Error("template version " + std::to_string(version) + " is not supported (this build reads 1.." +
                        std::to_string(kVersion) + ")");
        FaceTemplate t;
        t.name = str(j, "name", "template");
        const auto& size = j.at("canonical_size");
        if (!size.is_array() || size.size() != 2 || !size[0].is_number_integer() || !size[1].is_number_integer())
            throw Error("\"canonical_size\" must be [width, height]");
        t.canonicalSize = {jsonInt(size[0], 1, 4096, "template", "canonical_size[0]"),
                           jsonInt(size[1], 1, 4096, "template", "canonical_size[1]")};
        if (t.canonicalSize.width <= 0 || t.canonicalSize.height <= 0 || t.canonicalSize.width > 4096 ||
            t.canonicalSize.height > 4096)
            throw Error("\"canonical_size\" is outside 1..4096");
        for (const auto& m : j.at("muscles")) {
            const std::string owner = "muscle #" + std::to_string(t.muscles.size());
            t.muscles.push_back({str(m, "name", owner), str(m, "effect", owner, false)});
        }
        for (const auto& g : j.at("gestures")) {
            const std::string owner = "gesture #" + std::to_string(t.gestures.size());
            Gesture gesture{str(g, "name", owner), str(g, "instruction", owner, false), {}};
            gesture.muscles = readMuscleList(g.at("muscles"), t, "gesture \"" + gesture.name + "\"");
            t.gestures.push_back(std::move(gesture));
        }
        for (const auto& r : j.at("regions")) {
            const std::string owner = "region #" + std::to_string(t.regions.size());
            Region region;
            region.name = str(r, "name", owner);
            region.muscles = readMuscleList(r.at("muscles"), t, "region \"" + region.name + "\"");
            if (r.contains("mask_runs")) {
                region.mask = decodeMaskRuns(r["mask_runs"].get<std::vector<int>>(), t.canonicalSize);
            } else if (r.contains("polygon")) {
                for (const auto& p : r["polygon"]) {
                    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
                        throw Error("region \"" + region.name + "\": a polygon point must be [x, y]");
                    region.polygon.emplace_back(p[0].get<double>(), p[1].get<double>());
                }
            }
            t.regions.push_back(std::move(region));
        }
        validateTemplate(t);
        return t;
    } catch (const json::exception& e) {
        throw Error(source + ": " + e.what());
    } catch (const Error& e) {
        throw Error(source + ": " + e.what());
    }
}

FaceTemplate readTemplateJson(const std::string& text, const std::string& source)
{
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {
        // Not only parse_error: a number beyond double ("1e3005") is an out_of_range thrown while parsing.
        throw Error(source + ": not valid JSON (" + e.what() + ")");
    }
    return templateFromJson(j, source);
}

FaceTemplate loadTemplateFile(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(path.string() + ": cannot open template file");
    std::ostringstream ss;
    ss << in.rdbuf();
    return readTemplateJson(ss.str(), path.string());
}

json templateToJson(const FaceTemplate& t)
{
    json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    j["name"] = t.name;
    j["canonical_size"] = {t.canonicalSize.width, t.canonicalSize.height};
    j["muscles"] = json::array();
    for (const auto& m : t.muscles)
        j["muscles"].push_back({{"name", m.name}, {"effect", m.effect}});
    j["gestures"] = json::array();
    for (const auto& g : t.gestures)
        j["gestures"].push_back({{"name", g.name}, {"instruction", g.instruction}, {"muscles", g.muscles}});
    j["regions"] = json::array();
    for (const auto& r : t.regions) {
        json region{{"name", r.name}, {"muscles", r.muscles}};
        if (!r.mask.empty()) {
            region["mask_runs"] = encodeMaskRuns(r.mask);
        } else {
            json polygon = json::array();
            for (const auto& p : r.polygon)
                polygon.push_back({p.x, p.y});
            region["polygon"] = polygon;
        }
        j["regions"].push_back(region);
    }
    return j;
}

std::string writeTemplateJson(const FaceTemplate& t) { return templateToJson(t).dump(2); }

} // namespace coart
