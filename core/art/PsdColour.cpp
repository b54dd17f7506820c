#include "core/art/PsdColour.h"

namespace coart::psd {

int colourChannels(int mode)
{
    switch (mode) {
    case Bitmap:
    case Grayscale:
    case Indexed:
    case Duotone:
        return 1;
    case Rgb:
        return 3;
    case Cmyk:
        return 4;
    default:
        return 0;
    }
}

std::string colourModeName(int mode)
{
    switch (mode) {
    case Bitmap: return "bitmap";
    case Grayscale: return "grayscale";
    case Indexed: return "indexed colour";
    case Rgb: return "RGB";
    case Cmyk: return "CMYK";
    case Multichannel: return "multichannel";
    case Duotone: return "duotone";
    case Lab: return "Lab";
    default: return "mode " + std::to_string(mode);
    }
}

cv::Mat bgraOf(int mode, const std::vector<cv::Mat>& planes, const Palette& palette)
{
    const cv::Size size = planes.at(0).size();
    cv::Mat out(size, CV_8UC4);
    const auto product = [](unsigned a, unsigned b) { return static_cast<std::uint8_t>((a * b + 127) / 255); };
    for (int y = 0; y < size.height; ++y) {
        auto* o = out.ptr<cv::Vec4b>(y);
        const auto* p0 = planes[0].ptr<std::uint8_t>(y);
        for (int x = 0; x < size.width; ++x) {
            switch (mode) {
            case Rgb:
                o[x] = {planes[2].ptr<std::uint8_t>(y)[x], planes[1].ptr<std::uint8_t>(y)[x], p0[x], 255};
                break;
            case Cmyk: {
                const unsigned k = planes[3].ptr<std::uint8_t>(y)[x];
                o[x] = {product(planes[2].ptr<std::uint8_t>(y)[x], k), product(planes[1].ptr<std::uint8_t>(y)[x], k),
                        product(p0[x], k), 255};
                break;
            }
            case Indexed: {
                const auto& c = palette.rgb[p0[x]];
                o[x] = {c[2], c[1], c[0], static_cast<std::uint8_t>(p0[x] == palette.transparent ? 0 : 255)};
                break;
            }
            default: // grey, duotone, bitmap (already 0 / 255)
                o[x] = {p0[x], p0[x], p0[x], 255};
            }
        }
    }
    return out;
}

} // namespace coart::psd
