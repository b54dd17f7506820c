// coart-render-icon SVG SIZE OUT.png — the application icon at one hicolor size, rendered at build time with the
// studio's own SVG rasteriser (QtSvg), so only the SVG is kept in the repository.
#include "core/svg/SvgRasterizer.h"

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

int main(int argc, char** argv)
{
    if (argc != 4) {
        std::fprintf(stderr, "usage: coart-render-icon SVG SIZE OUT.png\n");
        return 2;
    }
    std::ifstream in(argv[1], std::ios::binary);
    std::ostringstream svg;
    svg << in.rdbuf();
    const int size = std::atoi(argv[2]);
    const cv::Mat bgra = in && size > 0 ? coart::ui::rasterizeSvg(svg.str(), {size, size}) : cv::Mat();
    if (bgra.empty()) {
        std::fprintf(stderr, "coart-render-icon: %s: not a readable SVG (or size %s is not a number)\n", argv[1], argv[2]);
        return 1;
    }
    if (!cv::imwrite(argv[3], bgra)) {
        std::fprintf(stderr, "coart-render-icon: %s: cannot write\n", argv[3]);
        return 1;
    }
    return 0;
}
