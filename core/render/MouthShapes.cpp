#include "core/render/MouthShapes.h"

#include "core/Error.h"
#include "core/render/SampleArt.h"

#include <opencv2/imgproc.hpp>

#include <filesystem>

namespace coart {

namespace {

std::string sizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

constexpr std::array<MouthShape, 6> kBasicShapes{MouthShape::A, MouthShape::B, MouthShape::C,
                                                 MouthShape::D, MouthShape::E, MouthShape::F};

} // namespace

bool MouthShapes::empty() const
{
    for (const MouthDrawing& d : drawings)
        if (!d.image.empty())
            return false;
    return true;
}

bool MouthShapes::talks() const
{
    for (const MouthShape s : kBasicShapes)
        if (!has(s))
            return false;
    return true;
}

const cv::Mat* MouthShapes::drawingFor(MouthShape s) const
{
    if (!talks())
        return nullptr;
    // MouthShapeSet is the one place that knows Rhubarb's fallbacks; the basic shapes are all drawn.
    return &drawings[static_cast<std::size_t>(MouthShapeSet(letters()).map(s))].image;
}

std::string MouthShapes::letters() const
{
    std::string out;
    for (const MouthShape s : kMouthShapes)
        if (has(s))
            out += shapeLetter(s);
    return out;
}

bool isMouthRegion(const std::string& region) { return region == "mouth" || region.starts_with("mouth-"); }

MouthShapes defaultMouthArea(const Character& c)
{
    cv::Mat1b full(c.canvas(), 0);
    bool any = false;
    for (const CharacterRegion& r : c.regions)
        if (isMouthRegion(r.name)) {
            cv::Mat1b under = full(r.placement);
            cv::bitwise_or(under, r.mask, under);
            any = true;
        }
    if (!any || cv::countNonZero(full) == 0)
        throw Error("character \"" + c.name + "\" has no mouth region (\"mouth\" or \"mouth-…\") to draw mouth shapes over");
    MouthShapes m;
    m.area = cv::boundingRect(full);
    m.mask = full(m.area).clone();
    return m;
}

void ensureMouthArea(Character& c)
{
    if (c.mouth.area.empty()) {
        const MouthShapes area = defaultMouthArea(c);
        c.mouth.area = area.area;
        c.mouth.mask = area.mask;
    }
}

void setMouthDrawing(Character& c, MouthShape shape, MouthDrawing drawing)
{
    ensureMouthArea(c);
    c.mouth.drawings[static_cast<std::size_t>(shape)] = std::move(drawing);
}

void clearMouthDrawing(Character& c, MouthShape shape)
{
    c.mouth.drawings[static_cast<std::size_t>(shape)] = {};
    if (c.mouth.empty())
        c.mouth = {}; // the last one: the character is again one without mouth shapes (undoing the first set)
}

MouthDrawing mouthDrawingFromArt(const cv::Mat& art, const Character& c, const MouthShapes& mouth, bool scale,
                                 const std::string& file)
{
    MouthDrawing d;
    d.image = sampleFromArt(art, c.canvas(), mouth.area, scale, file);
    d.provenance.kind = SampleProvenance::Kind::File;
    d.provenance.file = std::filesystem::path(file).filename().string();
    return d;
}

void validateMouthShapes(const Character& c)
{
    const MouthShapes& m = c.mouth;
    const std::string who = "character \"" + c.name + "\", mouth shapes";
    if (m.area.empty()) {
        if (!m.empty())
            throw Error(who + ": drawings without a mouth area");
        return;
    }
    const cv::Rect canvas({0, 0}, c.neutral.size());
    if ((m.area & canvas) != m.area)
        throw Error(who + ": the area " + std::to_string(m.area.x) + "," + std::to_string(m.area.y) + " " +
                    sizeText(m.area.size()) + " is outside the " + sizeText(canvas.size()) + " image");
    if (m.mask.size() != m.area.size())
        throw Error(who + ": the mask is not the size of the area");
    if (cv::countNonZero(m.mask) == 0)
        throw Error(who + ": the mask is empty");
    for (const MouthShape s : kMouthShapes) {
        const cv::Mat& image = m.drawings[static_cast<std::size_t>(s)].image;
        if (!image.empty() && (image.type() != CV_8UC4 || image.size() != m.area.size()))
            throw Error(who + ", shape " + shapeLetter(s) + ": the drawing must be a BGRA image of the area's size " +
                        sizeText(m.area.size()));
    }
}

MouthMix mouthMixOf(std::optional<MouthShape> voice)
{
    if (!voice || *voice == MouthShape::X)
        return {};
    return {{*voice, 1.0}};
}

MouthCrossFade::MouthCrossFade(int frames) : fade_(frames) {}

MouthMix MouthCrossFade::step(std::optional<MouthShape> voice)
{
    // The drawings as one region's states (muscle 0, state = shape + 1); the face's mouth is its neutral.
    RegionMix target;
    for (const auto& [shape, weight] : mouthMixOf(voice))
        target.push_back({0, static_cast<int>(shape) + 1, weight});
    if (voice == MouthShape::A)
        fade_.reset(); // a closure at once (see the header)
    MouthMix mix;
    for (const StateWeight& s : fade_.step({target}).front())
        if (s.state > 0)
            mix.emplace_back(static_cast<MouthShape>(s.state - 1), s.weight);
    return mix;
}

} // namespace coart
