#include "core/render/SampleArt.h"

#include "core/Error.h"
#include "core/render/AlphaResize.h"

#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <string>

namespace coart {

namespace {

std::string sizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

} // namespace

ArtFit classifyArt(cv::Size art, cv::Size canvas, const cv::Rect& placement)
{
    if (art == canvas)
        return ArtFit::Canvas;
    if (art == placement.size())
        return ArtFit::Placement;
    return ArtFit::Other;
}

cv::Mat toBgra(const cv::Mat& image, const std::string& what)
{
    if (image.empty() || image.depth() != CV_8U)
        throw Error(what + ": not an 8-bit image");
    cv::Mat out;
    switch (image.channels()) {
    case 1: cv::cvtColor(image, out, cv::COLOR_GRAY2BGRA); break;
    case 3: cv::cvtColor(image, out, cv::COLOR_BGR2BGRA); break;
    case 4: out = image.clone(); break;
    default: throw Error(what + ": an image of " + std::to_string(image.channels()) + " channels");
    }
    return out;
}

cv::Mat sampleFromArt(const cv::Mat& art, cv::Size canvas, const cv::Rect& placement, bool scale,
                      const std::string& what)
{
    const cv::Mat bgra = toBgra(art, what);
    if (placement.empty() || (placement & cv::Rect({0, 0}, canvas)) != placement)
        throw Error(what + ": the region's placement lies outside the " + sizeText(canvas) + " canvas");
    switch (classifyArt(bgra.size(), canvas, placement)) {
    case ArtFit::Canvas: return bgra(placement).clone();
    case ArtFit::Placement: return bgra;
    case ArtFit::Other: break;
    }
    if (!scale)
        throw Error(what + ": the art is " + sizeText(bgra.size()) + ", neither the canvas (" + sizeText(canvas) +
                    ") nor the region (" + sizeText(placement.size()) + "); scale it to use it");
    return resizeArt(bgra, placement.size());
}

} // namespace coart

namespace coart {

StateSample fileSample(const cv::Mat& art, const Character& character, const CharacterRegion& region, int muscle,
                       int state, bool scale, const std::string& file)
{
    StateSample s;
    s.muscle = muscle;
    s.state = state;
    s.image = sampleFromArt(art, character.canvas(), region.placement, scale, file);
    s.provenance.kind = SampleProvenance::Kind::File;
    s.provenance.file = std::filesystem::path(file).filename().string();
    return s;
}

const CharacterRegion& regionOfMuscle(const Character& character, int muscle)
{
    for (const auto& r : character.regions)
        for (int m : r.muscles)
            if (m == muscle)
                return r;
    throw Error("character \"" + character.name + "\" has no region with muscle " + std::to_string(muscle));
}

} // namespace coart
