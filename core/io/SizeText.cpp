#include "core/io/SizeText.h"

#include "core/Error.h"

#include <regex>

namespace coart {

cv::Size parseSizeText(const std::string& text, const std::string& what, int minSide, int maxSide)
{
    static const std::regex form(R"(\s*(\d{1,5})\s*[xX]\s*(\d{1,5})\s*)");
    std::smatch m;
    if (std::regex_match(text, m, form)) {
        const cv::Size size(std::stoi(m[1]), std::stoi(m[2]));
        if (size.width >= minSide && size.height >= minSide && size.width <= maxSide && size.height <= maxSide)
            return size;
    }
    throw Error(what + " \"" + text + "\": expected WIDTHxHEIGHT, e.g. 512x512 (each side " + std::to_string(minSide) +
                " to " + std::to_string(maxSide) + " pixels)");
}

} // namespace coart
