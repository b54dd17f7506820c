#pragma once
// JpegCodec — JPEG to cv::Mat with libjpeg (libjpeg-turbo), the library OpenCV's imgcodecs uses, set up as OpenCV
// 4.6's JpegDecoder sets it up, so a photo decodes to the same pixels as cv::imread's (tests/test_source compares
// them) without loading imgcodecs (core/io/MediaPlugin.h). Writing JPEG is left to OpenCV: nothing in the
// programs writes JPEG on a path where start-up matters.
#include <opencv2/core.hpp>

#include <cstddef>

namespace coart::jpeg {

/// Whether `data` starts with JPEG's start-of-image marker.
bool isJpeg(const unsigned char* data, std::size_t size);

/// Whether decode() reproduces OpenCV for `data` with `flags`: cv::IMREAD_UNCHANGED or cv::IMREAD_COLOR, a
/// greyscale or YCbCr/RGB JPEG (not CMYK), with its Huffman tables (not a bare Motion-JPEG frame), and for
/// IMREAD_COLOR no EXIF orientation other than 1 (OpenCV rotates by it). Callers hand the other cases to OpenCV.
bool decodesLikeOpenCv(const unsigned char* data, std::size_t size, int flags);

/// cv::imdecode(data, flags) for a JPEG decodesLikeOpenCv accepts: CV_8UC3 BGR, or CV_8UC1 for a greyscale JPEG
/// with IMREAD_UNCHANGED. An empty Mat when the JPEG is corrupt or larger than 2^30 pixels.
cv::Mat decode(const unsigned char* data, std::size_t size, int flags);

} // namespace coart::jpeg
