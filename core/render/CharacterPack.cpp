#include "core/render/CharacterPack.h"

#include "core/Error.h"
#include "core/io/JsonFields.h"
#include "core/io/PngHeader.h"
#include "core/io/ZipArchive.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace coart {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormat = "coart-character-pack";
constexpr const char* kManifest = "manifest.json";

std::string inQuotes(const std::string& s) { return "\"" + s + "\""; }
std::string sizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

// ---- writing ----------------------------------------------------------------------------------------------------

// PNGs are already deflated: storing them keeps the pack as fast to read as a folder.
void addPng(ZipWriter& zip, const std::string& name, const cv::Mat& image)
{
    std::vector<uchar> png;
    if (!cv::imencode(".png", image, png))
        throw Error(zip.file() + ": cannot encode " + name + " as PNG");
    zip.add(name, std::move(png), false);
}

json provenanceJson(const SampleProvenance& p)
{
    json j = {{"kind", provenanceKindName(p.kind)}};
    if (p.kind == SampleProvenance::Kind::Clip)
        j.update({{"clip", p.clip}, {"frame", p.frame}});
    else if (!p.file.empty())
        j["file"] = p.file;
    return j;
}

// ---- reading ----------------------------------------------------------------------------------------------------

ZipReadLimits zipLimits(const PackLimits& limits)
{
    ZipReadLimits z;
    z.maxEntries = limits.maxEntries;
    z.maxTotalBytes = limits.maxTotalBytes;
    z.maxEntryBytes = [manifest = limits.maxManifestBytes, image = limits.maxImageBytes](const std::string& name) {
        return name == kManifest ? manifest : image;
    };
    z.kind = "character pack";
    return z;
}

// Decodes one PNG entry after checking its signature and IHDR size, so a hostile entry cannot make the decoder
// allocate an image other than the one the manifest describes.
cv::Mat readPng(const ZipReader& zip, const std::string& name, cv::Size expected, bool mask, const std::string& what)
{
    const std::vector<uchar> bytes = zip.read(name, what);
    const std::string where = zip.file() + ": entry " + inQuotes(name) + " (" + what + ")";
    const std::optional<cv::Size> header = pngSize(bytes);
    if (!header)
        throw Error(where + ": not a PNG");
    if (*header != expected)
        throw Error(where + ": the PNG is " + sizeText(*header) + ", expected " + sizeText(expected));
    cv::Mat image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
    if (image.empty() || image.size() != expected)
        throw Error(where + ": a corrupt PNG");
    if (image.depth() != CV_8U)
        throw Error(where + ": the PNG must be 8-bit");
    if (mask) {
        if (image.channels() != 1)
            throw Error(where + ": a mask must be a grey PNG");
        cv::Mat inside;
        cv::compare(image, 0, inside, cv::CMP_GT);
        return inside;
    }
    if (image.channels() == 1)
        cv::cvtColor(image, image, cv::COLOR_GRAY2BGRA);
    else if (image.channels() == 3)
        cv::cvtColor(image, image, cv::COLOR_BGR2BGRA);
    return image;
}

SampleProvenance readProvenance(const json& j, const std::string& where)
{
    SampleProvenance p;
    if (!j.is_object())
        return p;
    const std::string kind = jsonField<std::string>(j, "kind", where + ", provenance");
    if (!provenanceKindFromName(kind, p.kind))
        throw Error(where + ": provenance kind " + inQuotes(kind) + " is not file, clip or generated");
    if (p.kind == SampleProvenance::Kind::Clip && j.contains("frame"))
        p.frame = jsonField<int>(j, "frame", where + ", provenance");
    if (j.contains("file"))
        p.file = jsonField<std::string>(j, "file", where + ", provenance");
    return p;
}

} // namespace

void writeCharacterPack(const Character& c, const FaceTemplate& t, const fs::path& file)
{
    validateCharacter(c);
    ZipWriter zip(file);
    json regions = json::array();
    for (const auto& r : c.regions) {
        const std::string mask = "masks/" + r.name + ".png";
        addPng(zip, mask, r.mask);
        json muscles = json::array();
        for (std::size_t i = 0; i < r.muscles.size(); ++i) {
            const int m = r.muscles[i];
            if (m < 0 || static_cast<std::size_t>(m) >= t.muscles.size())
                throw Error(file.string() + ": character " + inQuotes(c.name) + ", region " + inQuotes(r.name) +
                            ": muscle " + std::to_string(m) + " is not in template " + inQuotes(t.name));
            const std::string muscle = t.muscles[static_cast<std::size_t>(m)].name;
            json samples = json::array();
            for (int k = 1; k <= r.states[i]; ++k) {
                const StateSample* s = r.sample(m, k);
                const std::string image = "states/" + r.name + "/" + muscle + "-" + std::to_string(k) + ".png";
                addPng(zip, image, s->image);
                samples.push_back({{"state", k}, {"image", image}, {"provenance", provenanceJson(s->provenance)}});
            }
            muscles.push_back({{"muscle", muscle}, {"states", r.states[i]}, {"samples", samples}});
        }
        regions.push_back({{"name", r.name},
                           {"placement", {r.placement.x, r.placement.y, r.placement.width, r.placement.height}},
                           {"mask", mask},
                           {"muscles", muscles}});
    }
    addPng(zip, "neutral.png", c.neutral);
    const json manifest = {{"format", kFormat},
                           {"version", 1},
                           {"name", c.name},
                           {"template", t.name},
                           {"canvas", {c.neutral.cols, c.neutral.rows}},
                           {"feather", c.featherPixels},
                           {"neutral", "neutral.png"},
                           {"regions", regions}};
    const std::string text = manifest.dump(1) + "\n";
    zip.add(kManifest, std::vector<uchar>(text.begin(), text.end()), true);
    zip.close();
}

