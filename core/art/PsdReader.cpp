#include "core/art/PsdReader.h"

#include "core/Error.h"
#include "core/art/PsdChannelDecoder.h"
#include "core/art/PsdColour.h"
#include "core/art/PsdCursor.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>

namespace coart {

namespace {

namespace fs = std::filesystem;
using psd::PsdCursor;

struct Header {
    bool psb = false;
    int channels = 0;
    cv::Size canvas;
    int depth = 8;
    int mode = psd::Rgb;
};

// What the image resources say that the reader uses.
struct Resources {
    int transparentIndex = -1; ///< 1047: an indexed file's transparent palette entry
    bool realMerged = true;    ///< 1057's hasRealMergedData: false when saved without "Maximize Compatibility"
};

struct ChannelData {
    int id = 0;
    const std::uint8_t* data = nullptr; ///< its compression field, then the compressed rows
    std::size_t size = 0;
};

// Section divider types of 'lsct' / 'lsdk' (the specification's "Section divider setting").
enum Section { Pixels = 0, OpenGroup = 1, ClosedGroup = 2, GroupEnd = 3 };

// A layer mask: a rectangle of its own on the canvas, the colour it has outside it, and its flags.
struct LayerMask {
    bool present = false, disabled = false, inverted = false;
    bool parameters = false; ///< flag bit 4: mask parameters follow (the user mask only)
    cv::Rect rect;
    int outside = 0;
};

struct Record {
    cv::Rect rect;
    std::vector<ChannelData> channels;
    int opacity = 255, fill = 255;
    bool hidden = false;
    std::string name;
    int section = Pixels;
    LayerMask user; ///< channel -2
    LayerMask real; ///< channel -3: the pixel mask of a layer that also has a vector mask
};

std::string inQuotes(const std::string& s) { return "\"" + s + "\""; }

// A Pascal name's bytes (Photoshop's legacy, local encoding) as UTF-8, read as Latin-1: 'luni' holds the real
// name in every file Photoshop has written since version 5.
std::string latin1(const std::string& s)
{
    std::string out;
    for (unsigned char ch : s) {
        if (ch < 0x80) {
            out += static_cast<char>(ch);
        } else {
            out += static_cast<char>(0xc0 | (ch >> 6));
            out += static_cast<char>(0x80 | (ch & 0x3f));
        }
    }
    return out;
}

void appendUtf8(std::string& out, std::uint32_t cp)
{
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xc0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3f));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xe0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
        out += static_cast<char>(0x80 | (cp & 0x3f));
    } else {
        out += static_cast<char>(0xf0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3f));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
        out += static_cast<char>(0x80 | (cp & 0x3f));
    }
}

// 'luni': a 4-byte count of UTF-16BE code units, then the units (a trailing NUL dropped; a lone surrogate
// becomes U+FFFD).
std::string unicodeName(PsdCursor c)
{
    const std::uint32_t count = c.u32("Unicode layer name");
    c.need(std::uint64_t(count) * 2, "Unicode layer name");
    std::string out;
    for (std::uint32_t i = 0; i < count; ++i) {
        std::uint32_t u = c.u16("Unicode layer name");
        if (u >= 0xd800 && u < 0xdc00 && i + 1 < count) {
            const std::uint32_t lo = c.u16("Unicode layer name");
            ++i;
            u = lo >= 0xdc00 && lo < 0xe000 ? 0x10000 + ((u - 0xd800) << 10) + (lo - 0xdc00) : 0xfffd;
        } else if (u >= 0xd800 && u < 0xe000) {
            u = 0xfffd;
        }
        if (u == 0 && i + 1 == count)
            break;
        appendUtf8(out, u);
    }
    return out;
}

// The keys whose length is 8 bytes in a PSB (the specification's list under "Additional Layer Information").
bool wideKey(const std::string& key)
{
    static const char* const keys[] = {"LMsk", "Lr16", "Lr32", "Layr", "Mt16", "Mt32", "Mtrn",
                                       "Alph", "FMsk", "lnk2", "FEid", "FXid", "PxSD"};
    return std::any_of(std::begin(keys), std::end(keys), [&](const char* k) { return key == k; });
}

