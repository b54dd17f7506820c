#include "core/art/PsdReader.h"

#include "core/Error.h"

#include <Magick++.h>

#include <fstream>
#include <iterator>
#include <list>
#include <mutex>

namespace coart {

namespace {

namespace fs = std::filesystem;

// Big-endian fields of the PSD header and section lengths, each read checking that the file has the bytes.
class PsdCursor {
public:
    PsdCursor(const std::vector<std::uint8_t>& bytes, std::string file) : b_(bytes), file_(std::move(file)) {}
    std::uint64_t read(int bytes, const char* what)
    {
        need(static_cast<std::uint64_t>(bytes), what);
        std::uint64_t v = 0;
        for (int i = 0; i < bytes; ++i)
            v = (v << 8) | b_[at_++];
        return v;
    }
    void skip(std::uint64_t bytes, const char* what)
    {
        need(bytes, what);
        at_ += static_cast<std::size_t>(bytes);
    }

private:
    void need(std::uint64_t bytes, const char* what) const
    {
        if (bytes > b_.size() - at_)
            throw Error(file_ + ": truncated PSD (the " + std::string(what) + " runs past the end of the file at byte " +
                        std::to_string(b_.size()) + ")");
    }
    const std::vector<std::uint8_t>& b_;
    std::string file_;
    std::size_t at_ = 0;
};

struct PsdHeader {
    cv::Size canvas;
    int layers = 0; ///< layer records in the layer section (0: a flattened PSD)
};

// The header and the layer count, read by hand (Adobe's "Photoshop File Formats Specification": header, colour
// mode data, image resources, layer and mask information).
PsdHeader readHeader(const std::vector<std::uint8_t>& bytes, const std::string& file, const LayeredLimits& limits)
{
    PsdCursor c(bytes, file);
    if (c.read(4, "signature") != 0x38425053) // "8BPS"
        throw Error(file + ": not a PSD file");
    const auto version = c.read(2, "header");
    if (version != 1 && version != 2)
        throw Error(file + ": PSD version " + std::to_string(version) + " is neither PSD (1) nor PSB (2)");
    c.skip(6, "header");
    const auto channels = c.read(2, "header");
    PsdHeader h;
    const auto height = c.read(4, "header"), width = c.read(4, "header");
    h.canvas = {static_cast<int>(std::min<std::uint64_t>(width, 1u << 30)),
                static_cast<int>(std::min<std::uint64_t>(height, 1u << 30))};
    checkLayerSize(h.canvas, limits, file, "the canvas");
    const auto depth = c.read(2, "header");
    if (depth != 1 && depth != 8 && depth != 16 && depth != 32)
        throw Error(file + ": PSD depth " + std::to_string(depth) + " is not 1, 8, 16 or 32");
    c.skip(2, "header"); // the colour mode: ImageMagick converts any to RGB
    c.skip(c.read(4, "colour mode data"), "colour mode data");
    c.skip(c.read(4, "image resources"), "image resources");
    const int lengthBytes = version == 1 ? 4 : 8;
    const auto layerAndMask = c.read(lengthBytes, "layer and mask section");
    if (layerAndMask > bytes.size())
        throw Error(file + ": truncated PSD (the layer and mask section declares " + std::to_string(layerAndMask) +
                    " bytes, more than the file's " + std::to_string(bytes.size()) + ")");
    if (layerAndMask > 0) {
        PsdCursor section = c;
        const auto layerInfo = section.read(lengthBytes, "layer info");
        if (layerInfo > layerAndMask)
            throw Error(file + ": corrupt PSD (the layer info is longer than its section)");
        if (layerInfo > 0) {
            const auto count = static_cast<std::int16_t>(section.read(2, "layer count"));
            h.layers = count < 0 ? -count : count; // negative: the first alpha channel is the merged transparency
            if (h.layers > limits.maxLayers)
                throw Error(file + ": " + std::to_string(h.layers) + " layers, more than the " +
                            std::to_string(limits.maxLayers) + " allowed");
        }
        c.skip(layerAndMask, "layer and mask section");
    }
    // The merged image closes the file. ImageMagick reads a PSD cut inside it without a word (the layers are
    // whole), so its size is checked here: raw data has a known size, RLE a table of row byte counts.
    const auto compression = c.read(2, "merged image data");
    const std::uint64_t rows = std::uint64_t(channels) * static_cast<std::uint64_t>(h.canvas.height);
    if (compression == 0) {
        const std::uint64_t row = depth == 1 ? (static_cast<std::uint64_t>(h.canvas.width) + 7) / 8
                                             : static_cast<std::uint64_t>(h.canvas.width) * (depth / 8);
        c.skip(rows * row, "merged image data");
    } else if (compression == 1) {
        std::uint64_t data = 0;
        for (std::uint64_t r = 0; r < rows; ++r)
            data += c.read(lengthBytes / 2, "merged image's row table");
        c.skip(data, "merged image data");
    }
    return h;
}

void initialiseMagick()
{
    static std::once_flag once;
    std::call_once(once, [] {
        Magick::InitializeMagick(nullptr);
        // Pixel cache caps for every read in this process: ImageMagick refuses an image past them. A system
        // policy.xml may set lower ones (Debian's: 256 MiB memory, 1 GiB disk); ImageMagick keeps the lower.
        Magick::ResourceLimits::memory(MagickCore::MagickSizeType(256) << 20);
        Magick::ResourceLimits::map(MagickCore::MagickSizeType(512) << 20);
        Magick::ResourceLimits::disk(MagickCore::MagickSizeType(1) << 30);
    });
}

cv::Mat bgraOf(Magick::Image& image)
{
    if (image.colorSpace() != Magick::sRGBColorspace && image.colorSpace() != Magick::RGBColorspace &&
        image.colorSpace() != Magick::GRAYColorspace)
        image.colorSpace(Magick::sRGBColorspace);
    cv::Mat out(static_cast<int>(image.rows()), static_cast<int>(image.columns()), CV_8UC4);
    image.write(0, 0, image.columns(), image.rows(), "BGRA", Magick::CharPixel, out.data);
    return out;
}

} // namespace

LayeredImage readPsd(const fs::path& path, const LayeredLimits& limits, const StepProgress& progress)
{
    const std::string file = path.string();
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (ec)
        throw Error(file + ": cannot read the PSD file (" + ec.message() + ")");
    if (static_cast<std::int64_t>(size) > limits.maxFileBytes)
        throw Error(file + ": " + std::to_string(size) + " bytes, larger than the " +
                    std::to_string(limits.maxFileBytes) + " allowed");
    std::ifstream in(path, std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.eof() && in.fail())
        throw Error(file + ": cannot read the PSD file");
    const PsdHeader header = readHeader(bytes, file, limits);
    reportStep(progress, 0, header.layers, file);

    initialiseMagick();
    Magick::ResourceLimits::width(static_cast<MagickCore::MagickSizeType>(limits.maxSide));
    Magick::ResourceLimits::height(static_cast<MagickCore::MagickSizeType>(limits.maxSide));
    Magick::ResourceLimits::area(static_cast<MagickCore::MagickSizeType>(limits.maxPixels));
    Magick::ResourceLimits::listLength(static_cast<MagickCore::MagickSizeType>(limits.maxLayers + 1));

    std::list<Magick::Image> images;
    try {
        // The signature was checked above, so ImageMagick's content sniffing picks its PSD coder.
        const Magick::Blob blob(bytes.data(), bytes.size());
        Magick::readImages(&images, blob);
    } catch (const Magick::Exception& e) {
        // Warnings too: a truncated PSD reads "successfully" with corrupt-image warnings and garbage layers.
        throw Error(file + ": not a readable PSD (ImageMagick: " + e.what() + ")");
    }
    if (images.empty())
        throw Error(file + ": ImageMagick read no image from the PSD");

    LayeredImage out;
    out.file = file;
    out.canvas = header.canvas;
    // With a layer section the first image is the merged composite; ImageMagick drops empty layers and group
    // markers, so there may be fewer images than layer records.
    if (header.layers > 0)
        images.pop_front();
    images.reverse(); // a PSD lists its layers bottom first; LayeredImage, like OpenRaster, top first
    if (static_cast<int>(images.size()) > limits.maxLayers)
        throw Error(file + ": more than " + std::to_string(limits.maxLayers) + " layers");
    std::int64_t pixelBytes = 0;
    for (auto& image : images) {
        Layer l;
        l.name = header.layers > 0 ? image.attribute("label") : "background";
        const std::string what = "layer \"" + l.name + "\"";
        checkLayerSize({static_cast<int>(image.columns()), static_cast<int>(image.rows())}, limits, file, what);
        l.offset = {static_cast<int>(image.page().xOff()), static_cast<int>(image.page().yOff())};
        l.visible = image.artifact("psd:layer.invisible") != "true";
        try {
            l.image = bgraOf(image);
        } catch (const Magick::Exception& e) {
            throw Error(file + ": " + what + ": cannot convert its pixels (ImageMagick: " + e.what() + ")");
        }
        pixelBytes += static_cast<std::int64_t>(l.image.total() * 4);
        if (pixelBytes > limits.maxFileBytes)
            throw Error(file + ": the layers hold more than " + std::to_string(limits.maxFileBytes) +
                        " bytes of pixels");
        out.layers.push_back(std::move(l));
        reportStep(progress, static_cast<long long>(out.layers.size()), header.layers, file);
    }
    return out;
}

} // namespace coart
