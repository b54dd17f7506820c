#include "core/io/PngCodec.h"

#include <opencv2/imgcodecs.hpp> // the IMREAD_* / IMWRITE_* enums only

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <csetjmp>
#include <cstring>

namespace coart::png {

namespace {

constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
// OpenCV's limit on decoded images (CV_IO_MAX_IMAGE_PIXELS's default).
constexpr double kMaxPixels = 1 << 30;

std::uint32_t be32(const unsigned char* p)
{
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
}

bool hasChunk(const unsigned char* data, std::size_t size, const char* type)
{
    std::size_t at = 8;
    while (at + 8 <= size) {
        const std::uint32_t length = be32(data + at);
        if (std::memcmp(data + at + 4, type, 4) == 0)
            return true;
        if (std::memcmp(data + at + 4, "IEND", 4) == 0 || length > size)
            break;
        at += 12 + std::size_t(length);
    }
    return false;
}

struct Reader {
    const unsigned char* data;
    std::size_t size;
    std::size_t at = 0;
};

void readFromMemory(png_structp png, png_bytep out, png_size_t n)
{
    auto* r = static_cast<Reader*>(png_get_io_ptr(png));
    if (r->at + n > r->size)
        png_error(png, "PNG input buffer is incomplete");
    std::memcpy(out, r->data + r->at, n);
    r->at += n;
}

void appendToVector(png_structp png, png_bytep in, png_size_t n)
{
    auto* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
    out->insert(out->end(), in, in + n);
}

void noFlush(png_structp) {}

// Errors longjmp back to the caller's setjmp, without libpng's line on stderr: the caller's coart::Error (or
// OpenCV-like empty result) says what is wrong. Warnings are not a user's business.
[[noreturn]] void quietError(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void quietWarning(png_structp, png_const_charp) {}

bool isBigEndian()
{
    const std::uint16_t one = 1;
    return *reinterpret_cast<const unsigned char*>(&one) == 0;
}

// The header and the output type OpenCV 4.6's PngDecoder::readHeader gives (CV_8UC1/3/4, 16U for 16-bit).
// Kept free of C++ objects with destructors: png_error longjmps out of it.
bool readHeader(png_structp png, png_infop info, int& width, int& height, int& type, int& colourType, int& bitDepth)
{
    if (setjmp(png_jmpbuf(png)))
        return false;
    png_read_info(png, info);
    png_uint_32 w = 0, h = 0;
    png_get_IHDR(png, info, &w, &h, &bitDepth, &colourType, nullptr, nullptr, nullptr);
    if (w == 0 || h == 0 || double(w) * double(h) > kMaxPixels || w > 1u << 20 || h > 1u << 20)
        return false;
    width = int(w);
    height = int(h);
    int channels = 1;
    png_bytep trans = nullptr;
    int transCount = 0;
    png_color_16p transValues = nullptr;
    switch (colourType) {
    case PNG_COLOR_TYPE_RGB:
    case PNG_COLOR_TYPE_PALETTE:
        png_get_tRNS(png, info, &trans, &transCount, &transValues);
        channels = transCount > 0 ? 4 : 3;
        break;
    case PNG_COLOR_TYPE_GRAY_ALPHA:
    case PNG_COLOR_TYPE_RGB_ALPHA:
        channels = 4;
        break;
    default:
        channels = 1;
    }
    type = CV_MAKETYPE(bitDepth == 16 ? CV_16U : CV_8U, channels);
    return true;
}

// OpenCV 4.6's PngDecoder::readData: the same transformations in the same order, rows straight into `image`.
bool readRows(png_structp png, png_infop info, cv::Mat& image, int colourType, int bitDepth, png_bytepp rows)
{
    if (setjmp(png_jmpbuf(png)))
        return false;
    const bool colour = image.channels() > 1;
    if (image.depth() == CV_8U && bitDepth == 16)
        png_set_strip_16(png);
    else if (!isBigEndian())
        png_set_swap(png);
    if (image.channels() < 4)
        png_set_strip_alpha(png);
    else
        png_set_tRNS_to_alpha(png);
    if (colourType == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(png);
    if ((colourType & PNG_COLOR_MASK_COLOR) == 0 && bitDepth < 8)
        png_set_expand_gray_1_2_4_to_8(png);
    if ((colourType & PNG_COLOR_MASK_COLOR) && colour)
        png_set_bgr(png);
    else if (colour)
        png_set_gray_to_rgb(png);
    else
        png_set_rgb_to_gray(png, 1, 0.299, 0.587);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    for (int y = 0; y < image.rows; ++y)
        rows[y] = image.ptr(y);
    png_read_image(png, rows);
    png_read_end(png, nullptr);
    return true;
}

// OpenCV 4.6's PngEncoder::write. Kept free of C++ objects with destructors (see readHeader).
bool writeRows(png_structp png, png_infop info, const cv::Mat& image, int level, int strategy, png_bytepp rows)
{
    if (setjmp(png_jmpbuf(png)))
        return false;
    if (level >= 0) {
        png_set_compression_level(png, level);
    } else {
        // OpenCV's defaults, tuned for speed.
        png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
        png_set_compression_level(png, Z_BEST_SPEED);
    }
    png_set_compression_strategy(png, strategy);
    const int channels = image.channels();
    png_set_IHDR(png, info, png_uint_32(image.cols), png_uint_32(image.rows), image.depth() == CV_8U ? 8 : 16,
                 channels == 1   ? PNG_COLOR_TYPE_GRAY
                 : channels == 3 ? PNG_COLOR_TYPE_RGB
                                 : PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_set_bgr(png);
    if (!isBigEndian())
        png_set_swap(png);
    for (int y = 0; y < image.rows; ++y)
        rows[y] = const_cast<png_bytep>(image.ptr(y));
    png_write_image(png, rows);
    png_write_end(png, info);
    return true;
}

} // namespace

bool isPng(const unsigned char* data, std::size_t size)
{
    return size >= sizeof kSignature && std::memcmp(data, kSignature, sizeof kSignature) == 0;
}

bool decodesLikeOpenCv(const unsigned char* data, std::size_t size, int flags)
{
    if (!isPng(data, size))
        return false;
    if (flags == cv::IMREAD_UNCHANGED)
        return true;
    return flags == cv::IMREAD_COLOR && !hasChunk(data, size, "eXIf");
}

cv::Mat decode(const unsigned char* data, std::size_t size, int flags)
{
    if (!isPng(data, size))
        return {};
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, quietError, quietWarning);
    if (!png)
        return {};
    png_infop info = png_create_info_struct(png);
    Reader reader{data, size};
    png_set_read_fn(png, &reader, readFromMemory);
    int width = 0, height = 0, type = 0, colourType = 0, bitDepth = 0;
    cv::Mat image;
    if (info && readHeader(png, info, width, height, type, colourType, bitDepth)) {
        // IMREAD_COLOR: 8-bit BGR whatever the file (OpenCV's imdecode with flags > 0 and no ANYDEPTH).
        if (flags != cv::IMREAD_UNCHANGED)
            type = CV_8UC3;
        image.create(height, width, type);
        std::vector<png_bytep> rows(static_cast<std::size_t>(height));
        if (!readRows(png, info, image, colourType, bitDepth, rows.data()))
            image.release();
    }
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    return image;
}

bool encode(const cv::Mat& image, const std::vector<int>& params, std::vector<unsigned char>& bytes)
{
    const int channels = image.channels();
    if (image.empty() || (image.depth() != CV_8U && image.depth() != CV_16U) ||
        (channels != 1 && channels != 3 && channels != 4))
        return false;
    int level = -1;
    int strategy = cv::IMWRITE_PNG_STRATEGY_RLE;
    for (std::size_t i = 0; i + 1 < params.size(); i += 2) {
        if (params[i] == cv::IMWRITE_PNG_COMPRESSION) {
            strategy = cv::IMWRITE_PNG_STRATEGY_DEFAULT;
            level = std::clamp(params[i + 1], 0, Z_BEST_COMPRESSION);
        }
        if (params[i] == cv::IMWRITE_PNG_STRATEGY)
            strategy = params[i + 1];
        if (params[i] == cv::IMWRITE_PNG_BILEVEL && params[i + 1] != 0)
            return false; // 1-bit output: left to OpenCV
    }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, quietError, quietWarning);
    if (!png)
        return false;
    png_infop info = png_create_info_struct(png);
    std::vector<unsigned char> out;
    std::vector<png_bytep> rows(static_cast<std::size_t>(image.rows));
    png_set_write_fn(png, &out, appendToVector, noFlush);
    const bool ok = info && writeRows(png, info, image, level, strategy, rows.data());
    png_destroy_write_struct(&png, info ? &info : nullptr);
    if (ok)
        bytes = std::move(out);
    return ok;
}

} // namespace coart::png