// Tagged blocks ("8BIM" or "8B64", a key, a length, the data) until `c` ends or holds something else; `use`
// sees each key and its data. Writers pad blocks to 2 or to 4 bytes: zero bytes before a signature are skipped.
template <typename Use>
void forEachTaggedBlock(PsdCursor& c, bool psb, Use use)
{
    for (;;) {
        for (int pad = 0; pad < 3 && c.remaining() > 0 && c.peek() == 0; ++pad)
            c.skip(1, "padding");
        if (c.remaining() < 12)
            return;
        const std::string sig = c.tag("additional layer information");
        if (sig != "8BIM" && sig != "8B64")
            return; // not a tagged block: what follows is not ours to read
        const std::string key = c.tag("additional layer information");
        const std::uint64_t length = c.length(psb && wideKey(key), "additional layer information");
        PsdCursor data = c.section(length, "additional layer information");
        use(key, data);
    }
}

Header readHeader(PsdCursor& c, const LayeredLimits& limits)
{
    const std::string& file = c.file();
    if (c.tag("header") != "8BPS")
        throw Error(file + ": not a PSD file (no 8BPS signature)");
    const auto version = c.u16("header");
    if (version != 1 && version != 2)
        throw Error(file + ": PSD version " + std::to_string(version) + " is neither PSD (1) nor PSB (2)");
    Header h;
    h.psb = version == 2;
    c.skip(6, "header");
    h.channels = c.u16("header");
    if (h.channels < 1 || h.channels > 56)
        throw Error(file + ": corrupt PSD header (" + std::to_string(h.channels) + " channels, not 1 to 56)");
    const auto height = c.u32("header"), width = c.u32("header");
    h.canvas = {static_cast<int>(std::min<std::uint32_t>(width, 1u << 30)),
                static_cast<int>(std::min<std::uint32_t>(height, 1u << 30))};
    checkLayerSize(h.canvas, limits, file, "the canvas");
    h.depth = c.u16("header");
    if (h.depth != 1 && h.depth != 8 && h.depth != 16 && h.depth != 32)
        throw Error(file + ": PSD depth " + std::to_string(h.depth) + " is not 1, 8, 16 or 32 bits");
    h.mode = c.u16("header");
    if (psd::colourChannels(h.mode) == 0)
        throw Error(file + ": the " + psd::colourModeName(h.mode) +
                    " colour mode is not supported (convert the file to RGB in Photoshop: Image > Mode > RGB Color)");
    const bool fits = h.mode == psd::Bitmap ? h.depth == 1
                      : h.depth == 1        ? false
                      : h.mode == psd::Indexed ? h.depth == 8
                      : h.mode == psd::Cmyk    ? h.depth != 32
                                               : true;
    if (!fits)
        throw Error(file + ": a " + std::to_string(h.depth) + "-bit " + psd::colourModeName(h.mode) +
                    " PSD is not a combination Photoshop writes");
    if (h.channels < psd::colourChannels(h.mode))
        throw Error(file + ": corrupt PSD header (" + std::to_string(h.channels) + " channels, " +
                    psd::colourModeName(h.mode) + " has " + std::to_string(psd::colourChannels(h.mode)) + ")");
    return h;
}

psd::Palette readPalette(PsdCursor& c, const Header& h)
{
    psd::Palette p;
    PsdCursor data = c.section(c.u32("colour mode data"), "colour mode data");
    if (h.mode == psd::Indexed) {
        if (data.remaining() < 768)
            throw Error(c.file() + ": indexed-colour PSD with a " + std::to_string(data.remaining()) +
                        "-byte palette (768 expected)");
        for (int k = 0; k < 3; ++k) // all the reds, then the greens, then the blues
            for (auto& entry : p.rgb)
                entry[static_cast<std::size_t>(k)] = data.u8("palette");
    }
    return p;
}

// Image resource blocks: "8BIM" (or another writer's signature), id, padded Pascal name, length, padded data.
// Only two are read; a malformed block ends the section without refusing the file (some writers' blocks were
// why ImageMagick refused files Photoshop opens).
Resources readResources(PsdCursor& c)
{
    Resources r;
    PsdCursor s = c.section(c.u32("image resources"), "image resources");
    try {
        while (s.remaining() >= 12) {
            s.tag("image resource");
            const auto id = s.u16("image resource");
            const auto nameLength = s.u8("image resource name");
            s.skip(nameLength + ((nameLength + 1) % 2), "image resource name"); // padded to even with its length
            const auto length = s.u32("image resource");
            PsdCursor data = s.section(length, "image resource");
            if (length % 2 && s.remaining() > 0)
                s.skip(1, "image resource padding");
            if (id == 1047 && length >= 2)
                r.transparentIndex = data.u16("transparency index");
            else if (id == 1057 && length >= 5) {
                data.skip(4, "version info");
                r.realMerged = data.u8("version info") != 0;
            }
        }
    } catch (const Error&) {
        // A block running past its section: the rest of the resources are unknown, the image is not.
    }
    return r;
}

