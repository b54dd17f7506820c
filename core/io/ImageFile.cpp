#include "core/io/ImageFile.h"

#include "core/io/JpegCodec.h"
#include "core/io/PngCodec.h"
#include "core/io/VideoBackend.h"
#include "core/io/VideoSignature.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>

namespace coart {

namespace {

std::string lowerExtension(const std::string& name)
{
    const auto dot = name.find_last_of('.');
    std::string ext = dot == std::string::npos ? std::string() : name.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

bool readAll(const std::string& file, std::vector<unsigned char>& bytes)
{
    std::ifstream in(file, std::ios::binary);
    if (!in)
        return false;
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return !in.bad();
}

// PNG and JPEG that the codecs here decode exactly as OpenCV does (true, `image` set); false for the rest.
bool decodeHere(const unsigned char* p, std::size_t size, int flags, cv::Mat& image)
{
    if (png::decodesLikeOpenCv(p, size, flags)) {
        image = png::decode(p, size, flags);
        return true;
    }
    if (jpeg::decodesLikeOpenCv(p, size, flags)) {
        image = jpeg::decode(p, size, flags);
        return true;
    }
    return false;
}

} // namespace

cv::Mat readImage(const std::string& file, int flags)
{
    std::vector<unsigned char> bytes;
    if (!readAll(file, bytes))
        return {};
    cv::Mat image;
    if (decodeHere(bytes.data(), bytes.size(), flags, image))
        return image;
    return media::videoBackend().imread(file, flags);
}

cv::Mat decodeImage(const void* data, std::size_t size, int flags)
{
    const auto* p = static_cast<const unsigned char*>(data);
    cv::Mat image;
    if (size == 0 || decodeHere(p, size, flags, image))
        return image;
    return media::videoBackend().imdecode(std::vector<unsigned char>(p, p + size), flags);
}

bool encodeImage(const std::string& ext, const cv::Mat& image, std::vector<std::uint8_t>& bytes,
                 const std::vector<int>& params)
{
    if (lowerExtension(ext) == ".png" && png::encode(image, params, bytes))
        return true;
    return media::videoBackend().imencode(ext, image, bytes, params);
}

bool writeImage(const std::string& file, const cv::Mat& image, const std::vector<int>& params)
{
    std::vector<std::uint8_t> bytes;
    if (lowerExtension(file) != ".png" || !png::encode(image, params, bytes))
        return media::videoBackend().imwrite(file, image, params);
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return static_cast<bool>(out.flush());
}

bool canReadImage(const std::string& file)
{
    unsigned char head[12] = {};
    std::ifstream in(file, std::ios::binary);
    if (!in)
        return false;
    in.read(reinterpret_cast<char*>(head), sizeof head);
    const auto n = static_cast<std::size_t>(in.gcount());
    if (png::isPng(head, n) || jpeg::isJpeg(head, n))
        return true;
    if (isVideoContainer(head, n)) // no image: a video's first frame need not load imgcodecs to learn that
        return false;
    return media::videoBackend().haveImageReader(file);
}

} // namespace coart
