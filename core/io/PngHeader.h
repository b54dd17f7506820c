#pragma once
// PngHeader — the size a PNG declares in its IHDR chunk, read before decoding so that a hostile file cannot make
// the decoder allocate an image larger than the caller allows (character packs, layered files).
#include <opencv2/core.hpp>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

namespace coart {

/// The width and height in the IHDR of `bytes`; nullopt when they do not start with a PNG signature and IHDR.
/// Sizes above 2^30 are clamped to 2^30 (any limit refuses them).
inline std::optional<cv::Size> pngSize(const std::vector<std::uint8_t>& bytes)
{
    static const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (bytes.size() < 33 || !std::equal(signature, signature + 8, bytes.begin()) || bytes[12] != 'I' ||
        bytes[13] != 'H' || bytes[14] != 'D' || bytes[15] != 'R')
        return std::nullopt;
    const auto word = [&](std::size_t at) {
        const std::uint32_t v = (std::uint32_t(bytes[at]) << 24) | (std::uint32_t(bytes[at + 1]) << 16) |
                                (std::uint32_t(bytes[at + 2]) << 8) | bytes[at + 3];
        return static_cast<int>(std::min<std::uint32_t>(v, 1u << 30));
    };
    return cv::Size(word(16), word(20));
}

} // namespace coart