// A mask's rectangle, default colour and flags: in that order for the user mask; the "real" one stores flags
// and default colour first. A mask whose rectangle makes no sense is ignored (present false).
LayerMask readMask(PsdCursor& c, bool real)
{
    LayerMask m;
    int flags = 0;
    if (real) {
        flags = c.u8("layer mask");
        m.outside = c.u8("layer mask");
    }
    const std::int64_t top = c.i32("layer mask"), left = c.i32("layer mask"), bottom = c.i32("layer mask"),
                       right = c.i32("layer mask");
    if (!real) {
        m.outside = c.u8("layer mask");
        flags = c.u8("layer mask");
    }
    m.present = bottom >= top && right >= left && bottom - top <= (1 << 30) && right - left <= (1 << 30) &&
                std::abs(left) <= (1 << 30) && std::abs(top) <= (1 << 30);
    if (m.present)
        m.rect = {static_cast<int>(left), static_cast<int>(top), static_cast<int>(right - left),
                  static_cast<int>(bottom - top)};
    m.disabled = (flags & 0x02) != 0;
    m.inverted = (flags & 0x04) != 0;
    m.parameters = !real && (flags & 0x10) != 0;
    return m;
}

Record readRecord(PsdCursor& c, const Header& h, int index)
{
    const std::string& file = c.file();
    const std::string what = file + ": layer record " + std::to_string(index);
    Record r;
    const std::int64_t top = c.i32("layer record"), left = c.i32("layer record"), bottom = c.i32("layer record"),
                       right = c.i32("layer record");
    if (bottom < top || right < left)
        throw Error(what + ": its bounds are inverted (" + std::to_string(left) + "," + std::to_string(top) + " to " +
                    std::to_string(right) + "," + std::to_string(bottom) + ")");
    if (right - left > (1 << 30) || bottom - top > (1 << 30) || std::abs(left) > (1 << 30) || std::abs(top) > (1 << 30))
        throw Error(what + ": its bounds are beyond any canvas");
    r.rect = {static_cast<int>(left), static_cast<int>(top), static_cast<int>(right - left),
              static_cast<int>(bottom - top)};
    const auto channels = c.u16("layer record");
    if (channels > 56)
        throw Error(what + ": " + std::to_string(channels) + " channels, more than a PSD may have (56)");
    for (int i = 0; i < channels; ++i) {
        ChannelData ch;
        ch.id = c.i16("layer record");
        // Held as a size_t: a length past what remains is cut to one byte more, which still runs past the
        // section when the channel data is read (and says so), without a 64-bit length overflowing size_t.
        ch.size = static_cast<std::size_t>(std::min<std::uint64_t>(c.length(h.psb, "layer record"), c.remaining() + 1));
        r.channels.push_back(ch);
    }
    if (const std::string sig = c.tag("layer record"); sig != "8BIM")
        throw Error(what + ": blend mode signature " + inQuotes(sig) + ", not \"8BIM\"");
    c.skip(4, "layer record"); // the blend mode
    r.opacity = c.u8("layer record");
    c.skip(1, "layer record"); // clipping
    r.hidden = (c.u8("layer record") & 0x02) != 0; // the specification's "bit 1 = visible" means hidden when set
    c.skip(1, "layer record");
    PsdCursor extra = c.section(c.u32("layer record"), "layer record's extra data");
    PsdCursor mask = extra.section(extra.u32("layer mask data"), "layer mask data");
    if (mask.remaining() >= 18) {
        r.user = readMask(mask, false);
        if (r.user.parameters) {
            const auto parameters = mask.u8("layer mask parameters");
            for (int bit = 0; bit < 4; ++bit) // densities (1 byte) and feathers (8 bytes), user then vector
                if (parameters & (1 << bit))
                    mask.skip(bit % 2 ? 8 : 1, "layer mask parameters");
        }
        if (mask.remaining() >= 18)
            r.real = readMask(mask, true);
    }
    extra.skip(extra.u32("layer blending ranges"), "layer blending ranges");
    const auto nameLength = extra.u8("layer name");
    std::string name(reinterpret_cast<const char*>(extra.here()), std::min<std::size_t>(nameLength, extra.remaining()));
    extra.skip(nameLength, "layer name");
    extra.skip(std::min<std::size_t>((4 - (nameLength + 1) % 4) % 4, extra.remaining()), "layer name"); // to 4
    r.name = latin1(name);
    forEachTaggedBlock(extra, h.psb, [&](const std::string& key, PsdCursor& data) {
        if (key == "luni")
            r.name = unicodeName(data);
        else if ((key == "lsct" || key == "lsdk") && data.remaining() >= 4)
            r.section = static_cast<int>(data.u32("section divider"));
        else if (key == "iOpa" && data.remaining() >= 1)
            r.fill = data.u8("fill opacity");
    });
    return r;
}

