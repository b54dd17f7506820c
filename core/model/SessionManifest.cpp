#include "core/model/SessionManifest.h"

#include "core/Error.h"
#include "core/io/JsonFields.h"
#include "core/io/TextFile.h"

#include <nlohmann/json.hpp>

#include <set>

namespace coart {

namespace {

constexpr const char* kFormat = "coart-session";
constexpr int kVersion = 1;
using nlohmann::json;

const json& need(const json& obj, const char* key, const std::string& owner)
{
    if (!obj.contains(key))
        throw Error(owner + ": missing \"" + key + "\"");
    return obj[key];
}

std::string needString(const json& obj, const char* key, const std::string& owner)
{
    const json& v = need(obj, key, owner);
    if (!v.is_string())
        throw Error(owner + ": \"" + key + "\" must be a string");
    return v.get<std::string>();
}

// Each integer is read in int's range (jsonInt): get<int>() would wrap 4294967312 to 16.
cv::Size readSize(const json& v, const std::string& owner, const char* key)
{
    if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer())
        throw Error(owner + ": \"" + key + "\" must be [width, height]");
    return {jsonInt(v[0], owner, key + std::string("[0]")), jsonInt(v[1], owner, key + std::string("[1]"))};
}

FrameRange readRange(const json& v, const std::string& owner, const char* key)
{
    if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer())
        throw Error(owner + ": \"" + key + "\" must be [first, last] frame indices");
    return {jsonInt(v[0], owner, key + std::string("[0]")), jsonInt(v[1], owner, key + std::string("[1]"))};
}

std::vector<double> readNumbers(const json& v, std::size_t count, const std::string& owner)
{
    if (!v.is_array() || v.size() != count)
        throw Error(owner + " must be an array of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    out.reserve(count);
    for (const auto& x : v) {
        if (!x.is_number())
            throw Error(owner + " must contain only numbers");
        out.push_back(x.get<double>());
    }
    return out;
}

void checkRange(const FrameRange& r, int frames, const std::string& owner, const char* what)
{
    if (r.first < 0 || r.last < r.first || r.last >= frames)
        throw Error(owner + ": " + what + " [" + std::to_string(r.first) + ", " + std::to_string(r.last) +
                    "] is not within the clip's " + std::to_string(frames) + " frames (0.." + std::to_string(frames - 1) + ")");
}

SessionClip readClip(const json& c, const SessionManifest& m, std::size_t index)
{
    std::string owner = "clip #" + std::to_string(index);
    if (!c.is_object())
        throw Error(owner + ": must be an object");
    SessionClip clip;
    clip.name = needString(c, "name", owner);
    owner = "clip \"" + clip.name + "\"";
    clip.gesture = needString(c, "gesture", owner);
    if (c.contains("muscles")) {
        if (!c["muscles"].is_array())
            throw Error(owner + ": \"muscles\" must be an array of muscle names");
        for (const auto& n : c["muscles"]) {
            if (!n.is_string())
                throw Error(owner + ": \"muscles\" must be an array of muscle names");
            clip.muscles.push_back(n.get<std::string>());
        }
    }
    clip.file = needString(c, "file", owner);
    const json& frames = need(c, "frames", owner);
    if (!frames.is_number_integer())
        throw Error(owner + ": \"frames\" must be an integer");
    clip.frames = jsonInt(frames, owner, "frames");
    const json& fps = need(c, "fps", owner);
    if (!fps.is_number())
        throw Error(owner + ": \"fps\" must be a number");
    clip.fps = fps.get<double>();
    clip.size = readSize(need(c, "size", owner), owner, "size");
    if (c.contains("range"))
        clip.range = readRange(c["range"], owner, "range");
    if (c.contains("bounded"))
        clip.bounded = readRange(c["bounded"], owner, "bounded");
    if (c.contains("truth")) {
        const json& t = c["truth"];
        if (!t.is_object())
            throw Error(owner + ": \"truth\" must be an object");
        if (t.contains("levels")) {
            if (!t["levels"].is_array())
                throw Error(owner + ": truth \"levels\" must be an array (one entry per frame)");
            for (std::size_t f = 0; f < t["levels"].size(); ++f)
                clip.levels.push_back(readNumbers(t["levels"][f], m.muscles.size(), owner + ": truth levels of frame " + std::to_string(f)));
        }
        if (t.contains("pose")) {
            if (!t["pose"].is_array())
                throw Error(owner + ": truth \"pose\" must be an array (one entry per frame)");
            for (std::size_t f = 0; f < t["pose"].size(); ++f) {
                const auto p = readNumbers(t["pose"][f], 6, owner + ": truth pose of frame " + std::to_string(f));
                clip.pose.push_back({p[0], p[1], p[2], p[3], p[4], p[5]});
            }
        }
        if (t.contains("gaze")) {
            if (!t["gaze"].is_array())
                throw Error(owner + ": truth \"gaze\" must be an array (one entry per frame)");
            for (std::size_t f = 0; f < t["gaze"].size(); ++f) {
                const auto g = readNumbers(t["gaze"][f], 2, owner + ": truth gaze of frame " + std::to_string(f));
                clip.gaze.emplace_back(g[0], g[1]);
            }
        }
        if (t.contains("transform")) {
            if (!t["transform"].is_array())
                throw Error(owner + ": truth \"transform\" must be an array (one entry per frame)");
            for (std::size_t f = 0; f < t["transform"].size(); ++f) {
                const auto a = readNumbers(t["transform"][f], 6, owner + ": truth transform of frame " + std::to_string(f));
                clip.transform.emplace_back(a[0], a[1], a[2], a[3], a[4], a[5]);
            }
        }
    }
    return clip;
}

json rangeJson(const FrameRange& r) { return json::array({r.first, r.last}); }

} // namespace

