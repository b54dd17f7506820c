// coart-fuzz-layered-seeds OUT_DIR [PSD_DIR] — the seed corpus of the layered-art fuzz target: one small drawing
// as OpenRaster (written with the project's own zip writer, as Krita lays it out: mimetype, stack.xml with nested
// groups, a PNG per layer) and as PSD (ImageMagick's writer, the layer path in each layer's name). The program has
// no layered writer of its own, so this is the nearest thing to "made by the program itself". PSD_DIR gets the
// layered-psd target's seeds: one drawing from the tests' PSD writer (tests/support/
// PsdWriter.h) in every compression of every depth and colour mode, PSD and PSB, with groups, a mask, a hidden
// layer and a Unicode name, so the fuzzer starts inside each decoding path.
#include "core/io/ZipArchive.h"
#include "core/model/FaceTemplate.h"
#include "core/render/Character.h"
#include "tests/support/PsdWriter.h"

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

// A small drawing for the layered-psd seeds: neutral, a state in nested groups with transparency, a mask and an
// opacity, a hidden layer.
test::PsdSpec psdSeed(int version, int mode, int depth, int compression)
{
    using test::PsdPlane;
    const cv::Size canvas(24, 20);
    const int colours = mode == 3 ? 3 : mode == 4 ? 4 : 1;
    const double top = depth == 1 ? 1 : depth == 16 ? 65535 : depth == 32 ? 1.0 : 255;
    const auto plane = [&](int id, cv::Size size, int salt) {
        PsdPlane p{id, {}};
        for (int i = 0; i < size.area(); ++i)
            p.samples.push_back(depth == 1 ? double((i / 3 + salt) % 2) : top * double((i * 7 + salt * 31) % 64) / 63.0);
        return p;
    };
    const auto planes = [&](cv::Size size, int salt) {
        std::vector<PsdPlane> out;
        for (int c = 0; c < colours; ++c)
            out.push_back(plane(c, size, salt + c));
        return out;
    };
    test::PsdSpec s;
    s.version = version;
    s.mode = mode;
    s.depth = depth;
    s.canvas = canvas;
    s.compression = compression;
    s.layersInBlock = depth > 8;
    s.merged = planes(canvas, 0);
    if (mode == 2) {
        for (int k = 0; k < 768; ++k)
            s.palette.push_back(static_cast<std::uint8_t>(k * 5));
        s.transparentIndex = 3;
    }
    if (mode == 0)
        return s;
    const cv::Rect state(4, 6, 9, 5), mask(6, 5, 6, 4);
    test::PsdLayerSpec one = test::pixelLayer("1", state, planes(state.size(), 1));
    one.channels.push_back(plane(-1, state.size(), 2));
    one.channels.push_back(plane(-2, mask.size(), 3));
    one.maskRect = mask;
    one.opacity = 180;
    test::PsdLayerSpec hidden = test::pixelLayer("sketch ✓", {-3, -2, 8, 6}, planes({8, 6}, 4));
    hidden.hidden = true;
    s.layers = {test::pixelLayer("neutral", {{0, 0}, canvas}, planes(canvas, 5)), test::groupEnd(), test::groupEnd(),
                one, test::groupRecord("zygomaticus-major-left"), test::groupRecord("mouth-left", true), hidden};
    return s;
}

// (ImageMagick's PSD is not among them: at 110 KB it would raise the fuzzer's -max_len, and slow every run, ten
// times over what these small files need.)
void writePsdSeeds(const std::filesystem::path& dir)
{
    std::filesystem::create_directories(dir);
    const std::pair<int, int> modes[] = {{3, 8}, {3, 16}, {3, 32}, {1, 8}, {1, 16}, {4, 8}, {2, 8}, {0, 1}};
    int n = 0;
    for (const auto& [mode, depth] : modes)
        for (int compression = 0; compression < (depth == 1 ? 3 : 4); ++compression, ++n)
            test::writePsdFile(dir / ("psd-" + std::to_string(mode) + "-" + std::to_string(depth) + "-" +
                                      std::to_string(compression) + ".psd"),
                               psdSeed(1, mode, depth, compression));
    test::writePsdFile(dir / "psb-3-8-1.psb", psdSeed(2, 3, 8, 1));
    test::writePsdFile(dir / "psb-3-16-3.psb", psdSeed(2, 3, 16, 3));
    std::cout << dir.string() << ": " << n + 2 << " PSD and PSB files\n";
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2 && argc != 3) {
        std::cerr << "usage: coart-fuzz-layered-seeds OUT_DIR [PSD_DIR]\n";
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
    // The composite Krita writes beside the layers (the neutral stand-in when no layer is named neutral).
    std::vector<std::uint8_t> merged;
    cv::imencode(".png", cv::Mat(canvas, CV_8UC4, cv::Scalar(128, 128, 128, 255)), merged);
    ora.add("mergedimage.png", merged, false);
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
    if (argc == 3)
        writePsdSeeds(argv[2]);
    return 0;
}