// The layer info structure (a layer count, the records, then each record's channel data), either the layer
// info section or the content of an 'Lr16' / 'Lr32' / 'Layr' block. A negative count says the merged image's
// first extra channel is its transparency.
std::vector<Record> readLayerInfo(PsdCursor c, const Header& h, const LayeredLimits& limits, bool& mergedAlpha)
{
    const std::string& file = c.file();
    if (c.remaining() < 2)
        return {};
    const int declared = c.i16("layer count");
    mergedAlpha = mergedAlpha || declared < 0;
    const int count = std::abs(declared);
    if (count > limits.maxLayers)
        throw Error(file + ": " + std::to_string(count) + " layers, more than the " + std::to_string(limits.maxLayers) +
                    " allowed");
    std::vector<Record> records;
    for (int i = 0; i < count; ++i)
        records.push_back(readRecord(c, h, i));
    for (std::size_t i = 0; i < records.size(); ++i)
        for (ChannelData& ch : records[i].channels) {
            PsdCursor data = c.section(ch.size, "layer channel data");
            ch.data = data.here();
        }
    return records;
}

std::string layerWhat(const std::string& file, const Record& r)
{
    return file + ": layer " + inQuotes(r.name);
}

// One channel's 8-bit plane of `size`, or an error naming it.
cv::Mat channelPlane(const ChannelData& ch, cv::Size size, const Header& h, psd::SampleKind kind,
                     const std::string& what)
{
    const std::string where = what + ": channel " + std::to_string(ch.id);
    if (ch.size < 2)
        throw Error(where + ": no compression field (" + std::to_string(ch.size) + " bytes)");
    const int compression = (ch.data[0] << 8) | ch.data[1];
    const psd::RowLayout layout{size.width, h.depth, size.height, h.psb};
    const std::vector<std::uint8_t> rows =
        psd::decodeRows(ch.data + 2, ch.size - 2, compression, layout, size.height, where);
    return psd::eightBit(rows, size.width, size.height, h.depth, kind);
}

const ChannelData* channel(const Record& r, int id)
{
    for (const auto& ch : r.channels)
        if (ch.id == id)
            return &ch;
    return nullptr;
}

// alpha x mask x opacity x fill, each in 0..255, rounded once.
void applyAlpha(cv::Mat& bgra, const Record& r, const cv::Mat& transparency, const LayerMask& maskInfo,
                const cv::Mat& mask)
{
    const unsigned opacity = static_cast<unsigned>(r.opacity) * static_cast<unsigned>(r.fill);
    for (int y = 0; y < bgra.rows; ++y) {
        auto* o = bgra.ptr<cv::Vec4b>(y);
        for (int x = 0; x < bgra.cols; ++x) {
            unsigned a = transparency.empty() ? 255u : transparency.at<std::uint8_t>(y, x);
            a = (a * std::min(unsigned(o[x][3]), 255u) + 127) / 255; // the indexed transparent entry
            unsigned m = 255;
            if (!mask.empty()) {
                // 64-bit: a layer and its mask may lie 2^30 pixels apart on either side of the canvas.
                const std::int64_t mx = std::int64_t(x) + r.rect.x - maskInfo.rect.x,
                                   my = std::int64_t(y) + r.rect.y - maskInfo.rect.y;
                m = mx >= 0 && my >= 0 && mx < mask.cols && my < mask.rows
                        ? mask.at<std::uint8_t>(static_cast<int>(my), static_cast<int>(mx))
                        : unsigned(maskInfo.outside) & 255u;
                if (maskInfo.inverted)
                    m = 255 - m;
            }
            o[x][3] = static_cast<std::uint8_t>((std::uint64_t(a) * m * opacity + 8290687) / 16581375);
        }
    }
}