int SessionManifest::clipIndex(const std::string& name) const
{
    for (std::size_t i = 0; i < clips.size(); ++i)
        if (clips[i].name == name)
            return static_cast<int>(i);
    return -1;
}

void validateSessionManifest(const SessionManifest& m, const std::string& source)
{
    try {
        if (m.muscles.empty())
            throw Error("\"muscles\" is empty");
        std::set<std::string> muscles;
        for (const auto& n : m.muscles)
            if (n.empty() || !muscles.insert(n).second)
                throw Error("muscle name \"" + n + "\" is empty or repeated");
        if (m.canonicalSize.width <= 0 || m.canonicalSize.height <= 0)
            throw Error("\"canonical_size\" must be positive");
        std::set<std::string> names;
        for (const auto& c : m.clips) {
            const std::string owner = "clip \"" + c.name + "\"";
            if (c.name.empty())
                throw Error("a clip has an empty name");
            if (!names.insert(c.name).second)
                throw Error("duplicate clip name \"" + c.name + "\"");
            if (c.gesture.empty())
                throw Error(owner + ": empty gesture (use \"neutral\" for the neutral clip)");
            for (const auto& n : c.muscles)
                if (!muscles.count(n))
                    throw Error(owner + ": unknown muscle \"" + n + "\"");
            if (c.gesture != "neutral" && c.muscles.empty())
                throw Error(owner + ": gesture \"" + c.gesture + "\" names no muscles");
            const std::filesystem::path file(c.file);
            if (c.file.empty() || file.is_absolute())
                throw Error(owner + ": \"file\" must be a path relative to the manifest");
            for (const auto& part : file)
                if (part == "..")
                    throw Error(owner + ": \"file\" must stay inside the session folder (no \"..\")");
            if (c.frames < 1)
                throw Error(owner + ": \"frames\" must be at least 1");
            if (!(c.fps > 0 && c.fps <= 1000))
                throw Error(owner + ": \"fps\" must be in (0, 1000]");
            if (c.size.width <= 0 || c.size.height <= 0)
                throw Error(owner + ": \"size\" must be positive");
            if (c.range)
                checkRange(*c.range, c.frames, owner, "range");
            if (c.bounded)
                checkRange(*c.bounded, c.frames, owner, "bounded range");
            const auto n = static_cast<std::size_t>(c.frames);
            if (!c.levels.empty() && c.levels.size() != n)
                throw Error(owner + ": truth has levels for " + std::to_string(c.levels.size()) + " frames, the clip has " + std::to_string(n));
            if (!c.pose.empty() && c.pose.size() != n)
                throw Error(owner + ": truth has poses for " + std::to_string(c.pose.size()) + " frames, the clip has " + std::to_string(n));
            if (!c.transform.empty() && c.transform.size() != n)
                throw Error(owner + ": truth has transforms for " + std::to_string(c.transform.size()) + " frames, the clip has " + std::to_string(n));
            if (!c.gaze.empty() && c.gaze.size() != n)
                throw Error(owner + ": truth has gaze for " + std::to_string(c.gaze.size()) + " frames, the clip has " + std::to_string(n));
            for (std::size_t f = 0; f < c.levels.size(); ++f) {
                if (c.levels[f].size() != m.muscles.size())
                    throw Error(owner + ": frame " + std::to_string(f) + " has " + std::to_string(c.levels[f].size()) + " levels, expected " +
                                std::to_string(m.muscles.size()));
                for (std::size_t i = 0; i < c.levels[f].size(); ++i)
                    if (!(c.levels[f][i] >= 0 && c.levels[f][i] <= 1))
                        throw Error(owner + ": frame " + std::to_string(f) + ", muscle \"" + m.muscles[i] + "\": level " +
                                    std::to_string(c.levels[f][i]) + " is outside [0,1]");
            }
            for (std::size_t f = 0; f < c.pose.size(); ++f)
                if (!(c.pose[f].scale > 0))
                    throw Error(owner + ": frame " + std::to_string(f) + ": pose scale must be positive");
        }
    } catch (const Error& e) {
        throw Error(source + ": " + e.what());
    }
}

