#pragma once
// ImageBlob — images in the project file as PNG blobs (character neutral faces, state samples, masks).
// Decoding is for untrusted files: the PNG signature and the IHDR width and height are checked against the size
// the record says the image has BEFORE the decoder runs, so a hostile blob cannot make us decode a huge image.
#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace coart::db {

/// PNG bytes of an 8-bit image (1, 3 or 4 channels). Throws coart::Error when `image` is empty or not 8-bit.
std::vector<std::uint8_t> encodePng(const cv::Mat& image, const std::string& what);

/// The width and height in a PNG's IHDR; throws coart::Error("<what>: ...") when the bytes are not a PNG.
cv::Size pngSize(const std::vector<std::uint8_t>& blob, const std::string& what);

/// Decodes to CV_8UC4 (BGRA; 3-channel PNGs get an opaque alpha) after checking it is `expected` in size.
cv::Mat decodeBgraPng(const std::vector<std::uint8_t>& blob, const std::string& what, cv::Size expected);
/// Decodes a mask to CV_8UC1 after checking it is `expected` in size.
cv::Mat1b decodeMaskPng(const std::vector<std::uint8_t>& blob, const std::string& what, cv::Size expected);

} // namespace coart::db