Layer decodeLayer(const Record& r, const Header& h, const psd::Palette& palette, const LayeredLimits& limits,
                  const std::string& file)
{
    const std::string what = layerWhat(file, r);
    // ImageMagick writes a file whose merged image is grey as grayscale with RGB layers (channels 0, 1, 2), and
    // reads them back as RGB: so does this reader. Photoshop never writes such a layer.
    const int mode = h.mode == psd::Grayscale && channel(r, 1) && channel(r, 2) ? int(psd::Rgb) : h.mode;
    std::vector<cv::Mat> planes;
    for (int id = 0; id < psd::colourChannels(mode); ++id) {
        const ChannelData* ch = channel(r, id);
        if (!ch)
            throw Error(what + ": no colour channel " + std::to_string(id) + " (a " + psd::colourModeName(mode) +
                        " layer has " + std::to_string(psd::colourChannels(mode)) + ")");
        planes.push_back(channelPlane(*ch, r.rect.size(), h, psd::SampleKind::Colour, what));
    }
    Layer l;
    l.name = r.name;
    l.offset = r.rect.tl();
    l.image = psd::bgraOf(mode, planes, palette);
    cv::Mat transparency, mask;
    if (const ChannelData* ch = channel(r, -1))
        transparency = channelPlane(*ch, r.rect.size(), h, psd::SampleKind::Linear, what);
    // A layer with a vector mask and a pixel mask keeps the pixel one as the "real" mask (-3); the vector mask
    // itself is not drawn.
    const bool real = channel(r, -3) && r.real.present;
    const LayerMask& info = real ? r.real : r.user;
    if (const ChannelData* ch = channel(r, real ? -3 : -2); ch && info.present && !info.disabled && !info.rect.empty()) {
        checkLayerSize(info.rect.size(), limits, file, "layer " + inQuotes(r.name) + "'s mask");
        mask = channelPlane(*ch, info.rect.size(), h, psd::SampleKind::Linear, what + "'s mask");
    }
    applyAlpha(l.image, r, transparency, info, mask);
    return l;
}

// The merged image: every channel stored in turn as one plane `channels` x height rows tall.
cv::Mat readMerged(PsdCursor& c, const Header& h, const psd::Palette& palette, bool alpha)
{
    const std::string& file = c.file();
    const int compression = c.u16("merged image data");
    const int colours = psd::colourChannels(h.mode);
    const int wanted = colours + (alpha && h.channels > colours ? 1 : 0);
    const psd::RowLayout layout{h.canvas.width, h.depth, std::int64_t(h.channels) * h.canvas.height, h.psb};
    // Raw and PackBits data say how long they are: a file cut inside them is named as truncated.
    if (compression == 0) {
        c.need(psd::rowBytes(h.canvas.width, h.depth) * std::uint64_t(layout.rows), "merged image data");
    } else if (compression == 1) {
        PsdCursor table = c;
        std::uint64_t total = 0;
        for (std::int64_t r = 0; r < layout.rows; ++r)
            total += table.read(h.psb ? 4 : 2, "merged image's row table");
        table.need(total, "merged image data");
    }
    const std::vector<std::uint8_t> rows = psd::decodeRows(c.here(), c.remaining(), compression, layout,
                                                           std::int64_t(wanted) * h.canvas.height,
                                                           file + ": the merged image");
    std::vector<cv::Mat> planes;
    for (int k = 0; k < colours; ++k)
        planes.push_back(psd::eightBit(rows, h.canvas.width, h.canvas.height, h.depth, psd::SampleKind::Colour,
                                       std::int64_t(k) * h.canvas.height));
    cv::Mat out = psd::bgraOf(h.mode, planes, palette);
    if (wanted > colours) {
        const cv::Mat a = psd::eightBit(rows, h.canvas.width, h.canvas.height, h.depth, psd::SampleKind::Linear,
                                        std::int64_t(colours) * h.canvas.height);
        cv::Mat ch[4];
        cv::split(out, ch);
        ch[3] = cv::min(ch[3], a);
        cv::merge(ch, 4, out);
    }
    return out;
}

