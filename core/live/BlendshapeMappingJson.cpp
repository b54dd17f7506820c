#include "core/live/BlendshapeMappingJson.h"

#include "core/Error.h"
#include "core/io/JsonFields.h"
#include "core/io/TextFile.h"

#include <nlohmann/json.hpp>

namespace coart {

namespace {

constexpr const char* kFormat = "coart-blendshape-mapping";
constexpr int kVersion = 1;

// ordered_json keeps the file's order of muscles, which fixes the order blendshapes are sent in.
using Json = nlohmann::ordered_json;

BlendshapeTarget readTarget(const Json& j, const std::string& owner)
{
    if (!j.is_object())
        throw Error(owner + ": each entry must be an object {\"blendshape\": NAME, \"weight\": NUMBER}");
    BlendshapeTarget target;
    for (const auto& [key, value] : j.items()) {
        if (key == "blendshape") {
            if (!value.is_string())
                throw Error(owner + ": \"blendshape\" must be a string");
            target.blendshape = value.get<std::string>();
        } else if (key == "weight") {
            if (!value.is_number())
                throw Error(owner + ": \"weight\" must be a number");
            target.weight = value.get<double>();
        } else {
            // A misspelt "weight" would otherwise silently become 1.
            throw Error(owner + ": unknown key \"" + key + "\" (expected \"blendshape\" and \"weight\")");
        }
    }
    if (!j.contains("blendshape"))
        throw Error(owner + ": missing \"blendshape\"");
    return target;
}

} // namespace

BlendshapeMapping readBlendshapeMappingJson(const std::string& text, const FaceTemplate& t, const std::string& source)
{
    Json j;
    try {
        j = Json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        // Not only parse_error: a number beyond double ("1e3005") is an out_of_range thrown while parsing.
        throw Error(source + ": not valid JSON (" + e.what() + ")");
    }
    if (!j.is_object())
        throw Error(source + ": not a JSON object");
    if (!jsonTagIs(j, "format", kFormat))
        throw Error(source + ": not a blendshape mapping (\"format\" must be \"" + kFormat + "\")");
    if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<std::int64_t>() != kVersion)
        throw Error(source + ": unsupported blendshape mapping version (this build reads version " +
                    std::to_string(kVersion) + ")");
    if (!j.contains("muscles") || !j["muscles"].is_object())
        throw Error(source + ": \"muscles\" must be an object: muscle name → list of {blendshape, weight}");
    BlendshapeMapping mapping;
    for (const auto& [muscle, list] : j["muscles"].items()) {
        const std::string owner = source + ": muscle \"" + muscle + "\"";
        if (!list.is_array())
            throw Error(owner + ": must be a list of {\"blendshape\": NAME, \"weight\": NUMBER}");
        MuscleBlendshapes m{muscle, {}};
        for (std::size_t i = 0; i < list.size(); ++i)
            m.targets.push_back(readTarget(list[i], owner + " entry " + std::to_string(i + 1)));
        mapping.muscles.push_back(std::move(m));
    }
    validateBlendshapeMapping(mapping, t, source);
    return mapping;
}

BlendshapeMapping loadBlendshapeMappingFile(const std::filesystem::path& path, const FaceTemplate& t)
{
    return readBlendshapeMappingJson(readTextFile(path, "blendshape mapping"), t, path.string());
}

std::string writeBlendshapeMappingJson(const BlendshapeMapping& mapping, const std::string& templateName)
{
    Json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    j["template"] = templateName;
    j["muscles"] = Json::object();
    for (const auto& m : mapping.muscles) {
        Json list = Json::array();
        for (const auto& target : m.targets)
            list.push_back({{"blendshape", target.blendshape}, {"weight", target.weight}});
        j["muscles"][m.muscle] = std::move(list);
    }
    return j.dump(2) + "\n";
}

void saveBlendshapeMappingFile(const std::filesystem::path& path, const BlendshapeMapping& mapping,
                               const std::string& templateName)
{
    writeTextFileAtomic(path, writeBlendshapeMappingJson(mapping, templateName), "blendshape mapping");
}

} // namespace coart
