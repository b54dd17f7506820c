#include "db/ImageBlob.h"

#include "core/Error.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstring>

namespace coart::db {

namespace {

constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr int kMaxSide = 16384;

std::uint32_t bigEndian(const std::vector<std::uint8_t>& b, std::size_t at)
{
    return (std::uint32_t(b[at]) << 24) | (std::uint32_t(b[at + 1]) << 16) | (std::uint32_t(b[at + 2]) << 8) |
           std::uint32_t(b[at + 3]);
}

std::string sizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

cv::Mat decodeChecked(const std::vector<std::uint8_t>& blob, const std::string& what, cv::Size expected, int flags)
{
    const cv::Size stored = pngSize(blob, what);
    if (stored != expected)
        throw Error(what + ": stored image is " + sizeText(stored) + ", expected " + sizeText(expected));
    cv::Mat out;
    try {
        out = cv::imdecode(cv::Mat(1, static_cast<int>(blob.size()), CV_8U, const_cast<std::uint8_t*>(blob.data())),
                           flags);
    } catch (const cv::Exception&) {
        out.release();
    }
    if (out.empty() || out.size() != expected || out.depth() != CV_8U)
        throw Error(what + ": the stored PNG is damaged (cannot decode it)");
    return out;
}

} // namespace

std::vector<std::uint8_t> encodePng(const cv::Mat& image, const std::string& what)
{
    if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3 && image.channels() != 4))
        throw Error(what + ": an image must be non-empty 8-bit with 1, 3 or 4 channels");
    std::vector<std::uint8_t> out;
    if (!cv::imencode(".png", image, out, {cv::IMWRITE_PNG_COMPRESSION, 3}))
        throw Error(what + ": cannot encode the image as PNG");
    return out;
}

cv::Size pngSize(const std::vector<std::uint8_t>& blob, const std::string& what)
{
    // Signature (8) + IHDR length (4) + "IHDR" (4) + width (4) + height (4).
    if (blob.size() < 33 || std::memcmp(blob.data(), kSignature, 8) != 0 || std::memcmp(blob.data() + 12, "IHDR", 4) != 0)
        throw Error(what + ": not a PNG image");
    const std::uint32_t w = bigEndian(blob, 16), h = bigEndian(blob, 20);
    if (w == 0 || h == 0 || w > kMaxSide || h > kMaxSide)
        throw Error(what + ": PNG of " + std::to_string(w) + "x" + std::to_string(h) + " is outside 1.." +
                    std::to_string(kMaxSide));
    return {static_cast<int>(w), static_cast<int>(h)};
}

cv::Mat decodeBgraPng(const std::vector<std::uint8_t>& blob, const std::string& what, cv::Size expected)
{
    cv::Mat m = decodeChecked(blob, what, expected, cv::IMREAD_UNCHANGED);
    if (m.channels() == 4)
        return m;
    cv::Mat bgra;
    cv::cvtColor(m, bgra, m.channels() == 1 ? cv::COLOR_GRAY2BGRA : cv::COLOR_BGR2BGRA);
    return bgra;
}

cv::Mat1b decodeMaskPng(const std::vector<std::uint8_t>& blob, const std::string& what, cv::Size expected)
{
    return decodeChecked(blob, what, expected, cv::IMREAD_GRAYSCALE);
}

} // namespace coart::db
