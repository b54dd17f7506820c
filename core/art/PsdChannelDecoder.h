#pragma once
// PsdChannelDecoder — the pixel rows of one PSD/PSB channel (or of the merged image, whose channels are stored
// one after the other as one tall plane) decoded from the file's four compressions, then brought to 8 bits.
// Adobe's "Photoshop File Formats Specification" (compression 0 raw, 1 PackBits with a table of row byte counts
// of 2 bytes, 4 in a PSB, 2 ZIP, 3 ZIP with prediction) plus what the specification leaves out and Photoshop
// writes: prediction is a delta per row of 8-bit bytes or 16-bit big-endian samples, and for 32-bit float the
// row's bytes are first split into planes (all first bytes of the row's floats, then all second bytes, …) and
// then delta-coded bytewise.
//
// Hostile input: nothing is allocated that the compressed bytes cannot fill. Raw data must be in the file;
// PackBits rows must be at least as long as any encoding of a row can be (2 bytes per 128), so the output is at
// most 64 times the input; ZIP output grows as zlib produces it and stops at the expected size.
#include <opencv2/core.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace coart::psd {

/// What a channel's stored rows look like.
struct RowLayout {
    int width = 0;           ///< samples per row
    int depth = 8;           ///< bits per sample: 1, 8, 16 or 32
    std::int64_t rows = 0;   ///< rows stored (the merged image: channels x height)
    bool psb = false;        ///< PackBits row counts are 4 bytes
};

/// Bytes of one stored row: (width + 7) / 8 at depth 1, else width x depth / 8.
std::size_t rowBytes(int width, int depth);

/// The first `wanted` rows of the channel whose data (after its 2-byte compression field) is `data` of `size`
/// bytes, decoded to their big-endian samples (rowBytes each, prediction undone). `compression` is the file's
/// field. Throws coart::Error starting with `what` ("FILE: layer \"eyes\": channel 1") saying what is wrong.
std::vector<std::uint8_t> decodeRows(const std::uint8_t* data, std::size_t size, int compression,
                                     const RowLayout& layout, std::int64_t wanted, const std::string& what);

/// How a channel's samples become 8-bit values.
enum class SampleKind {
    Colour, ///< a colour or grey value: 32-bit float is linear light, encoded to sRGB
    Linear  ///< transparency, a mask, an index: 32-bit float scaled as is
};

/// `height` rows of `width` samples from `rows` (as decodeRows returns them), starting at row `firstRow`, as a
/// CV_8UC1 image: 1-bit set bits black (0) and clear white (255), 8-bit as is, 16-bit rounded to nearest
/// (v x 255 / 65535), 32-bit clamped to [0, 1] (NaN as 0), sRGB-encoded for colour, then rounded.
cv::Mat eightBit(const std::vector<std::uint8_t>& rows, int width, int height, int depth, SampleKind kind,
                 std::int64_t firstRow = 0);

} // namespace coart::psd
