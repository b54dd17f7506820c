#include "core/art/OpenRasterReader.h"

#include "core/Error.h"
#include "core/io/ImageFile.h"
#include "core/io/PngHeader.h"
#include "core/io/ZipArchive.h"

#include <expat.h>
#include <opencv2/imgproc.hpp>

#include <cctype>
#include <charconv>
#include <memory>
#include <optional>
#include <type_traits>

namespace coart {

namespace {

constexpr const char* kMimetype = "mimetype";
constexpr const char* kStack = "stack.xml";
constexpr const char* kMerged = "mergedimage.png";
constexpr std::int64_t kMaxStackBytes = 4 << 20;
constexpr int kMaxDepth = 64;

std::string inQuotes(const std::string& s) { return "\"" + s + "\""; }

// One <layer> of stack.xml before its PNG is read.
struct LayerEntry {
    Layer layer;
    std::string src;
    double opacity = 1.0;
    int line = 0;
};

// expat callbacks fill this. The first problem stops the parser and is kept in `error`.
struct StackParse {
    XML_Parser parser = nullptr;
    std::string file;
    const LayeredLimits* limits = nullptr;
    cv::Size canvas;
    bool sawImage = false;
    struct Group {
        std::string name;
        bool visible = true;
        double opacity = 1.0;
    };
    std::vector<Group> groups; // the open <stack> elements; the outermost is the image's root stack
    int depth = 0;
    std::vector<LayerEntry> layers;
    std::string error;

