#include "core/render/Compositor.h"

#include "core/Error.h"
#include "core/render/AlphaResize.h"
#include "core/render/FeatherMask.h"
#include "core/render/MouthShapes.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace coart {

namespace {

// One source of a region's element: the sample's pixels (placement-sized BGRA) and its weight.
struct Part {
    const cv::Mat* image;
    float weight;
};

// Lays one element over `dst` (the frame under the element's rectangle) with its feathered mask: the equation of
// the header, for region elements and the mouth's drawing alike.
void layElement(cv::Mat dst, const cv::Mat1f& feather, const std::vector<Part>& parts)
{
    for (int y = 0; y < dst.rows; ++y) {
        const float* f = feather.ptr<float>(y);
        auto* d = dst.ptr<cv::Vec4b>(y);
        for (int x = 0; x < dst.cols; ++x) {
            if (f[x] <= 0.0f)
                continue;
            float p[3] = {0, 0, 0};
            float a = 0;
            for (const Part& part : parts) {
                const cv::Vec4b& s = part.image->ptr<cv::Vec4b>(y)[x];
                const float wa = part.weight * s[3] * (1.0f / 255.0f);
                p[0] += wa * s[0];
                p[1] += wa * s[1];
                p[2] += wa * s[2];
                a += wa;
            }
            const float fa = f[x] * a;
            for (int ch = 0; ch < 3; ++ch)
                d[x][ch] = cv::saturate_cast<uchar>((1.0f - fa) * d[x][ch] + f[x] * p[ch]);
            d[x][3] = cv::saturate_cast<uchar>(d[x][3] + fa * (255.0f - d[x][3]));
        }
    }
}

} // namespace

Compositor::Compositor(const Character& character) : character_(character)
{
    validateCharacter(character);
    alpha_.reserve(character.regions.size());
    for (const auto& r : character.regions)
        alpha_.push_back(featherMask(r.mask, character.featherPixels));
    if (character.mouth.talks())
        mouthAlpha_ = featherMask(character.mouth.mask, character.featherPixels);
}

cv::Mat Compositor::compose(const std::vector<RegionMix>& mixes, std::optional<MouthShape> voice) const
{
    return compose(mixes, mouthMixOf(voice));
}

cv::Mat Compositor::compose(const std::vector<RegionMix>& mixes, const MouthMix& mouth) const
{
    const Character& c = character_;
    if (mixes.size() != c.regions.size())
        throw Error("character \"" + c.name + "\": " + std::to_string(mixes.size()) + " region states for " +
                    std::to_string(c.regions.size()) + " regions");
    cv::Mat frame = c.neutral.clone();
    // The voice speaks (a cue other than rest) and the character has its drawings: the drawing takes the place of
    // the mouth regions, at the first one's place in the order, so regions drawn after them still lie on top; a
    // cross-fade's drawings that leave some weight to the face lie over the mouth regions instead (the header).
    // (mouthAlpha_ is empty when the character did not talk when this compositor was made.)
    std::vector<Part> drawings;
    double drawn = 0;
    for (const auto& [shape, weight] : mouth) {
        const cv::Mat* d = weight > 0 && shape != MouthShape::X && !mouthAlpha_.empty() ? c.mouth.drawingFor(shape)
                                                                                         : nullptr;
        if (d) {
            drawings.push_back({d, static_cast<float>(weight)});
            drawn += weight;
        }
    }
    const bool replaces = !drawings.empty() && drawn >= 1.0 - 1e-6; // else the face's mouth shows through
    std::size_t lastMouth = c.regions.size();
    for (std::size_t r = 0; r < c.regions.size(); ++r)
        if (isMouthRegion(c.regions[r].name))
            lastMouth = r;
    bool mouthLaid = false;
    const auto layMouth = [&] {
        layElement(frame(c.mouth.area), mouthAlpha_, drawings);
        mouthLaid = true;
    };
    std::vector<cv::Mat> neutralCrops(c.regions.size());
    const auto drawRegion = [&](std::size_t r) {
        const CharacterRegion& region = c.regions[r];
        const RegionMix& mix = mixes[r];
        if (mix.empty() || (mix.size() == 1 && mix.front().state == 0))
            return;
        neutralCrops[r] = c.neutral(region.placement);
        std::vector<Part> parts;
        for (const auto& s : mix) {
            if (s.weight <= 0.0)
                continue;
            if (s.state == 0) {
                parts.push_back({&neutralCrops[r], static_cast<float>(s.weight)});
                continue;
            }
            const StateSample* sample = region.sample(s.muscle, s.state);
            if (!sample)
                throw Error("character \"" + c.name + "\", region \"" + region.name + "\": no state " +
                            std::to_string(s.state) + " for muscle " + std::to_string(s.muscle));
            parts.push_back({&sample->image, static_cast<float>(s.weight)});
        }
        layElement(frame(region.placement), alpha_[r], parts);
    };
    for (std::size_t r = 0; r < c.regions.size(); ++r) {
        if (replaces && isMouthRegion(c.regions[r].name)) {
            if (!mouthLaid)
                layMouth();
            continue;
        }
        drawRegion(r);
        if (!drawings.empty() && !replaces && r == lastMouth)
            layMouth(); // partly the face's mouth: the drawings over all of the mouth regions
    }
    if (!drawings.empty() && !mouthLaid)
        layMouth(); // a mouth area over no mouth region: on top
    return frame;
}

cv::Mat Compositor::compose(const std::vector<RegionMix>& mixes, cv::Size size, std::optional<MouthShape> voice) const
{
    return fitInto(compose(mixes, voice), size);
}

cv::Mat Compositor::compose(const std::vector<RegionMix>& mixes, cv::Size size, const MouthMix& mouth) const
{
    return fitInto(compose(mixes, mouth), size);
}

cv::Mat fitInto(const cv::Mat& image, cv::Size size)
{
    if (size.width <= 0 || size.height <= 0)
        throw Error("output size " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                    " is not positive");
    if (image.size() == size)
        return image.clone();
    const double scale = std::min(static_cast<double>(size.width) / image.cols,
                                  static_cast<double>(size.height) / image.rows);
    const cv::Size scaled(std::max(1, static_cast<int>(std::lround(image.cols * scale))),
                          std::max(1, static_cast<int>(std::lround(image.rows * scale))));
    const cv::Mat resized = resizeArt(image, scaled);
    cv::Mat out(size, image.type(), cv::Scalar::all(0));
    resized.copyTo(out(cv::Rect((size.width - scaled.width) / 2, (size.height - scaled.height) / 2, scaled.width,
                                scaled.height)));
    return out;
}

cv::Mat flatten(const cv::Mat& bgra, const cv::Scalar& background)
{
    CV_Assert(bgra.type() == CV_8UC4);
    cv::Mat out(bgra.size(), CV_8UC3);
    for (int y = 0; y < bgra.rows; ++y) {
        const auto* s = bgra.ptr<cv::Vec4b>(y);
        auto* d = out.ptr<cv::Vec3b>(y);
        for (int x = 0; x < bgra.cols; ++x) {
            const float a = s[x][3] / 255.0f;
            for (int ch = 0; ch < 3; ++ch)
                d[x][ch] = cv::saturate_cast<uchar>(a * s[x][ch] + (1.0f - a) * background[ch]);
        }
    }
    return out;
}

} // namespace coart
