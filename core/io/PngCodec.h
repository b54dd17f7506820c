#pragma once
// PngCodec — PNG to and from cv::Mat with libpng, the library OpenCV's imgcodecs uses, making the same libpng
// calls OpenCV 4.6's PngDecoder / PngEncoder make, so a decoded image has the same pixels as cv::imdecode's and an
// encoded one the same bytes as cv::imencode's (tests/test_source compares both). It lets the programs read and
// write PNG — characters, packs, the actor's neutral reference, frames — without loading imgcodecs, whose
// dependencies (GDAL among them) are a third of the programs' start-up (core/io/MediaPlugin.h).
#include <opencv2/core.hpp>

#include <cstddef>
#include <vector>

namespace coart::png {

/// Whether `data` starts with PNG's signature.
bool isPng(const unsigned char* data, std::size_t size);

/// Whether decode() reproduces OpenCV for `data` with `flags`: cv::IMREAD_UNCHANGED or cv::IMREAD_COLOR, and for
/// IMREAD_COLOR no eXIf chunk (OpenCV may rotate by its orientation). Callers hand the other cases to OpenCV.
bool decodesLikeOpenCv(const unsigned char* data, std::size_t size, int flags);

/// cv::imdecode(data, flags) for a PNG (flags as decodesLikeOpenCv allows): 8- or 16-bit, 1, 3 or 4 channels
/// (BGR order). An empty Mat when the PNG is corrupt, truncated or larger than 2^30 pixels.
cv::Mat decode(const unsigned char* data, std::size_t size, int flags);

/// cv::imencode(".png", image, bytes, params): cv::IMWRITE_PNG_COMPRESSION and cv::IMWRITE_PNG_STRATEGY are
/// honoured, the rest ignored as OpenCV does. False (and `bytes` untouched) when `image` is not 8- or 16-bit
/// with 1, 3 or 4 channels, or libpng fails.
bool encode(const cv::Mat& image, const std::vector<int>& params, std::vector<unsigned char>& bytes);

} // namespace coart::png
