#include "core/render/CharacterFolder.h"

#include "core/Error.h"
#include "core/io/ImageFile.h"
#include "core/io/JsonFields.h"
#include "core/render/CharacterCodec.h"
#include "core/render/MouthShapes.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

namespace coart {

namespace {

// Art for a muscle that `t` lacks but the default template has, in the same region: the character was drawn for a
// newer default template than the project's (pip's open mouth, beyond the paper, in a project made with the
// paper's 16 muscles). Those states are left out, so old projects keep using the bundled characters; any other
// unknown muscle is a mistake in the manifest and refused. (loadCharacterFolder leaves such states out.)
bool drawnForNewerTemplate(const FaceTemplate& t, const std::string& muscle, const std::string& region)
{
    const FaceTemplate d = defaultTemplate();
    const int m = d.muscleIndex(muscle);
    return m >= 0 && d.regionOfMuscle(m) == d.regionIndex(region) && t.regionIndex(region) >= 0;
}

namespace fs = std::filesystem;
using nlohmann::json;

std::string readBytes(const fs::path& file, const std::string& what)
{
    std::ifstream f(file, std::ios::binary);
    if (!f)
        throw Error(what + ": " + file.string() + " not found or unreadable");
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

bool isPng(const std::string& bytes) { return bytes.rfind("\x89PNG\r\n\x1a\n", 0) == 0; }

bool isSvg(const std::string& bytes)
{
    // An XML declaration, comments or a doctype may come first; the root element must appear early.
    return bytes.substr(0, 4096).find("<svg") != std::string::npos;
}

cv::Mat toBgra(const cv::Mat& image)
{
    if (image.empty())
        return {};
    cv::Mat eight = image;
    if (image.depth() == CV_16U)
        image.convertTo(eight, CV_8U, 1.0 / 257.0);
    cv::Mat out;
    switch (eight.channels()) {
    case 1: cv::cvtColor(eight, out, cv::COLOR_GRAY2BGRA); break;
    case 3: cv::cvtColor(eight, out, cv::COLOR_BGR2BGRA); break;
    case 4: out = eight; break;
    default: return {};
    }
    return out.depth() == CV_8U ? out : cv::Mat();
}

std::string sizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

// Manifest access with errors that say where.
const json& field(const json& j, const char* key, const std::string& where)
{
    if (!j.is_object() || !j.contains(key))
        throw Error(where + ": missing \"" + key + "\"");
    return j.at(key);
}

std::string stringField(const json& j, const char* key, const std::string& where)
{
    const json& v = field(j, key, where);
    if (!v.is_string() || v.get<std::string>().empty())
        throw Error(where + ": \"" + key + "\" must be a non-empty string");
    return v.get<std::string>();
}

std::vector<int> intArray(const json& j, const char* key, std::size_t n, const std::string& where)
{
    const json& v = field(j, key, where);
    if (!v.is_array() || v.size() != n)
        throw Error(where + ": \"" + key + "\" must be an array of " + std::to_string(n) + " integers");
    std::vector<int> out;
    for (std::size_t i = 0; i < n; ++i)
        out.push_back(jsonInt(v[i], where, std::string(key) + "[" + std::to_string(i) + "]"));
    return out;
}

cv::Mat1b polygonMask(const json& points, const cv::Rect& placement, cv::Size canvas, const std::string& where)
{
    if (!points.is_array() || points.size() < 3)
        throw Error(where + ": the mask polygon needs at least 3 points");
    std::vector<cv::Point> local;
    for (const auto& p : points) {
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
            throw Error(where + ": a mask polygon point must be [x, y]");
        const double x = p[0].get<double>(), y = p[1].get<double>();
        const std::string point = "(" + p[0].dump() + ", " + p[1].dump() + ")";
        if (x < 0 || y < 0 || x > canvas.width || y > canvas.height)
            throw Error(where + ": mask point " + point + " is outside the " + sizeText(canvas) + " image");
        if (x < placement.x || y < placement.y || x > placement.br().x || y > placement.br().y)
            throw Error(where + ": mask point " + point + " is outside the region's placement");
        local.emplace_back(static_cast<int>(std::lround(x - placement.x)), static_cast<int>(std::lround(y - placement.y)));
    }
    cv::Mat1b mask(placement.size(), 0);
    cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{local}, cv::Scalar(255), cv::LINE_8);
    return mask;
}

cv::Mat1b pngMask(const fs::path& file, cv::Size size, const std::string& where)
{
    const std::string bytes = readBytes(file, where + ", mask");
    cv::Mat image = isPng(bytes) ? decodeImage(bytes.data(), bytes.size(), cv::IMREAD_UNCHANGED) : cv::Mat();
    if (image.empty())
        throw Error(where + ", mask: " + file.string() + " is not a readable PNG");
    if (image.size() != size)
        throw Error(where + ", mask: " + file.string() + " is " + sizeText(image.size()) +
                    ", the placement is " + sizeText(size));
    // Grey masks: non-zero inside; masks with alpha: the alpha channel.
    cv::Mat channel;
    if (image.channels() == 4)
        cv::extractChannel(image, channel, 3);
    else if (image.channels() == 3)
        cv::cvtColor(image, channel, cv::COLOR_BGR2GRAY);
    else
        channel = image;
    cv::Mat1b mask;
    cv::compare(channel, 0, mask, cv::CMP_GT);
    return mask;
}

// The manifest's "mouth": {"area": [x, y, w, h] (default: the mouth regions' union), "mask": {"polygon": …} or
// {"png": FILE} (default: that union's), "shapes": {"A": FILE, …}}, each drawing at the area's size.
void readFolderMouth(const fs::path& dir, const json& mj, const SvgRasteriser& svg, Character& c, const std::string& who)
{
    const std::string where = who + ", mouth shapes";
    if (!mj.is_object())
        throw Error(where + ": \"mouth\" must be an object");
    const cv::Size canvas = c.canvas();
    if (mj.contains("area")) {
        const std::vector<int> a = intArray(mj, "area", 4, where);
        c.mouth.area = cv::Rect(a[0], a[1], a[2], a[3]);
        if (a[2] <= 0 || a[3] <= 0 || (c.mouth.area & cv::Rect({0, 0}, canvas)) != c.mouth.area)
            throw Error(where + ": area [" + std::to_string(a[0]) + ", " + std::to_string(a[1]) + ", " +
                        std::to_string(a[2]) + ", " + std::to_string(a[3]) + "] is outside the " + sizeText(canvas) +
                        " image");
        c.mouth.mask = cv::Mat1b(c.mouth.area.size(), 255);
    } else {
        c.mouth = defaultMouthArea(c);
    }
    if (mj.contains("mask")) {
        const json& mask = mj["mask"];
        if (mask.is_object() && mask.contains("polygon"))
            c.mouth.mask = polygonMask(mask["polygon"], c.mouth.area, canvas, where);
        else if (mask.is_object() && mask.contains("png"))
            c.mouth.mask = pngMask(dir / stringField(mask, "png", where + ", mask"), c.mouth.area.size(), where);
        else
            throw Error(where + ": \"mask\" must be {\"polygon\": [...]} or {\"png\": FILE}");
    }
    const json& shapes = field(mj, "shapes", where);
    if (!shapes.is_object())
        throw Error(where + ": \"shapes\" must map shape letters to files ({\"A\": \"mouth/A.svg\", …})");
    for (const auto& [letter, file] : shapes.items()) {
        if (letter.size() != 1)
            throw Error(where + ": \"" + letter + "\" is not a mouth shape (A-H or X)");
        MouthShape shape = MouthShape::X;
        try {
            shape = shapeFromLetter(letter[0]);
        } catch (const Error& e) {
            throw Error(where + ": " + e.what());
        }
        const std::string swhere = where + ", shape " + letter;
        if (!file.is_string() || file.get<std::string>().empty())
            throw Error(swhere + ": the shape's file name is missing");
        MouthDrawing& d = c.mouth.drawings[static_cast<std::size_t>(shape)];
        d.provenance.kind = SampleProvenance::Kind::File;
        d.provenance.file = file.get<std::string>();
        d.image = loadArtImage(dir / d.provenance.file, c.mouth.area.size(), svg, swhere);
    }
}

} // namespace

cv::Mat loadArt(const fs::path& file, cv::Size svgSize, const SvgRasteriser& svg, const std::string& what)
{
    const std::string bytes = readBytes(file, what);
    cv::Mat image;
    if (isPng(bytes)) {
        // The IHDR's size is checked before the decoder runs: a hostile PNG must not make us allocate gigabytes.
        if (bytes.size() < 24)
            throw Error(what + ": " + file.string() + " is a corrupt PNG");
        const auto be32 = [&](std::size_t at) {
            return (std::uint32_t(std::uint8_t(bytes[at])) << 24) | (std::uint32_t(std::uint8_t(bytes[at + 1])) << 16) |
                   (std::uint32_t(std::uint8_t(bytes[at + 2])) << 8) | std::uint32_t(std::uint8_t(bytes[at + 3]));
        };
        const std::uint32_t w = be32(16), h = be32(20);
        if (w == 0 || h == 0 || w > kMaxArtSide || h > kMaxArtSide)
            throw Error(what + ": " + file.string() + " is " + std::to_string(w) + "x" + std::to_string(h) +
                        " pixels; art may be at most " + std::to_string(kMaxArtSide) + " pixels on a side");
        image = toBgra(decodeImage(bytes.data(), bytes.size(), cv::IMREAD_UNCHANGED));
        if (image.empty())
            throw Error(what + ": " + file.string() + " is a corrupt PNG");
        return image;
    }
    if (!isSvg(bytes))
        throw Error(what + ": " + file.string() + " is neither a PNG nor an SVG file");
    if (!svg)
        throw Error(what + ": " + file.string() + " is SVG, and no SVG rasteriser was given");
    try {
        image = svg(bytes, svgSize);
    } catch (const std::exception& e) {
        throw Error(what + ": " + file.string() + " is a corrupt SVG (" + e.what() + ")");
    }
    if (image.empty() || image.type() != CV_8UC4)
        throw Error(what + ": " + file.string() + " is a corrupt SVG");
    return image;
}

cv::Mat loadArtImage(const fs::path& file, cv::Size size, const SvgRasteriser& svg, const std::string& what)
{
    const cv::Mat image = loadArt(file, size, svg, what);
    if (image.size() != size)
        throw Error(what + ": " + file.string() + " is " + sizeText(image.size()) + ", expected " + sizeText(size));
    return image;
}

Character loadCharacterFolder(const fs::path& dir, const SvgRasteriser& svg)
{
    return loadCharacterFolder(dir, svg, defaultTemplate());
}

Character loadCharacterFolder(const fs::path& dir, const SvgRasteriser& svg, const FaceTemplate& t)
{
    const fs::path manifestFile = dir / "manifest.json";
    const std::string text = readBytes(manifestFile, "character folder " + dir.string());
    json m;
    try {
        m = json::parse(text);
    } catch (const json::exception& e) {
        throw Error(manifestFile.string() + ": not valid JSON (" + e.what() + ")");
    }
    const std::string file = manifestFile.string();
    if (!jsonTagIs(m, "format", "coart-character"))
        throw Error(file + ": not a coart-character manifest (\"format\" must be \"coart-character\")");
    if (!m.contains("version") || m["version"] != 1)
        throw Error(file + ": unsupported version " + (m.contains("version") ? m["version"].dump() : "(none)") +
                    " (this build reads version 1)");

    Character c;
    c.name = stringField(m, "name", file);
    // Errors name the manifest file and the character.
    const std::string who = file + ": character \"" + c.name + "\"";
    const std::vector<int> canvasWh = intArray(m, "canvas", 2, who);
    const cv::Size canvas(canvasWh[0], canvasWh[1]);
    if (canvas.width < 16 || canvas.height < 16 || canvas.width > 8192 || canvas.height > 8192)
        throw Error(who + ": canvas " + sizeText(canvas) + " is outside 16..8192");
    if (m.contains("feather")) {
        c.featherPixels = jsonInt(m["feather"], 0, std::numeric_limits<int>::max(), who, "feather");
    }
    c.neutral = loadArtImage(dir / stringField(m, "neutral", who), canvas, svg, who + ", neutral image");

    const json& regions = field(m, "regions", who);
    if (!regions.is_array() || regions.empty())
        throw Error(who + ": \"regions\" must be a non-empty array");
    for (const auto& rj : regions) {
        CharacterRegion r;
        r.name = stringField(rj, "name", who + ", a region");
        const std::string where = who + ", region \"" + r.name + "\"";
        const int templateRegion = t.regionIndex(r.name);
        if (templateRegion < 0)
            throw Error(where + ": template \"" + t.name + "\" has no such region");
        const std::vector<int> p = intArray(rj, "placement", 4, where);
        r.placement = cv::Rect(p[0], p[1], p[2], p[3]);
        if (r.placement.width <= 0 || r.placement.height <= 0 ||
            (r.placement & cv::Rect({0, 0}, canvas)) != r.placement)
            throw Error(where + ": placement [" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " +
                        std::to_string(p[2]) + ", " + std::to_string(p[3]) + "] is outside the " +
                        sizeText(canvas) + " image");
        const json& mask = field(rj, "mask", where);
        if (mask.is_object() && mask.contains("polygon"))
            r.mask = polygonMask(mask["polygon"], r.placement, canvas, where);
        else if (mask.is_object() && mask.contains("png"))
            r.mask = pngMask(dir / stringField(mask, "png", where + ", mask"), r.placement.size(), where);
        else
            throw Error(where + ": \"mask\" must be {\"polygon\": [...]} or {\"png\": FILE}");
        if (cv::countNonZero(r.mask) == 0)
            throw Error(where + ": the mask is empty");

        const json& muscles = field(rj, "muscles", where);
        if (!muscles.is_array() || muscles.empty())
            throw Error(where + ": \"muscles\" must be a non-empty array");
        for (const auto& mj : muscles) {
            const std::string muscleName = stringField(mj, "muscle", where + ", a muscle");
            const std::string mwhere = where + ", muscle \"" + muscleName + "\"";
            const int muscle = t.muscleIndex(muscleName);
            if (muscle < 0 && drawnForNewerTemplate(t, muscleName, r.name))
                continue; // e.g. pip's open mouth in a project made with the 16-muscle template
            if (muscle < 0)
                throw Error(mwhere + ": template \"" + t.name + "\" has no such muscle");
            if (t.regionOfMuscle(muscle) != templateRegion)
                throw Error(mwhere + ": the muscle acts on template region \"" +
                            (t.regionOfMuscle(muscle) < 0 ? std::string("(none)")
                                                          : t.regions[static_cast<std::size_t>(t.regionOfMuscle(muscle))].name) +
                            "\", not this one");
            const json& states = field(mj, "states", mwhere);
            if (!states.is_array() || states.empty())
                throw Error(mwhere + ": \"states\" must list one file per state (state 1 first)");
            r.muscles.push_back(muscle);
            r.states.push_back(static_cast<int>(states.size()));
            for (std::size_t k = 0; k < states.size(); ++k) {
                const std::string swhere = mwhere + " state " + std::to_string(k + 1);
                if (!states[k].is_string() || states[k].get<std::string>().empty())
                    throw Error(swhere + ": the state's file name is missing");
                StateSample s;
                s.muscle = muscle;
                s.state = static_cast<int>(k) + 1;
                s.provenance.kind = SampleProvenance::Kind::File;
                s.provenance.file = states[k].get<std::string>();
                s.image = loadArtImage(dir / s.provenance.file, r.placement.size(), svg, swhere);
                r.samples.push_back(std::move(s));
            }
        }
        c.regions.push_back(std::move(r));
    }
    if (m.contains("mouth"))
        readFolderMouth(dir, m["mouth"], svg, c, who);
    validateCharacter(c);
    return c;
}

void saveCharacterFolder(const Character& c, const FaceTemplate& t, const fs::path& dir)
{
    // The images and their names are the character codec's (core/render/CharacterCodec.h); the folder's manifest
    // is the authoring format, which lists each state's file instead of the samples' provenance.
    const EncodedCharacter encoded = encodeCharacter(c, t);
    for (const NamedBlob& b : encoded.blobs) {
        const fs::path file = dir / b.name;
        std::error_code ec;
        fs::create_directories(file.parent_path(), ec);
        std::ofstream out(file, std::ios::binary);
        if (!out.write(reinterpret_cast<const char*>(b.bytes.data()), static_cast<std::streamsize>(b.bytes.size())))
            throw Error("character \"" + c.name + "\": cannot write " + file.string());
    }
    const json& doc = encoded.document;
    json regions = json::array();
    for (const json& r : doc.at("regions")) {
        json muscles = json::array();
        for (const json& m : r.at("muscles")) {
            json states = json::array();
            for (const json& s : m.at("samples"))
                states.push_back(s.at("image"));
            muscles.push_back({{"muscle", m.at("muscle")}, {"states", states}});
        }
        regions.push_back({{"name", r.at("name")},
                           {"placement", r.at("placement")},
                           {"mask", {{"png", r.at("mask")}}},
                           {"muscles", muscles}});
    }
    json manifest = {{"format", "coart-character"}, {"version", 1},         {"name", c.name},
                     {"canvas", doc.at("canvas")},   {"neutral", doc.at("neutral")}, {"feather", c.featherPixels},
                     {"regions", regions}};
    if (doc.contains("mouth")) {
        json shapes = json::object();
        for (const json& sh : doc.at("mouth").at("shapes"))
            shapes[sh.at("shape").get<std::string>()] = sh.at("image");
        manifest["mouth"] = {{"area", doc.at("mouth").at("area")},
                             {"mask", {{"png", doc.at("mouth").at("mask")}}},
                             {"shapes", shapes}};
    }
    std::ofstream f(dir / "manifest.json", std::ios::binary);
    if (!(f << manifest.dump(1) << "\n"))
        throw Error("character \"" + c.name + "\": cannot write " + (dir / "manifest.json").string());
}

} // namespace coart