Character readCharacterPack(const fs::path& file, const FaceTemplate& t, const PackLimits& limits,
                            const StepProgress& progress)
{
    const ZipReader zip(file, zipLimits(limits));
    // Every entry but the manifest is an image: that is the total the progress counts against.
    const long long images = std::max<long long>(1, static_cast<long long>(zip.names().size()) - 1);
    long long decoded = 0;
    const auto readImage = [&](const std::string& name, cv::Size expected, bool mask, const std::string& what) {
        reportStep(progress, decoded, images, zip.file());
        cv::Mat image = readPng(zip, name, expected, mask, what);
        ++decoded;
        return image;
    };
    if (!zip.has(kManifest))
        throw Error(zip.file() + ": no manifest.json: not a CoArt character pack");
    const std::vector<uchar> text = zip.read(kManifest, "the manifest");
    const std::string where = zip.file() + ": manifest.json";
    json m;
    try {
        m = json::parse(text.begin(), text.end());
    } catch (const json::exception& e) {
        throw Error(where + ": not valid JSON (" + e.what() + ")");
    }
    if (!m.is_object() || m.value("format", "") != kFormat)
        throw Error(where + ": not a character pack manifest (\"format\" must be \"" + kFormat + "\")");
    if (jsonField<int>(m, "version", where) != 1)
        throw Error(where + ": unsupported version " + m["version"].dump() + " (this build reads version 1)");

    Character c;
    c.name = jsonField<std::string>(m, "name", where);
    if (c.name.empty())
        throw Error(where + ": \"name\" is empty");
    const std::string who = where + ": character " + inQuotes(c.name);
    const auto canvasWh = jsonField<std::vector<int>>(m, "canvas", who);
    if (canvasWh.size() != 2 || canvasWh[0] < 16 || canvasWh[1] < 16 || canvasWh[0] > 8192 || canvasWh[1] > 8192)
        throw Error(who + ": \"canvas\" must be [width, height] within 16..8192");
    const cv::Size canvas(canvasWh[0], canvasWh[1]);
    c.featherPixels = jsonField<int>(m, "feather", who);
    c.neutral = readImage(jsonField<std::string>(m, "neutral", who), canvas, false, "the neutral face");

    for (const json& rj : jsonArray(m, "regions", who)) {
        CharacterRegion r;
        r.name = jsonField<std::string>(rj, "name", who + ", a region");
        const std::string rwho = who + ", region " + inQuotes(r.name);
        const int templateRegion = t.regionIndex(r.name);
        if (templateRegion < 0)
            throw Error(rwho + ": template " + inQuotes(t.name) + " has no such region");
        const auto p = jsonField<std::vector<int>>(rj, "placement", rwho);
        if (p.size() != 4 || p[2] <= 0 || p[3] <= 0 || (cv::Rect(p[0], p[1], p[2], p[3]) & cv::Rect({}, canvas)) !=
                                                           cv::Rect(p[0], p[1], p[2], p[3]))
            throw Error(rwho + ": \"placement\" must be [x, y, width, height] inside the " + sizeText(canvas) +
                        " canvas");
        r.placement = cv::Rect(p[0], p[1], p[2], p[3]);
        r.mask = readImage(jsonField<std::string>(rj, "mask", rwho), r.placement.size(), true,
                         "region " + inQuotes(r.name) + " mask");
        for (const json& mj : jsonArray(rj, "muscles", rwho)) {
            const std::string name = jsonField<std::string>(mj, "muscle", rwho + ", a muscle");
            const std::string mwho = rwho + ", muscle " + inQuotes(name);
            const int muscle = t.muscleIndex(name);
            if (muscle < 0 || t.regionOfMuscle(muscle) != templateRegion)
                throw Error(mwho + ": not a muscle of this region in template " + inQuotes(t.name));
            r.muscles.push_back(muscle);
            r.states.push_back(jsonField<int>(mj, "states", mwho));
            for (const json& sj : jsonArray(mj, "samples", mwho)) {
                StateSample s;
                s.muscle = muscle;
                s.state = jsonField<int>(sj, "state", mwho + ", a sample");
                const std::string swho = mwho + " state " + std::to_string(s.state);
                s.provenance = readProvenance(sj.value("provenance", json()), swho);
                s.image = readImage(jsonField<std::string>(sj, "image", swho), r.placement.size(), false,
                                    "region " + inQuotes(r.name) + ", muscle " + inQuotes(name) + " state " +
                                        std::to_string(s.state));
                r.samples.push_back(std::move(s));
            }
        }
        c.regions.push_back(std::move(r));
    }
    reportStep(progress, decoded, images, zip.file());
    try {
        validateCharacter(c);
    } catch (const Error& e) {
        throw Error(where + ": " + e.what());
    }
    return c;
}

} // namespace coart