std::vector<std::uint8_t> readWholeFile(const fs::path& path, const LayeredLimits& limits)
{
    const std::string file = path.string();
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (ec)
        throw Error(file + ": cannot read the PSD file (" + ec.message() + ")");
    if (static_cast<std::int64_t>(size) > limits.maxFileBytes)
        throw Error(file + ": " + std::to_string(size) + " bytes, larger than the " +
                    std::to_string(limits.maxFileBytes) + " allowed");
    std::ifstream in(path, std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.eof() && in.fail())
        throw Error(file + ": cannot read the PSD file");
    return bytes;
}

} // namespace

LayeredImage readPsd(const fs::path& path, const LayeredLimits& limits, const StepProgress& progress)
{
    const std::string file = path.string();
    const std::vector<std::uint8_t> bytes = readWholeFile(path, limits);
    PsdCursor c(bytes.data(), bytes.size(), file);
    const Header h = readHeader(c, limits);
    psd::Palette palette = readPalette(c, h);
    const Resources resources = readResources(c);
    palette.transparent = resources.transparentIndex;

    bool mergedAlpha = false;
    std::vector<Record> records;
    PsdCursor layerAndMask = c.section(c.length(h.psb, "layer and mask section"), "layer and mask section");
    if (!layerAndMask.atEnd()) {
        records = readLayerInfo(layerAndMask.section(layerAndMask.length(h.psb, "layer info"), "layer info"), h,
                                limits, mergedAlpha);
        if (layerAndMask.remaining() >= 4)
            layerAndMask.skip(layerAndMask.u32("global layer mask info"), "global layer mask info");
        // 16- and 32-bit files keep their layers in a block here, the layer info above being empty.
        forEachTaggedBlock(layerAndMask, h.psb, [&](const std::string& key, PsdCursor& data) {
            if ((key == "Lr16" || key == "Lr32" || key == "Layr") && records.empty())
                records = readLayerInfo(data, h, limits, mergedAlpha);
        });
    }
    reportStep(progress, 0, static_cast<long long>(records.size()), file);

    LayeredImage out;
    out.file = file;
    out.canvas = h.canvas;
    // Without layers an extra channel is the image's transparency, as every reader takes it.
    const cv::Mat merged = readMerged(c, h, palette, mergedAlpha || records.empty());
    if (records.empty() || resources.realMerged)
        out.merged = merged;

    // Records are stored bottom first; a group is its end marker, its layers, then its own record (with its
    // name and visibility). Read from the top, a group opens before its layers and closes after them.
    std::vector<std::pair<std::string, bool>> groups;
    std::int64_t pixelBytes = 0;
    long long done = 0;
    for (auto r = records.rbegin(); r != records.rend(); ++r) {
        reportStep(progress, done++, static_cast<long long>(records.size()), file);
        if (r->section == OpenGroup || r->section == ClosedGroup) {
            groups.emplace_back(r->name, !r->hidden);
            continue;
        }
        if (r->section == GroupEnd) {
            if (!groups.empty())
                groups.pop_back();
            continue;
        }
        if (r->rect.empty())
            continue; // an empty layer, or an adjustment layer's record
        // Checked before decoding, so that the layers' pixels never exceed the limit even for a moment.
        checkLayerSize(r->rect.size(), limits, file, "layer " + inQuotes(r->name));
        pixelBytes += std::int64_t(r->rect.width) * r->rect.height * 4;
        if (pixelBytes > limits.maxFileBytes)
            throw Error(file + ": the layers hold more than " + std::to_string(limits.maxFileBytes) +
                        " bytes of pixels");
        Layer l = decodeLayer(*r, h, palette, limits, file);
        l.visible = !r->hidden;
        for (const auto& [name, visible] : groups) {
            l.groups.push_back(name);
            l.visible = l.visible && visible;
        }
        out.layers.push_back(std::move(l));
    }
    reportStep(progress, static_cast<long long>(records.size()), static_cast<long long>(records.size()), file);
    if (records.empty()) {
        Layer background;
        background.name = "background";
        background.image = merged;
        out.layers.push_back(std::move(background));
    }
    return out;
}

} // namespace coart
