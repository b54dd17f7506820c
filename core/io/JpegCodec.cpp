#include "core/io/JpegCodec.h"

#include <opencv2/imgcodecs.hpp> // the IMREAD_* enums only

#include <csetjmp>
#include <cstdio> // jpeglib.h needs FILE
#include <cstring>
#include <vector>

#include <jpeglib.h>

namespace coart::jpeg {

namespace {

constexpr double kMaxPixels = 1 << 30; // OpenCV's limit (CV_IO_MAX_IMAGE_PIXELS's default)

struct ErrorManager {
    jpeg_error_mgr pub;
    std::jmp_buf jump;
};

void errorExit(j_common_ptr info) { std::longjmp(reinterpret_cast<ErrorManager*>(info->err)->jump, 1); }
void noMessage(j_common_ptr) {}

std::uint16_t read16(const unsigned char* p, bool bigEndian)
{
    return bigEndian ? std::uint16_t((p[0] << 8) | p[1]) : std::uint16_t((p[1] << 8) | p[0]);
}

std::uint32_t read32(const unsigned char* p, bool bigEndian)
{
    return bigEndian ? (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3]
                     : (std::uint32_t(p[3]) << 24) | (std::uint32_t(p[2]) << 16) | (std::uint32_t(p[1]) << 8) | p[0];
}

// The orientation tag (0x0112) of IFD0 in an APP1 "Exif" segment's TIFF structure; 1 (upright) when absent.
int exifOrientation(const unsigned char* tiff, std::size_t size)
{
    if (size < 8 || !((tiff[0] == 'I' && tiff[1] == 'I') || (tiff[0] == 'M' && tiff[1] == 'M')))
        return 1;
    const bool be = tiff[0] == 'M';
    const std::uint32_t ifd = read32(tiff + 4, be);
    if (ifd + 2 > size)
        return 1;
    const unsigned entries = read16(tiff + ifd, be);
    for (unsigned i = 0; i < entries; ++i) {
        const std::size_t at = ifd + 2 + std::size_t(i) * 12;
        if (at + 12 > size)
            break;
        if (read16(tiff + at, be) == 0x0112)
            return read16(tiff + at + 8, be);
    }
    return 1;
}

// Walks the markers before the first scan: EXIF orientation, Huffman tables present, component count at the frame.
struct Markers {
    int orientation = 1;
    bool huffmanTables = false;
    int components = 0;
};

Markers scanMarkers(const unsigned char* data, std::size_t size)
{
    Markers m;
    std::size_t at = 2;
    while (at + 4 <= size && data[at] == 0xFF) {
        const unsigned char marker = data[at + 1];
        if (marker == 0xFF) { // fill byte
            ++at;
            continue;
        }
        if (marker == 0xDA || marker == 0xD9) // start of scan, end of image
            break;
        const std::size_t length = (std::size_t(data[at + 2]) << 8) | data[at + 3];
        if (length < 2 || at + 2 + length > size)
            break;
        const unsigned char* body = data + at + 4;
        const std::size_t bodySize = length - 2;
        if (marker == 0xE1 && bodySize > 6 && std::memcmp(body, "Exif\0\0", 6) == 0)
            m.orientation = exifOrientation(body + 6, bodySize - 6);
        else if (marker == 0xC4)
            m.huffmanTables = true;
        else if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC && bodySize >= 6)
            m.components = body[5];
        at += 2 + length;
    }
    return m;
}

// OpenCV 4.6's JpegDecoder::readHeader + readData: BGR straight out of libjpeg-turbo (JCS_EXT_BGR) for colour,
// JCS_GRAYSCALE for a greyscale JPEG read unchanged. Free of C++ objects with destructors: errors longjmp out.
bool decodeInto(jpeg_decompress_struct& info, ErrorManager& error, const unsigned char* data, std::size_t size,
                int flags, cv::Mat& image, std::vector<unsigned char*>& rows)
{
    if (setjmp(error.jump))
        return false;
    jpeg_mem_src(&info, data, static_cast<unsigned long>(size));
    jpeg_read_header(&info, TRUE);
    info.scale_num = 1;
    info.scale_denom = 1;
    jpeg_calc_output_dimensions(&info);
    if (info.image_width == 0 || info.image_height == 0 ||
        double(info.image_width) * double(info.image_height) > kMaxPixels || info.num_components == 4)
        return false;
    const bool colour = flags != cv::IMREAD_UNCHANGED || info.num_components > 1;
    info.out_color_space = colour ? JCS_EXT_BGR : JCS_GRAYSCALE;
    info.out_color_components = colour ? 3 : 1;
    jpeg_start_decompress(&info);
    image.create(int(info.output_height), int(info.output_width), colour ? CV_8UC3 : CV_8UC1);
    rows.resize(1);
    while (info.output_scanline < info.output_height) {
        rows[0] = image.ptr(int(info.output_scanline));
        jpeg_read_scanlines(&info, rows.data(), 1);
    }
    jpeg_finish_decompress(&info);
    return true;
}

} // namespace

bool isJpeg(const unsigned char* data, std::size_t size)
{
    return size >= 3 && data[0] == 0xFF && data[1] == 0xD8 && data[2] == 0xFF;
}

bool decodesLikeOpenCv(const unsigned char* data, std::size_t size, int flags)
{
    if (!isJpeg(data, size) || (flags != cv::IMREAD_UNCHANGED && flags != cv::IMREAD_COLOR))
        return false;
    const Markers m = scanMarkers(data, size);
    if (!m.huffmanTables || m.components == 4 || m.components == 0)
        return false;
    return flags == cv::IMREAD_UNCHANGED || m.orientation == 1;
}

cv::Mat decode(const unsigned char* data, std::size_t size, int flags)
{
    if (!isJpeg(data, size))
        return {};
    jpeg_decompress_struct info{};
    ErrorManager error{};
    info.err = jpeg_std_error(&error.pub);
    error.pub.error_exit = errorExit;
    error.pub.output_message = noMessage;
    jpeg_create_decompress(&info);
    cv::Mat image;
    std::vector<unsigned char*> rows;
    if (!decodeInto(info, error, data, size, flags, image, rows))
        image.release();
    jpeg_destroy_decompress(&info);
    return image;
}

} // namespace coart::jpeg
