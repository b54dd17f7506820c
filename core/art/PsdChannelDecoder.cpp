#include "core/art/PsdChannelDecoder.h"

#include "core/Error.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace coart::psd {

namespace {

std::string n(std::uint64_t v) { return std::to_string(v); }

std::vector<std::uint8_t> raw(const std::uint8_t* data, std::size_t size, std::size_t bytes, const std::string& what)
{
    if (bytes > size)
        throw Error(what + ": truncated raw data (" + n(size) + " of " + n(bytes) + " bytes)");
    return {data, data + bytes};
}

// One PackBits row: a header byte h, then h + 1 literal bytes (h < 128) or one byte repeated 257 - h times
// (h > 128); 128 is a no-op. A row that decodes to more than its bytes is cut (some writers pad), one that
// decodes to fewer is refused.
void unpackRow(const std::uint8_t* in, std::size_t size, std::uint8_t* out, std::size_t bytes, std::int64_t row,
               const std::string& what)
{
    std::size_t i = 0, o = 0;
    while (o < bytes && i < size) {
        const int h = in[i++];
        if (h < 128) {
            const std::size_t count = std::min<std::size_t>(std::size_t(h) + 1, size - i);
            const std::size_t fits = std::min(count, bytes - o);
            std::memcpy(out + o, in + i, fits);
            o += fits;
            i += count;
        } else if (h > 128) {
            if (i >= size)
                break;
            const std::size_t fits = std::min<std::size_t>(257 - std::size_t(h), bytes - o);
            std::memset(out + o, in[i++], fits);
            o += fits;
        }
    }
    if (o < bytes)
        throw Error(what + ": PackBits row " + n(std::uint64_t(row)) + " decodes to " + n(o) + " of its " + n(bytes) +
                    " bytes");
}

std::vector<std::uint8_t> packBits(const std::uint8_t* data, std::size_t size, const RowLayout& l,
                                   std::int64_t wanted, const std::string& what)
{
    const int countBytes = l.psb ? 4 : 2;
    const std::uint64_t table = std::uint64_t(l.rows) * std::uint64_t(countBytes);
    if (table > size)
        throw Error(what + ": truncated PackBits row table (" + n(size) + " of " + n(table) + " bytes)");
    const std::size_t bytes = rowBytes(l.width, l.depth);
    // Any PackBits encoding of a row takes at least 2 bytes per 128: a shorter count is a lie, and refusing it
    // keeps the output below 64 times the input.
    const std::uint64_t shortest = 2 * ((bytes + 127) / 128);
    const auto countOf = [&](std::int64_t r) {
        std::uint64_t count = 0;
        for (int b = 0; b < countBytes; ++b)
            count = (count << 8) | data[std::size_t(r) * std::size_t(countBytes) + std::size_t(b)];
        return count;
    };
    // Every count checked before the output is allocated: its size is then bounded by the bytes present.
    std::uint64_t total = 0;
    for (std::int64_t r = 0; r < wanted; ++r) {
        const std::uint64_t count = countOf(r);
        if (count < shortest && bytes > 0)
            throw Error(what + ": PackBits row " + n(std::uint64_t(r)) + " declares " + n(count) +
                        " bytes, fewer than any encoding of " + n(bytes) + " bytes takes");
        total += count;
        if (total > size - table)
            throw Error(what + ": truncated PackBits data (row " + n(std::uint64_t(r)) + " runs past the end, " +
                        n(size) + " bytes in all)");
    }
    std::vector<std::uint8_t> out(bytes * static_cast<std::size_t>(wanted));
    std::uint64_t at = table;
    for (std::int64_t r = 0; r < wanted; ++r) {
        const std::uint64_t count = countOf(r);
        unpackRow(data + at, static_cast<std::size_t>(count), out.data() + std::size_t(r) * bytes, bytes, r, what);
        at += count;
    }
    return out;
}

// `bytes` inflated from `data`; `wholeStream`: they are all the stream holds, so its end is checked too.
std::vector<std::uint8_t> inflated(const std::uint8_t* data, std::size_t size, std::size_t bytes, bool wholeStream,
                                   const std::string& what)
{
    z_stream z{};
    if (inflateInit(&z) != Z_OK)
        throw Error(what + ": cannot start zlib");
    std::vector<std::uint8_t> out;
    // Grows with what zlib actually produces: a stream declaring a huge channel allocates no more than it holds.
    constexpr std::size_t kChunk = std::size_t(1) << 20;
    z.next_in = const_cast<Bytef*>(data);
    z.avail_in = static_cast<uInt>(std::min<std::size_t>(size, std::numeric_limits<uInt>::max()));
    int rc = Z_OK;
    while (out.size() < bytes && rc == Z_OK) {
        const std::size_t have = out.size();
        out.resize(std::min(bytes, have + std::max(kChunk, have)));
        z.next_out = out.data() + have;
        z.avail_out = static_cast<uInt>(out.size() - have);
        rc = inflate(&z, Z_NO_FLUSH);
        out.resize(out.size() - z.avail_out);
        if (rc == Z_BUF_ERROR && z.avail_in > 0)
            rc = Z_OK; // output space ran out: grow and go on
    }
    if (out.size() < bytes) {
        inflateEnd(&z);
        const std::string why = rc == Z_STREAM_END || rc == Z_BUF_ERROR ? "ends" : "is corrupt";
        throw Error(what + ": the ZIP data " + why + " after " + n(out.size()) + " of " + n(bytes) + " bytes");
    }
    if (wholeStream && rc != Z_STREAM_END) {
        // Every byte is there: the stream must end now (a file cut in its checksum is cut, not whole).
        std::uint8_t more = 0;
        z.next_out = &more;
        z.avail_out = 1;
        rc = inflate(&z, Z_FINISH);
        if (rc != Z_STREAM_END && z.avail_out == 1) {
            inflateEnd(&z);
            throw Error(what + ": the ZIP data is cut before the end of its stream");
        }
    }
    inflateEnd(&z);
    return out;
}

// Undoes ZIP prediction in place, row by row (see the header).
void unpredict(std::vector<std::uint8_t>& b, const RowLayout& l, std::int64_t wanted, const std::string& what)
{
    const std::size_t w = static_cast<std::size_t>(l.width), bytes = rowBytes(l.width, l.depth);
    std::vector<std::uint8_t> planes(l.depth == 32 ? bytes : 0);
    for (std::int64_t r = 0; r < wanted; ++r) {
        std::uint8_t* row = b.data() + std::size_t(r) * bytes;
        switch (l.depth) {
        case 8:
            for (std::size_t i = 1; i < bytes; ++i)
                row[i] = static_cast<std::uint8_t>(row[i] + row[i - 1]);
            break;
        case 16:
            for (std::size_t i = 1; i < w; ++i) {
                const unsigned v = ((unsigned(row[2 * i]) << 8) | row[2 * i + 1]) +
                                   ((unsigned(row[2 * i - 2]) << 8) | row[2 * i - 1]);
                row[2 * i] = static_cast<std::uint8_t>(v >> 8);
                row[2 * i + 1] = static_cast<std::uint8_t>(v);
            }
            break;
        case 32:
            for (std::size_t i = 1; i < bytes; ++i)
                row[i] = static_cast<std::uint8_t>(row[i] + row[i - 1]);
            std::memcpy(planes.data(), row, bytes);
            for (std::size_t i = 0; i < w; ++i)
                for (std::size_t k = 0; k < 4; ++k)
                    row[4 * i + k] = planes[k * w + i];
            break;
        default:
            throw Error(what + ": ZIP with prediction at depth " + std::to_string(l.depth) + " is not defined");
        }
    }
}

std::uint8_t srgb(float linear)
{
    // IEC 61966-2-1: the sRGB transfer function.
    const float v = linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

} // namespace

std::size_t rowBytes(int width, int depth)
{
    const auto w = static_cast<std::size_t>(width);
    return depth == 1 ? (w + 7) / 8 : w * static_cast<std::size_t>(depth / 8);
}

std::vector<std::uint8_t> decodeRows(const std::uint8_t* data, std::size_t size, int compression,
                                     const RowLayout& layout, std::int64_t wanted, const std::string& what)
{
    if (wanted < 0 || wanted > layout.rows || layout.width < 0)
        throw Error(what + ": " + n(std::uint64_t(std::max<std::int64_t>(wanted, 0))) + " rows wanted of " +
                    n(std::uint64_t(std::max<std::int64_t>(layout.rows, 0))));
    const std::size_t bytes = rowBytes(layout.width, layout.depth) * static_cast<std::size_t>(wanted);
    switch (compression) {
    case 0:
        return raw(data, size, bytes, what);
    case 1:
        return packBits(data, size, layout, wanted, what);
    case 2:
        return inflated(data, size, bytes, wanted == layout.rows, what);
    case 3: {
        std::vector<std::uint8_t> b = inflated(data, size, bytes, wanted == layout.rows, what);
        unpredict(b, layout, wanted, what);
        return b;
    }
    default:
        throw Error(what + ": compression " + std::to_string(compression) +
                    " is none of raw (0), PackBits (1), ZIP (2), ZIP with prediction (3)");
    }
}

cv::Mat eightBit(const std::vector<std::uint8_t>& rows, int width, int height, int depth, SampleKind kind,
                 std::int64_t firstRow)
{
    cv::Mat out(height, width, CV_8UC1);
    const std::size_t bytes = rowBytes(width, depth);
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* in = rows.data() + (std::size_t(firstRow) + std::size_t(y)) * bytes;
        std::uint8_t* o = out.ptr<std::uint8_t>(y);
        for (int x = 0; x < width; ++x) {
            switch (depth) {
            case 1:
                o[x] = (in[x / 8] >> (7 - x % 8)) & 1 ? 0 : 255;
                break;
            case 8:
                o[x] = in[x];
                break;
            case 16: {
                const unsigned v = (unsigned(in[2 * x]) << 8) | in[2 * x + 1];
                o[x] = static_cast<std::uint8_t>((v * 255 + 32767) / 65535);
                break;
            }
            default: {
                const std::uint32_t bits = (std::uint32_t(in[4 * x]) << 24) | (std::uint32_t(in[4 * x + 1]) << 16) |
                                           (std::uint32_t(in[4 * x + 2]) << 8) | in[4 * x + 3];
                float f;
                std::memcpy(&f, &bits, sizeof f);
                f = f > 0.0f ? std::min(f, 1.0f) : 0.0f; // NaN compares false: 0
                o[x] = kind == SampleKind::Colour ? srgb(f) : static_cast<std::uint8_t>(std::lround(f * 255.0f));
            }
            }
        }
    }
    return out;
}

} // namespace coart::psd
