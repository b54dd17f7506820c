// Benchmarks of layered art import (core/art): a 512x512 OpenRaster drawing with 40 layers (the neutral face and
// 39 state layers, each its region's placement plus a margin, filled with noise so the PNGs do not compress to
// nothing), read alone and read + mapped into a new character.
#include "core/art/LayerMapping.h"
#include "core/art/OpenRasterReader.h"
#include "core/io/ZipArchive.h"
#include "core/model/FaceTemplate.h"

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace {

using namespace coart;
namespace fs = std::filesystem;

std::vector<std::uint8_t> noisePng(cv::Size size, cv::RNG& rng)
{
    cv::Mat image(size, CV_8UC4);
    rng.fill(image, cv::RNG::UNIFORM, 0, 256);
    image.col(0).setTo(cv::Scalar::all(255));
    std::vector<std::uint8_t> png;
    cv::imencode(".png", image, png);
    return png;
}

// Written once per process; the path of the file.
const fs::path& benchOra()
{
    static const fs::path file = [] {
        const fs::path f = fs::temp_directory_path() / ("coart-bench-art-" + std::to_string(::getpid()) + ".ora");
        const FaceTemplate t = defaultTemplate();
        const cv::Size canvas(512, 512);
        cv::RNG rng(11);
        ZipWriter zip(f);
        zip.add("mimetype", {'i', 'm', 'a', 'g', 'e', '/', 'o', 'p', 'e', 'n', 'r', 'a', 's', 't', 'e', 'r'}, false);
        std::string stack = "<?xml version='1.0' encoding='UTF-8'?>\n<image w=\"512\" h=\"512\"><stack>\n";
        int n = 0;
        const auto layer = [&](const std::string& name, const cv::Rect& r) {
            const std::string src = "data/layer" + std::to_string(n++) + ".png";
            zip.add(src, noisePng(r.size(), rng), false);
            stack += "<layer name=\"" + name + "\" src=\"" + src + "\" x=\"" + std::to_string(r.x) + "\" y=\"" +
                     std::to_string(r.y) + "\"/>\n";
        };
        layer("neutral", {0, 0, 512, 512});
        for (int k = 1; k <= 3 && n < 40; ++k)
            for (const Region& region : t.regions)
                for (int m : region.muscles) {
                    if (n >= 40)
                        break;
                    const cv::Rect p = placeTemplateRegion(region, canvas).placement;
                    const cv::Rect r = cv::Rect(p.x - 8, p.y - 8, p.width + 16, p.height + 16) & cv::Rect({0, 0}, canvas);
                    layer(region.name + "/" + t.muscles[static_cast<std::size_t>(m)].name + "/" + std::to_string(k), r);
                }
        stack += "</stack></image>\n";
        zip.add("stack.xml", {stack.begin(), stack.end()}, true);
        zip.close();
        std::atexit([] {
            std::error_code ec;
            fs::remove(benchOra(), ec);
        });
        return f;
    }();
    return file;
}

void BM_ReadOpenRaster(benchmark::State& state)
{
    const fs::path& file = benchOra();
    std::size_t layers = 0;
    for (auto _ : state)
        layers = readOpenRaster(file).layers.size();
    state.SetLabel("512x512, " + std::to_string(layers) + " layers, " + std::to_string(fs::file_size(file) >> 10) +
                   " KiB");
}
BENCHMARK(BM_ReadOpenRaster)->Unit(benchmark::kMillisecond);

void BM_ImportLayeredOra(benchmark::State& state)
{
    const fs::path& file = benchOra();
    const FaceTemplate t = defaultTemplate();
    std::size_t mapped = 0;
    for (auto _ : state)
        mapped = importLayeredAsNew(readOpenRaster(file), "bench", t).mapped.size();
    state.SetLabel("512x512, read + mapped: " + std::to_string(mapped) + " layers to a new character");
}
BENCHMARK(BM_ImportLayeredOra)->Unit(benchmark::kMillisecond);

} // namespace
