#pragma once
// ImageFile — cv::imread / imdecode / imwrite / imencode / haveImageReader for the programs. PNG and JPEG, every
// image the programs themselves read and write, go through core/io's PngCodec and JpegCodec (the same pixels and
// bytes as OpenCV's); anything else — TIFF, WebP, BMP, an EXIF-rotated photo, JPEG output — goes to OpenCV's
// imgcodecs in the media plugin, loaded only then (core/io/MediaPlugin.h). Same arguments, same results.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp> // the IMREAD_* / IMWRITE_* enums only: nothing here links libopencv_imgcodecs

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace coart {

/// cv::imread(file, flags). An empty Mat when the file is missing, unreadable or not an image.
cv::Mat readImage(const std::string& file, int flags = cv::IMREAD_COLOR);

/// cv::imdecode of `size` bytes at `data`. An empty Mat when they are not a readable image.
cv::Mat decodeImage(const void* data, std::size_t size, int flags = cv::IMREAD_COLOR);
inline cv::Mat decodeImage(const std::vector<std::uint8_t>& bytes, int flags = cv::IMREAD_COLOR)
{
    return decodeImage(bytes.data(), bytes.size(), flags);
}

/// cv::imwrite(file, image, params): the format from the extension. False when it could not be written.
bool writeImage(const std::string& file, const cv::Mat& image, const std::vector<int>& params = {});

/// cv::imencode(ext, image, bytes, params), ext as ".png".
bool encodeImage(const std::string& ext, const cv::Mat& image, std::vector<std::uint8_t>& bytes,
                 const std::vector<int>& params = {});

/// cv::haveImageReader(file): whether the file's first bytes are those of an image format OpenCV reads.
bool canReadImage(const std::string& file);

} // namespace coart
