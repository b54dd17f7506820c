#include "core/render/CharacterCodec.h"

#include "core/Error.h"
#include "core/io/ImageFile.h"
#include "core/io/JsonFields.h"
#include "core/io/PngHeader.h"
#include "core/render/MouthShapes.h"

#include <opencv2/imgproc.hpp>

namespace coart {

namespace {

using nlohmann::json;

std::string inQuotes(const std::string& s) { return "\"" + s + "\""; }
std::string sizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

std::vector<std::uint8_t> encodePng(const cv::Mat& image, const std::string& what)
{
    std::vector<std::uint8_t> png;
    if (!encodeImage(".png", image, png, {cv::IMWRITE_PNG_COMPRESSION, 3}))
        throw Error(what + ": cannot encode the image as PNG");
    return png;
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

SampleProvenance readProvenance(const json& j, const std::string& where, bool keepClips)
{
    SampleProvenance p;
    if (!j.is_object())
        return p;
    const std::string kind = jsonField<std::string>(j, "kind", where + ", provenance");
    if (!provenanceKindFromName(kind, p.kind))
        throw Error(where + ": provenance kind " + inQuotes(kind) + " is not file, clip or generated");
    if (p.kind == SampleProvenance::Kind::Clip && j.contains("frame"))
        p.frame = jsonField<int>(j, "frame", where + ", provenance");
    if (keepClips && p.kind == SampleProvenance::Kind::Clip && j.contains("clip") && !j.at("clip").is_null())
        p.clip = jsonField<long long>(j, "clip", where + ", provenance");
    if (j.contains("file"))
        p.file = jsonField<std::string>(j, "file", where + ", provenance");
    return p;
}

// Decodes one PNG after checking its signature and IHDR size, so a hostile blob cannot make the decoder
// allocate an image other than the one the document describes.
cv::Mat readPng(const BlobSource& blobs, const std::string& name, cv::Size expected, bool mask, const std::string& what)
{
    const std::vector<std::uint8_t> bytes = blobs.read(name, what);
    const std::string where = blobs.where(name, what);
    const std::optional<cv::Size> header = pngSize(bytes);
    if (!header)
        throw Error(where + ": not a PNG");
    if (*header != expected)
        throw Error(where + ": the PNG is " + sizeText(*header) + ", expected " + sizeText(expected));
    cv::Mat image;
    try {
        image = decodeImage(bytes, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
        image.release();
    }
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

} // namespace

std::string characterMaskBlob(const std::string& region) { return "masks/" + region + ".png"; }
std::string characterMouthBlob(MouthShape shape) { return std::string("mouth/") + shapeLetter(shape) + ".png"; }
std::string characterMouthMaskBlob() { return "mouth/mask.png"; }
std::string characterStatesPrefix(const std::string& region) { return "states/" + region + "/"; }
std::string characterSampleBlob(const std::string& region, const std::string& muscle, int state)
{
    return characterStatesPrefix(region) + muscle + "-" + std::to_string(state) + ".png";
}

EncodedCharacter encodeCharacter(const Character& c, const FaceTemplate& t,
                                 const std::function<bool(const std::string& name)>& encode)
{
    validateCharacter(c);
    EncodedCharacter out;
    const auto put = [&](const std::string& name, const cv::Mat& image) {
        if (!encode || encode(name))
            out.blobs.push_back({name, encodePng(image, "character " + inQuotes(c.name) + " " + name)});
        return name;
    };
    const std::string neutral = put("neutral.png", c.neutral);
    json regions = json::array();
    for (const CharacterRegion& r : c.regions) {
        // What decoding refuses is refused here, before anything is written.
        const int templateRegion = t.regionIndex(r.name);
        if (templateRegion < 0)
            throw Error("character " + inQuotes(c.name) + ", region " + inQuotes(r.name) + ": template " +
                        inQuotes(t.name) + " has no such region");
        const std::string mask = put(characterMaskBlob(r.name), r.mask);
        json muscles = json::array();
        for (std::size_t i = 0; i < r.muscles.size(); ++i) {
            const int m = r.muscles[i];
            if (m < 0 || static_cast<std::size_t>(m) >= t.muscles.size() || t.regionOfMuscle(m) != templateRegion)
                throw Error("character " + inQuotes(c.name) + ", region " + inQuotes(r.name) + ": muscle " +
                            std::to_string(m) + " is not a muscle of this region in template " + inQuotes(t.name));
            const std::string muscle = t.muscles[static_cast<std::size_t>(m)].name;
            json samples = json::array();
            for (int k = 1; k <= r.states[i]; ++k) {
                const StateSample* s = r.sample(m, k);
                samples.push_back({{"state", k},
                                   {"image", put(characterSampleBlob(r.name, muscle, k), s->image)},
                                   {"provenance", provenanceJson(s->provenance)}});
            }
            muscles.push_back({{"muscle", muscle}, {"states", r.states[i]}, {"samples", samples}});
        }
        regions.push_back({{"name", r.name},
                           {"placement", {r.placement.x, r.placement.y, r.placement.width, r.placement.height}},
                           {"mask", mask},
                           {"muscles", muscles}});
    }
    out.document = {{"name", c.name},
                    {"canvas", {c.neutral.cols, c.neutral.rows}},
                    {"feather", c.featherPixels},
                    {"neutral", neutral},
                    {"regions", regions}};
    // Mouth shapes (issue 25) only when the character has them, so a character without keeps its old document.
    const MouthShapes& mouth = c.mouth;
    if (!mouth.area.empty()) {
        json shapes = json::array();
        for (const MouthShape s : kMouthShapes)
            if (mouth.has(s)) {
                const MouthDrawing& d = mouth.drawings[static_cast<std::size_t>(s)];
                shapes.push_back({{"shape", std::string(1, shapeLetter(s))},
                                  {"image", put(characterMouthBlob(s), d.image)},
                                  {"provenance", provenanceJson(d.provenance)}});
            }
        out.document["mouth"] = {{"area", {mouth.area.x, mouth.area.y, mouth.area.width, mouth.area.height}},
                                 {"mask", put(characterMouthMaskBlob(), mouth.mask)},
                                 {"shapes", shapes}};
    }
    return out;
}

Character decodeCharacter(const nlohmann::json& m, const BlobSource& blobs, const FaceTemplate& t,
                          const std::string& where, bool keepClips)
{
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
    c.neutral = readPng(blobs, jsonField<std::string>(m, "neutral", who), canvas, false, "the neutral face");

    for (const json& rj : jsonArray(m, "regions", who)) {
        CharacterRegion r;
        r.name = jsonField<std::string>(rj, "name", who + ", a region");
        const std::string rwho = who + ", region " + inQuotes(r.name);
        const int templateRegion = t.regionIndex(r.name);
        if (templateRegion < 0)
            throw Error(rwho + ": template " + inQuotes(t.name) + " has no such region");
        const auto p = jsonField<std::vector<int>>(rj, "placement", rwho);
        if (p.size() != 4 || p[2] <= 0 || p[3] <= 0 ||
            (cv::Rect(p[0], p[1], p[2], p[3]) & cv::Rect({}, canvas)) != cv::Rect(p[0], p[1], p[2], p[3]))
            throw Error(rwho + ": \"placement\" must be [x, y, width, height] inside the " + sizeText(canvas) +
                        " canvas");
        r.placement = cv::Rect(p[0], p[1], p[2], p[3]);
        r.mask = readPng(blobs, jsonField<std::string>(rj, "mask", rwho), r.placement.size(), true,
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
                s.provenance = readProvenance(sj.value("provenance", json()), swho, keepClips);
                s.image = readPng(blobs, jsonField<std::string>(sj, "image", swho), r.placement.size(), false,
                                  "region " + inQuotes(r.name) + ", muscle " + inQuotes(name) + " state " +
                                      std::to_string(s.state));
                r.samples.push_back(std::move(s));
            }
        }
        c.regions.push_back(std::move(r));
    }
    if (m.contains("mouth") && !m.at("mouth").is_null()) {
        const json& mj = m.at("mouth");
        const std::string mwho = who + ", mouth shapes";
        const auto a = jsonField<std::vector<int>>(mj, "area", mwho);
        if (a.size() != 4 || a[2] <= 0 || a[3] <= 0 ||
            (cv::Rect(a[0], a[1], a[2], a[3]) & cv::Rect({}, canvas)) != cv::Rect(a[0], a[1], a[2], a[3]))
            throw Error(mwho + ": \"area\" must be [x, y, width, height] inside the " + sizeText(canvas) + " canvas");
        c.mouth.area = cv::Rect(a[0], a[1], a[2], a[3]);
        c.mouth.mask = readPng(blobs, jsonField<std::string>(mj, "mask", mwho), c.mouth.area.size(), true,
                               "the mouth area's mask");
        for (const json& sj : jsonArray(mj, "shapes", mwho)) {
            const std::string letter = jsonField<std::string>(sj, "shape", mwho + ", a shape");
            MouthShape shape = MouthShape::X;
            try {
                if (letter.size() != 1)
                    throw Error(inQuotes(letter) + " is not a mouth shape (A-H or X)");
                shape = shapeFromLetter(letter[0]);
            } catch (const Error& e) {
                throw Error(mwho + ": " + e.what());
            }
            const std::string swho = mwho + ", shape " + letter;
            MouthDrawing& d = c.mouth.drawings[static_cast<std::size_t>(shape)];
            if (!d.image.empty())
                throw Error(swho + ": drawn twice");
            d.provenance = readProvenance(sj.value("provenance", json()), swho, keepClips);
            d.image = readPng(blobs, jsonField<std::string>(sj, "image", swho), c.mouth.area.size(), false,
                              "mouth shape " + letter);
        }
    }
    try {
        validateCharacter(c);
    } catch (const Error& e) {
        throw Error(where + ": " + e.what());
    }
    return c;
}

} // namespace coart
