#include "core/art/LayeredImage.h"

#include "core/Error.h"
#include "core/art/OpenRasterReader.h"
#include "core/art/PsdReader.h"

#include <array>
#include <fstream>

namespace coart {

std::string Layer::path() const
{
    std::string p;
    for (const auto& g : groups)
        p += g + "/";
    return p + name;
}

cv::Mat layerOnCanvas(const Layer& layer, cv::Size canvas)
{
    cv::Mat out(canvas, CV_8UC4, cv::Scalar::all(0));
    const cv::Rect where = cv::Rect(layer.offset, layer.image.size()) & cv::Rect({0, 0}, canvas);
    if (!where.empty())
        layer.image(where - layer.offset).copyTo(out(where));
    return out;
}

std::string layerSizeProblem(cv::Size size, const LayeredLimits& limits)
{
    const std::string dims = std::to_string(size.width) + "x" + std::to_string(size.height);
    if (size.width <= 0 || size.height <= 0)
        return "is " + dims + ", empty";
    if (size.width > limits.maxSide || size.height > limits.maxSide ||
        std::int64_t(size.width) * size.height > limits.maxPixels)
        return "is " + dims + ", larger than the " + std::to_string(limits.maxSide) + " pixels a side and " +
               std::to_string(limits.maxPixels) + " pixels allowed";
    return {};
}

void checkLayerSize(cv::Size size, const LayeredLimits& limits, const std::string& file, const std::string& what)
{
    if (const std::string why = layerSizeProblem(size, limits); !why.empty())
        throw Error(file + ": " + what + " " + why);
}

LayeredImage readLayeredFile(const std::filesystem::path& file, const LayeredLimits& limits,
                             const StepProgress& progress)
{
    std::array<char, 4> magic{};
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw Error(file.string() + ": cannot open the layered file");
    in.read(magic.data(), magic.size());
    if (in.gcount() == 4 && magic[0] == 'P' && magic[1] == 'K')
        return readOpenRaster(file, limits, progress);
    if (in.gcount() == 4 && std::string(magic.data(), 4) == "8BPS")
        return readPsd(file, limits, progress);
    throw Error(file.string() + ": not a layered file (neither OpenRaster nor PSD)");
}

} // namespace coart
