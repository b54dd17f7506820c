#include "tests/support/PsdWriter.h"

#include <zlib.h>

#include <cstring>
#include <fstream>
#include <stdexcept>

namespace coart::test {

namespace {

using Bytes = std::vector<std::uint8_t>;

void put(Bytes& b, std::uint64_t v, int bytes)
{
    for (int i = bytes - 1; i >= 0; --i)
        b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void put(Bytes& b, const std::string& s) { b.insert(b.end(), s.begin(), s.end()); }
void put(Bytes& b, const Bytes& more) { b.insert(b.end(), more.begin(), more.end()); }
void padTo(Bytes& b, std::size_t from, std::size_t multiple)
{
    while ((b.size() - from) % multiple)
        b.push_back(0);
}

std::size_t rowBytes(int width, int depth)
{
    return depth == 1 ? (std::size_t(width) + 7) / 8 : std::size_t(width) * std::size_t(depth / 8);
}

// The plane's samples as stored: big-endian, rows of rowBytes.
Bytes stored(const PsdPlane& p, cv::Size size, int depth)
{
    if (p.samples.size() != std::size_t(size.area()))
        throw std::logic_error("PsdWriter: plane " + std::to_string(p.id) + " has " + std::to_string(p.samples.size()) +
                               " samples for " + std::to_string(size.area()) + " pixels");
    Bytes b;
    for (int y = 0; y < size.height; ++y) {
        if (depth == 1) {
            Bytes row(rowBytes(size.width, 1), 0);
            for (int x = 0; x < size.width; ++x)
                if (p.samples[std::size_t(y * size.width + x)] != 0)
                    row[std::size_t(x / 8)] |= static_cast<std::uint8_t>(0x80 >> (x % 8));
            put(b, row);
            continue;
        }
        for (int x = 0; x < size.width; ++x) {
            const double v = p.samples[std::size_t(y * size.width + x)];
            if (depth == 32) {
                const float f = static_cast<float>(v);
                std::uint32_t bits;
                std::memcpy(&bits, &f, 4);
                put(b, bits, 4);
            } else {
                put(b, static_cast<std::uint64_t>(v), depth / 8);
            }
        }
    }
    return b;
}

// PackBits of one row: runs of 3 or more equal bytes as repeats, the rest as literals, 128 at most each.
Bytes packBits(const std::uint8_t* row, std::size_t n)
{
    Bytes out;
    std::size_t i = 0;
    while (i < n) {
        std::size_t run = 1;
        while (i + run < n && run < 128 && row[i + run] == row[i])
            ++run;
        if (run >= 3) {
            out.push_back(static_cast<std::uint8_t>(257 - run));
            out.push_back(row[i]);
            i += run;
            continue;
        }
        std::size_t lit = 0;
        while (i + lit < n && lit < 128) {
            if (i + lit + 2 < n && row[i + lit] == row[i + lit + 1] && row[i + lit] == row[i + lit + 2])
                break;
            ++lit;
        }
        out.push_back(static_cast<std::uint8_t>(lit - 1));
        out.insert(out.end(), row + i, row + i + lit);
        i += lit;
    }
    return out;
}

Bytes deflated(const Bytes& in)
{
    uLongf size = compressBound(static_cast<uLong>(in.size()));
    Bytes out(size);
    if (compress2(out.data(), &size, in.data(), static_cast<uLong>(in.size()), 9) != Z_OK)
        throw std::runtime_error("PsdWriter: zlib failed");
    out.resize(size);
    return out;
}

// Photoshop's prediction, the encoder's side: each row's samples (8, 16 bits) or, at 32 bits, the row's bytes
// split into planes (first bytes of every float, then second bytes …), replaced by differences from the left.
Bytes predicted(Bytes b, int width, std::size_t rows, int depth)
{
    const std::size_t rb = rowBytes(width, depth), w = std::size_t(width);
    for (std::size_t r = 0; r < rows; ++r) {
        std::uint8_t* row = b.data() + r * rb;
        if (depth == 16) {
            for (std::size_t i = w; i-- > 1;) {
                const unsigned v = ((unsigned(row[2 * i]) << 8) | row[2 * i + 1]) -
                                   ((unsigned(row[2 * i - 2]) << 8) | row[2 * i - 1]);
                row[2 * i] = static_cast<std::uint8_t>(v >> 8);
                row[2 * i + 1] = static_cast<std::uint8_t>(v);
            }
            continue;
        }
        if (depth == 32) {
            const Bytes copy(row, row + rb);
            for (std::size_t i = 0; i < w; ++i)
                for (std::size_t k = 0; k < 4; ++k)
                    row[k * w + i] = copy[4 * i + k];
        }
        for (std::size_t i = rb; i-- > 1;)
            row[i] = static_cast<std::uint8_t>(row[i] - row[i - 1]);
    }
    return b;
}

// Rows of `rb` bytes (`rows` of them) compressed as `compression`, after the 2-byte compression field.
Bytes compressed(const Bytes& raw, int width, std::size_t rows, int depth, int compression, bool psb)
{
    Bytes out;
    out.reserve(raw.size() + 2); // also keeps GCC 12 from a false -Warray-bounds on the insert below
    put(out, std::uint64_t(compression), 2);
    const std::size_t rb = rowBytes(width, depth);
    switch (compression) {
    case 0:
        put(out, raw);
        break;
    case 1: {
        std::vector<Bytes> packed;
        for (std::size_t r = 0; r < rows; ++r)
            packed.push_back(packBits(raw.data() + r * rb, rb));
        for (const auto& p : packed)
            put(out, p.size(), psb ? 4 : 2);
        for (const auto& p : packed)
            put(out, p);
        break;
    }
    case 2:
        put(out, deflated(raw));
        break;
    default:
        put(out, deflated(predicted(raw, width, rows, depth)));
    }
    return out;
}

Bytes pascal(const std::string& name, std::size_t multiple)
{
    Bytes b;
    b.push_back(static_cast<std::uint8_t>(name.size()));
    put(b, name);
    padTo(b, 0, multiple);
    return b;
}

void block(Bytes& b, const std::string& key, const Bytes& data, bool wideLength, std::size_t pad)
{
    put(b, "8BIM");
    put(b, key);
    Bytes d = data;
    padTo(d, 0, pad);
    put(b, d.size(), wideLength ? 8 : 4);
    put(b, d);
}

// 'luni': UTF-16BE of `utf8` (BMP and surrogate pairs).
Bytes unicode(const std::string& utf8)
{
    std::vector<std::uint32_t> units;
    for (std::size_t i = 0; i < utf8.size();) {
        const auto c = static_cast<unsigned char>(utf8[i]);
        std::uint32_t cp;
        int more;
        if (c < 0x80) { cp = c; more = 0; }
        else if (c < 0xe0) { cp = c & 0x1f; more = 1; }
        else if (c < 0xf0) { cp = c & 0x0f; more = 2; }
        else { cp = c & 0x07; more = 3; }
        for (int k = 1; k <= more; ++k)
            cp = (cp << 6) | (static_cast<unsigned char>(utf8[i + std::size_t(k)]) & 0x3f);
        i += std::size_t(more) + 1;
        if (cp >= 0x10000) {
            units.push_back(0xd800 + ((cp - 0x10000) >> 10));
            units.push_back(0xdc00 + ((cp - 0x10000) & 0x3ff));
        } else {
            units.push_back(cp);
        }
    }
    Bytes b;
    put(b, units.size(), 4);
    for (auto u : units)
        put(b, u, 2);
    return b;
}

Bytes layerInfo(const PsdSpec& s)
{
    const bool psb = s.version == 2;
    Bytes records, data;
    for (const PsdLayerSpec& l : s.layers) {
        const bool pixels = l.kind == PsdLayerSpec::Kind::Pixels;
        const cv::Rect rect = pixels ? l.rect : cv::Rect();
        put(records, std::uint64_t(std::uint32_t(rect.y)), 4);
        put(records, std::uint64_t(std::uint32_t(rect.x)), 4);
        put(records, std::uint64_t(std::uint32_t(rect.y + rect.height)), 4);
        put(records, std::uint64_t(std::uint32_t(rect.x + rect.width)), 4);
        std::vector<PsdPlane> planes = l.channels;
        if (!pixels) // a group's record: empty channels, as Photoshop writes them
            planes = {PsdPlane{-1, {}}, PsdPlane{0, {}}, PsdPlane{1, {}}, PsdPlane{2, {}}};
        put(records, planes.size(), 2);
        for (const PsdPlane& p : planes) {
            const cv::Size size = p.id == -2 && l.maskRect       ? l.maskRect->size()
                                  : p.id == -3 && l.realMaskRect ? l.realMaskRect->size()
                                                                 : rect.size();
            const Bytes c = compressed(stored(p, size, s.depth), size.width, std::size_t(size.height), s.depth,
                                       s.compression, psb);
            put(records, std::uint64_t(std::uint16_t(p.id)), 2);
            put(records, c.size(), psb ? 8 : 4);
            put(data, c);
        }
        put(records, "8BIMnorm");
        records.push_back(static_cast<std::uint8_t>(l.opacity));
        records.push_back(0);
        records.push_back(l.hidden ? 0x02 : 0x00);
        records.push_back(0);
        Bytes extra;
        if (l.maskRect || l.realMaskRect) {
            const auto rectangle = [](Bytes& b, cv::Rect m) {
                for (int v : {m.y, m.x, m.y + m.height, m.x + m.width})
                    put(b, std::uint64_t(std::uint32_t(v)), 4);
            };
            Bytes m;
            rectangle(m, l.maskRect.value_or(cv::Rect()));
            m.push_back(static_cast<std::uint8_t>(l.maskDefault));
            m.push_back(static_cast<std::uint8_t>((l.maskDisabled ? 0x02 : 0x00) | (l.maskParameters ? 0x10 : 0x00)));
            if (l.maskParameters) {
                m.push_back(0x02); // a user mask feather: an 8-byte double
                put(m, 0x4010000000000000ull, 8); // 4.0
            }
            if (l.realMaskRect) {
                m.push_back(0); // the real mask's flags
                m.push_back(static_cast<std::uint8_t>(l.realMaskDefault));
                rectangle(m, *l.realMaskRect);
            } else if (m.size() == 18) {
                put(m, 0, 2); // the 20-byte form's padding
            }
            put(extra, m.size(), 4);
            put(extra, m);
        } else {
            put(extra, 0, 4);
        }
        put(extra, 0, 4); // blending ranges
        const std::string name = l.kind == PsdLayerSpec::Kind::GroupEnd ? "</Layer group>"
                                 : l.unicodeName                       ? "legacy"
                                                                       : l.name;
        put(extra, pascal(name, 4));
        if (l.unicodeName && l.kind != PsdLayerSpec::Kind::GroupEnd)
            block(extra, "luni", unicode(l.name), false, 2);
        if (!pixels) {
            Bytes d;
            put(d, l.kind == PsdLayerSpec::Kind::Group ? 1 : 3, 4);
            block(extra, "lsct", d, false, 2);
        }
        if (l.fill != 255)
            block(extra, "iOpa", Bytes{static_cast<std::uint8_t>(l.fill)}, false, 4);
        put(records, extra.size(), 4);
        put(records, extra);
    }
    Bytes out;
    const auto count = static_cast<std::int16_t>(s.layers.size());
    put(out, std::uint64_t(std::uint16_t(s.negativeLayerCount ? -count : count)), 2);
    put(out, records);
    put(out, data);
    return out;
}

} // namespace

PsdLayerSpec pixelLayer(const std::string& name, cv::Rect rect, std::vector<PsdPlane> channels)
{
    PsdLayerSpec l;
    l.name = name;
    l.rect = rect;
    l.channels = std::move(channels);
    return l;
}

PsdLayerSpec groupRecord(const std::string& name, bool hidden)
{
    PsdLayerSpec l;
    l.kind = PsdLayerSpec::Kind::Group;
    l.name = name;
    l.hidden = hidden;
    return l;
}

PsdLayerSpec groupEnd()
{
    PsdLayerSpec l;
    l.kind = PsdLayerSpec::Kind::GroupEnd;
    return l;
}

PsdPlane flatPlane(int id, cv::Size size, double value)
{
    return {id, std::vector<double>(std::size_t(size.area()), value)};
}

std::vector<std::uint8_t> psdBytes(const PsdSpec& s)
{
    const bool psb = s.version == 2;
    Bytes b;
    put(b, "8BPS");
    put(b, std::uint64_t(s.version), 2);
    put(b, 0, 6);
    put(b, s.merged.size(), 2);
    put(b, std::uint64_t(s.canvas.height), 4);
    put(b, std::uint64_t(s.canvas.width), 4);
    put(b, std::uint64_t(s.depth), 2);
    put(b, std::uint64_t(s.mode), 2);
    put(b, s.palette.size(), 4);
    put(b, s.palette);

    Bytes resources;
    const auto resource = [&](int id, const std::string& name, const Bytes& data) {
        put(resources, "8BIM");
        put(resources, std::uint64_t(id), 2);
        put(resources, pascal(name, 2));
        put(resources, data.size(), 4);
        put(resources, data);
        padTo(resources, 0, 2);
    };
    if (s.oddResource)
        resource(4000, "plug-in", Bytes{1, 2, 3, 4, 5});
    if (s.transparentIndex >= 0) {
        Bytes d;
        put(d, std::uint64_t(s.transparentIndex), 2);
        resource(1047, "", d);
    }
    if (s.realMerged) {
        Bytes d;
        put(d, 1, 4);
        d.push_back(*s.realMerged ? 1 : 0);
        resource(1057, "", d);
    }
    put(b, resources.size(), 4);
    put(b, resources);

    Bytes section;
    if (!s.layers.empty()) {
        Bytes info = layerInfo(s);
        padTo(info, 0, 4);
        if (s.layersInBlock) {
            put(section, 0, psb ? 8 : 4); // the layer info proper is empty
            put(section, 0, 4);           // global layer mask info
            block(section, s.depth == 16 ? "Lr16" : s.depth == 32 ? "Lr32" : "Layr", info, psb, 4);
        } else {
            put(section, info.size(), psb ? 8 : 4);
            put(section, info);
            put(section, 0, 4);
        }
    }
    put(b, section.size(), psb ? 8 : 4);
    put(b, section);

    Bytes merged;
    for (const PsdPlane& p : s.merged)
        put(merged, stored(p, s.canvas, s.depth));
    put(b, compressed(merged, s.canvas.width, s.merged.size() * std::size_t(s.canvas.height), s.depth, s.compression,
                      psb));
    return b;
}

void writePsdFile(const std::filesystem::path& file, const PsdSpec& spec)
{
    const Bytes b = psdBytes(spec);
    std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

} // namespace coart::test