    std::string where() const
    {
        return file + ": stack.xml line " + std::to_string(XML_GetCurrentLineNumber(parser));
    }
    void fail(const std::string& why)
    {
        if (error.empty())
            error = where() + ": " + why;
        XML_StopParser(parser, XML_FALSE);
    }
};

const char* attribute(const XML_Char** attrs, const char* name)
{
    for (int i = 0; attrs[i]; i += 2)
        if (std::string(attrs[i]) == name)
            return attrs[i + 1];
    return nullptr;
}

// The whole attribute as one number (int or double): "12", "0.5"; not "12px", not "".
template <typename T>
bool parseNumber(const char* text, T& out)
{
    if (!text)
        return false;
    const std::string s(text);
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// visibility="hidden" hides; anything else (or nothing) is the spec's default, visible.
bool visibleOf(const XML_Char** attrs)
{
    const char* v = attribute(attrs, "visibility");
    return !v || std::string(v) != "hidden";
}

void onStart(void* data, const XML_Char* element, const XML_Char** attrs)
{
    auto& s = *static_cast<StackParse*>(data);
    if (++s.depth > kMaxDepth)
        return s.fail("nested more than " + std::to_string(kMaxDepth) + " deep");
    const std::string name = element;
    if (name == "image") {
        if (s.sawImage || s.depth != 1)
            return s.fail("<image> must be the one root element");
        s.sawImage = true;
        int w = 0, h = 0;
        if (!parseNumber(attribute(attrs, "w"), w) || !parseNumber(attribute(attrs, "h"), h))
            return s.fail("<image> needs integer w and h");
        s.canvas = {w, h};
        if (const std::string why = layerSizeProblem(s.canvas, *s.limits); !why.empty())
            return s.fail("the canvas " + why);
        return;
    }
    if (!s.sawImage)
        return s.fail("the root element is <" + name + ">, not <image>");
    double opacity = 1.0;
    if (const char* o = attribute(attrs, "opacity"); o && (!parseNumber(o, opacity) || !(opacity >= 0 && opacity <= 1))) // NaN too
        return s.fail("<" + name + "> opacity " + inQuotes(o) + " is not a number in [0, 1]");
    const char* n = attribute(attrs, "name");
    if (name == "stack") {
        s.groups.push_back({n ? n : "", visibleOf(attrs), opacity});
        return;
    }
    if (name != "layer")
        return; // <text>, <filter> and extensions: not pixel layers
    if (s.groups.empty())
        return s.fail("<layer> outside any <stack>");
    if (static_cast<int>(s.layers.size()) >= s.limits->maxLayers)
        return s.fail("more than " + std::to_string(s.limits->maxLayers) + " layers");
    LayerEntry e;
    e.line = static_cast<int>(XML_GetCurrentLineNumber(s.parser));
    e.layer.name = n ? n : "";
    const char* src = attribute(attrs, "src");
    if (!src || !*src)
        return s.fail("layer " + inQuotes(e.layer.name) + " has no src");
    e.src = src;
    if (const std::string why = unsafeZipEntryName(e.src); !why.empty())
        return s.fail("layer " + inQuotes(e.layer.name) + " names an unsafe path " + inQuotes(e.src) + " (" + why +
                      ")");
    for (const char* axis : {"x", "y"}) {
        int v = 0;
        if (const char* a = attribute(attrs, axis); a && (!parseNumber(a, v) || v < -s.limits->maxSide ||
                                                         v > s.limits->maxSide))
            return s.fail("layer " + inQuotes(e.layer.name) + " " + axis + " " + inQuotes(a) +
                          " is not an integer within ±" + std::to_string(s.limits->maxSide));
        (axis[0] == 'x' ? e.layer.offset.x : e.layer.offset.y) = v;
    }
    e.layer.visible = visibleOf(attrs);
    e.opacity = opacity;
    // The root stack is the image itself: only the groups inside it are path parts.
    for (std::size_t g = 0; g < s.groups.size(); ++g) {
        e.layer.visible = e.layer.visible && s.groups[g].visible;
        e.opacity *= s.groups[g].opacity;
        if (g > 0)
            e.layer.groups.push_back(s.groups[g].name);
    }
    s.layers.push_back(std::move(e));
}

void onEnd(void* data, const XML_Char* element)
{
    auto& s = *static_cast<StackParse*>(data);
    --s.depth;
    if (std::string(element) == "stack" && !s.groups.empty())
        s.groups.pop_back();
}

// A DOCTYPE is where entities (and their expansion bombs) would be declared: OpenRaster needs none.
void onDoctype(void* data, const XML_Char*, const XML_Char*, const XML_Char*, int)
{
    static_cast<StackParse*>(data)->fail("a DOCTYPE is not allowed in stack.xml");
}

StackParse parseStack(const std::vector<std::uint8_t>& xml, const std::string& file, const LayeredLimits& limits)
{
    StackParse s;
    s.file = file;
    s.limits = &limits;
    std::unique_ptr<std::remove_pointer_t<XML_Parser>, void (*)(XML_Parser)> parser(XML_ParserCreate("UTF-8"),
                                                                                   XML_ParserFree);
    if (!parser)
        throw Error(file + ": cannot create an XML parser");
    s.parser = parser.get();
    XML_SetUserData(s.parser, &s);
    XML_SetElementHandler(s.parser, onStart, onEnd);
    XML_SetStartDoctypeDeclHandler(s.parser, onDoctype);
    const auto ok = XML_Parse(s.parser, reinterpret_cast<const char*>(xml.data()), static_cast<int>(xml.size()),
                              XML_TRUE);
    if (!s.error.empty())
        throw Error(s.error);
    if (ok != XML_STATUS_OK)
        throw Error(file + ": stack.xml line " + std::to_string(XML_GetCurrentLineNumber(s.parser)) + ", column " +
                    std::to_string(XML_GetCurrentColumnNumber(s.parser)) + ": " +
                    XML_ErrorString(XML_GetErrorCode(s.parser)));
    if (!s.sawImage)
        throw Error(file + ": stack.xml has no <image>");
    s.parser = nullptr;
    return s;
}

// The layer's PNG, its declared size checked before decoding, as BGRA with the layer's opacity in the alpha.
cv::Mat readLayerPng(const ZipReader& zip, const LayerEntry& e, const LayeredLimits& limits)
{
    const std::string what = "layer " + inQuotes(e.layer.path()) + " (" + e.src + ")";
    const std::vector<std::uint8_t> bytes = zip.read(e.src, what);
    const std::optional<cv::Size> declared = pngSize(bytes);
    if (!declared)
        throw Error(zip.file() + ": " + what + ": not a PNG");
    checkLayerSize(*declared, limits, zip.file(), what);
    cv::Mat image = decodeImage(bytes, cv::IMREAD_UNCHANGED);
    if (image.empty() || image.size() != *declared)
        throw Error(zip.file() + ": " + what + ": a corrupt PNG");
    if (image.depth() == CV_16U)
        image.convertTo(image, CV_8U, 1.0 / 257.0);
    if (image.depth() != CV_8U)
        throw Error(zip.file() + ": " + what + ": the PNG must be 8- or 16-bit");
    switch (image.channels()) {
    case 1: cv::cvtColor(image, image, cv::COLOR_GRAY2BGRA); break;
    case 3: cv::cvtColor(image, image, cv::COLOR_BGR2BGRA); break;
    case 4: break;
    default: throw Error(zip.file() + ": " + what + ": a PNG of " + std::to_string(image.channels()) + " channels");
    }
    if (e.opacity < 1.0) {
        std::vector<cv::Mat> ch;
        cv::split(image, ch);
        ch[3].convertTo(ch[3], CV_8U, e.opacity);
        cv::merge(ch, image);
    }
    return image;
}

} // namespace

LayeredImage readOpenRaster(const std::filesystem::path& path, const LayeredLimits& limits,
                            const StepProgress& progress)
{
    ZipReadLimits z;
    z.maxEntries = limits.maxLayers + 64; // the layers, mergedimage.png, thumbnails and the like
    z.maxTotalBytes = limits.maxFileBytes;
    // A PNG never needs much more than its raw pixels; stack.xml is small text.
    const std::int64_t maxPng = limits.maxPixels * 8 + (1 << 20);
    z.maxEntryBytes = [maxPng](const std::string& name) {
        return name == kMimetype ? 256 : name == kStack ? kMaxStackBytes : maxPng;
    };
    z.kind = "layered file";
    const ZipReader zip(path, z);
    const std::string file = zip.file();

    if (!zip.has(kMimetype))
        throw Error(file + ": not an OpenRaster file (no mimetype entry)");
    const std::vector<std::uint8_t> mime = zip.read(kMimetype, "the mimetype");
    std::string m(mime.begin(), mime.end());
    while (!m.empty() && std::isspace(static_cast<unsigned char>(m.back())))
        m.pop_back();
    if (m != "image/openraster")
        throw Error(file + ": not an OpenRaster file (mimetype is " + inQuotes(m) + ")");
    if (!zip.has(kStack))
        throw Error(file + ": an OpenRaster file needs stack.xml");
    StackParse stack = parseStack(zip.read(kStack, "the layer stack"), file, limits);

    LayeredImage out;
    out.file = file;
    out.canvas = stack.canvas;
    std::int64_t pixelBytes = 0;
    const auto total = static_cast<long long>(stack.layers.size());
    reportStep(progress, 0, total, file);
    for (auto& e : stack.layers) {
        if (!zip.has(e.src))
            throw Error(file + ": stack.xml line " + std::to_string(e.line) + ": layer " + inQuotes(e.layer.name) +
                        " names " + inQuotes(e.src) + ", which is not in the file");
        e.layer.image = readLayerPng(zip, e, limits);
        pixelBytes += static_cast<std::int64_t>(e.layer.image.total() * e.layer.image.elemSize());
        if (pixelBytes > limits.maxFileBytes)
            throw Error(file + ": the layers hold more than " + std::to_string(limits.maxFileBytes) +
                        " bytes of pixels");
        out.layers.push_back(std::move(e.layer));
        reportStep(progress, static_cast<long long>(out.layers.size()), total, file);
    }
    // The composite (OpenRaster requires it since 0.0.5) stands in for a missing neutral layer (LayerMapping.h).
    // It is optional here: a broken one is no reason to refuse the layers, it is just not offered.
    if (zip.has(kMerged)) {
        LayerEntry merged;
        merged.src = kMerged;
        merged.layer.name = kMerged;
        try {
            cv::Mat image = readLayerPng(zip, merged, limits);
            if (image.size() == out.canvas)
                out.merged = std::move(image);
        } catch (const Error&) {
        }
    }
    return out;
}

} // namespace coart
