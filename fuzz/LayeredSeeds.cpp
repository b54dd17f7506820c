// coart-fuzz-layered-seeds OUT_DIR — the seed corpus of the layered-art fuzz target: one small drawing as
// OpenRaster (written with the project's own zip writer, as Krita lays it out: mimetype, stack.xml with nested
// groups, a PNG per layer) and as PSD (ImageMagick's writer, the layer path in each layer's name). The program has
// no layered writer of its own, so this is the nearest thing to "made by the program itself".
#include "core/io/ZipArchive.h"
#include "core/model/FaceTemplate.h"
#include "core/render/Character.h"

#include <Magick++.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <iostream>
#include <list>
#include <string>
#include <vector>

namespace {

using namespace coart;

struct SeedLayer {
    std::string group; ///< "" at the top level
    std::string name;
    cv::Rect rect;
    cv::Scalar bgra;
    bool hidden = false;
};

std::vector<std::uint8_t> png(const SeedLayer& l)
{
    std::vector<std::uint8_t> out;
    cv::imencode(".png", cv::Mat(l.rect.size(), CV_8UC4, l.bgra), out);
    return out;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::cerr << "usage: coart-fuzz-layered-seeds OUT_DIR\n";
        return 2;
    }
    const std::filesystem::path out = argv[1];
    std::filesystem::create_directories(out);
    const FaceTemplate t = defaultTemplate();
    const cv::Size canvas(100, 120);
    const auto placement = [&](const char* region) {
        return placeTemplateRegion(t.regions[static_cast<std::size_t>(t.regionIndex(region))], canvas).placement;
    };
    const std::vector<SeedLayer> layers = {
        {"mouth-left/zygomaticus-major-left", "1", placement("mouth-left"), {0, 0, 200, 255}},
        {"", "mouth-right/zygomaticus-major-right/2", placement("mouth-right"), {200, 0, 0, 255}},
        {"", "chin/mentalis/1", placement("chin"), {9, 9, 9, 255}, true},
        {"", "sketch", {2, 2, 10, 8}, {0, 0, 0, 128}},
        {"", "neutral", {{0, 0}, canvas}, {128, 128, 128, 255}},
    };

    ZipWriter ora(out / "drawing.ora");
    ora.add("mimetype", {'i', 'm', 'a', 'g', 'e', '/', 'o', 'p', 'e', 'n', 'r', 'a', 's', 't', 'e', 'r'}, false);
    std::string stack = "<?xml version='1.0' encoding='UTF-8'?>\n<image version=\"0.0.3\" w=\"" +
                        std::to_string(canvas.width) + "\" h=\"" + std::to_string(canvas.height) + "\">\n<stack>\n";
    for (std::size_t i = 0; i < layers.size(); ++i) {
        const SeedLayer& l = layers[i];
        const std::string src = "data/layer" + std::to_string(i) + ".png";
        ora.add(src, png(l), false);
        if (!l.group.empty())
            stack += "<stack name=\"" + l.group.substr(0, l.group.find('/')) + "\">\n<stack name=\"" +
                     l.group.substr(l.group.find('/') + 1) + "\">\n";
        stack += "<layer name=\"" + l.name + "\" src=\"" + src + "\" x=\"" + std::to_string(l.rect.x) + "\" y=\"" +
                 std::to_string(l.rect.y) + "\" opacity=\"1.0\"" + (l.hidden ? " visibility=\"hidden\"" : "") + "/>\n";
        if (!l.group.empty())
            stack += "</stack>\n</stack>\n";
    }
    stack += "</stack>\n</image>\n";
    ora.add("stack.xml", {stack.begin(), stack.end()}, true);
    ora.close();

    // PSD stores the merged image first, then the layers bottom first.
    Magick::InitializeMagick(nullptr);
    std::list<Magick::Image> images;
    images.emplace_back(Magick::Geometry(static_cast<std::size_t>(canvas.width), static_cast<std::size_t>(canvas.height)),
                        Magick::Color("gray50"));
    for (auto l = layers.rbegin(); l != layers.rend(); ++l) {
        Magick::Image image(Magick::Geometry(static_cast<std::size_t>(l->rect.width), static_cast<std::size_t>(l->rect.height)),
                            Magick::ColorRGB(l->bgra[2] / 255.0, l->bgra[1] / 255.0, l->bgra[0] / 255.0));
        image.label((l->group.empty() ? "" : l->group + "/") + l->name);
        image.page(Magick::Geometry(static_cast<std::size_t>(l->rect.width), static_cast<std::size_t>(l->rect.height),
                                    l->rect.x, l->rect.y));
        images.push_back(image);
    }
    Magick::writeImages(images.begin(), images.end(), "psd:" + (out / "drawing.psd").string(), true);
    std::cout << out.string() << ": drawing.ora, drawing.psd\n";
    return 0;
}