SessionManifest readSessionManifest(const std::string& text, const std::string& source)
{
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {
        // Not only parse_error: a number beyond double ("1e3005") is an out_of_range thrown while parsing.
        throw Error(source + ": not valid JSON (" + e.what() + ")");
    }
    SessionManifest m;
    try {
        if (!j.is_object())
            throw Error("not a JSON object");
        if (j.value("format", std::string()) != kFormat)
            throw Error(std::string("not a CoArt session manifest (\"format\" must be \"") + kFormat + "\")");
        const json& version = need(j, "version", "manifest");
        if (!version.is_number_integer() || version.get<std::int64_t>() < 1 || version.get<std::int64_t>() > kVersion)
            throw Error("manifest version " + version.dump() + " is not supported (this build reads 1.." + std::to_string(kVersion) + ")");
        m.actor = needString(j, "actor", "manifest");
        if (j.contains("source"))
            m.source = needString(j, "source", "manifest");
        if (j.contains("identity"))
            m.identity = jsonInt(j["identity"], "manifest", "identity");
        m.seed = j.value("seed", 0ull);
        if (j.contains("template"))
            m.templateName = needString(j, "template", "manifest");
        m.markers = j.value("markers", false);
        m.natural = jsonOptional(j, "natural", false, "manifest");
        if (j.contains("canonical_size"))
            m.canonicalSize = readSize(j["canonical_size"], "manifest", "canonical_size");
        const json& muscles = need(j, "muscles", "manifest");
        if (!muscles.is_array())
            throw Error("\"muscles\" must be an array of names");
        for (const auto& n : muscles) {
            if (!n.is_string())
                throw Error("\"muscles\" must be an array of names");
            m.muscles.push_back(n.get<std::string>());
        }
        const json& clips = need(j, "clips", "manifest");
        if (!clips.is_array())
            throw Error("\"clips\" must be an array");
        for (std::size_t i = 0; i < clips.size(); ++i)
            m.clips.push_back(readClip(clips[i], m, i));
    } catch (const json::exception& e) {
        throw Error(source + ": " + e.what());
    } catch (const Error& e) {
        throw Error(source + ": " + e.what());
    }
    validateSessionManifest(m, source);
    return m;
}

SessionManifest loadSessionManifest(const std::filesystem::path& path)
{
    SessionManifest m = readSessionManifest(readTextFile(path, "session manifest"), path.string());
    m.directory = path.parent_path();
    return m;
}

std::string writeSessionManifest(const SessionManifest& m)
{
    json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    j["actor"] = m.actor;
    j["source"] = m.source;
    if (m.identity >= 0)
        j["identity"] = m.identity;
    j["seed"] = m.seed;
    j["template"] = m.templateName;
    j["markers"] = m.markers;
    if (m.natural)
        j["natural"] = true;
    j["canonical_size"] = {m.canonicalSize.width, m.canonicalSize.height};
    j["muscles"] = m.muscles;
    j["clips"] = json::array();
    for (const auto& c : m.clips) {
        json clip{{"name", c.name}, {"gesture", c.gesture}, {"muscles", c.muscles}, {"file", c.file},
                  {"frames", c.frames}, {"fps", c.fps}, {"size", {c.size.width, c.size.height}}};
        if (c.range)
            clip["range"] = rangeJson(*c.range);
        if (c.bounded)
            clip["bounded"] = rangeJson(*c.bounded);
        if (!c.levels.empty() || !c.pose.empty() || !c.transform.empty()) {
            json truth = json::object();
            if (!c.levels.empty())
                truth["levels"] = c.levels;
            if (!c.pose.empty()) {
                json poses = json::array();
                for (const auto& p : c.pose)
                    poses.push_back({p.dx, p.dy, p.roll, p.scale, p.yaw, p.pitch});
                truth["pose"] = poses;
            }
            if (!c.gaze.empty()) {
                json gaze = json::array();
                for (const auto& g : c.gaze)
                    gaze.push_back({g.x, g.y});
                truth["gaze"] = gaze;
            }
            if (!c.transform.empty()) {
                json ts = json::array();
                for (const auto& a : c.transform)
                    ts.push_back({a(0, 0), a(0, 1), a(0, 2), a(1, 0), a(1, 1), a(1, 2)});
                truth["transform"] = ts;
            }
            clip["truth"] = truth;
        }
        j["clips"].push_back(clip);
    }
    return j.dump(1);
}

void saveSessionManifest(const SessionManifest& m, const std::filesystem::path& path)
{
    validateSessionManifest(m, path.string());
    writeTextFileAtomic(path, writeSessionManifest(m) + "\n", "session manifest");
}

} // namespace coart
