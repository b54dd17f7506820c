#include "core/render/CharacterEditing.h"

#include "core/Error.h"
#include "core/render/AlphaResize.h"
#include "core/render/SampleArt.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <set>

namespace coart {

namespace {

std::string regionList(const Character& c)
{
    std::string s;
    for (const auto& r : c.regions)
        s += (s.empty() ? "" : ", ") + r.name;
    return s.empty() ? "none" : s;
}

std::size_t muscleSlot(const CharacterRegion& region, int muscle)
{
    const auto it = std::find(region.muscles.begin(), region.muscles.end(), muscle);
    if (it == region.muscles.end())
        throw Error("region \"" + region.name + "\" has no muscle " + std::to_string(muscle));
    return static_cast<std::size_t>(it - region.muscles.begin());
}

bool samePixels(const cv::Mat& a, const cv::Mat& b)
{
    if (a.size() != b.size() || a.type() != b.type())
        return false;
    cv::Mat diff;
    cv::absdiff(a, b, diff);
    return cv::countNonZero(diff.reshape(1)) == 0;
}

void sortSamples(CharacterRegion& region)
{
    std::sort(region.samples.begin(), region.samples.end(), [](const StateSample& a, const StateSample& b) {
        return std::pair(a.muscle, a.state) < std::pair(b.muscle, b.state);
    });
}

} // namespace

CharacterRegion& regionNamed(Character& character, const std::string& name)
{
    for (auto& r : character.regions)
        if (r.name == name)
            return r;
    throw Error("character \"" + character.name + "\" has no region \"" + name + "\" (it has " +
                regionList(character) + ")");
}

const CharacterRegion& regionNamed(const Character& character, const std::string& name)
{
    return regionNamed(const_cast<Character&>(character), name);
}

StateSample placeholderSample(const Character& character, const CharacterRegion& region, int muscle, int state)
{
    StateSample s;
    s.muscle = muscle;
    s.state = state;
    s.image = character.neutral(region.placement).clone();
    s.provenance.kind = SampleProvenance::Kind::Generated;
    return s;
}

bool isPlaceholder(const Character& character, const CharacterRegion& region, const StateSample& sample)
{
    return sample.provenance.kind == SampleProvenance::Kind::Generated &&
           samePixels(sample.image, character.neutral(region.placement));
}

Character newCharacter(const std::string& name, const cv::Mat& neutral, cv::Size canvas, const FaceTemplate& t)
{
    if (name.empty())
        throw Error("a character needs a name");
    Character c;
    c.name = name;
    c.neutral = toBgra(neutral, "character \"" + name + "\" neutral image");
    if (!canvas.empty() && canvas != c.neutral.size())
        c.neutral = resizeArt(c.neutral, canvas);
    for (const Region& region : t.regions) {
        CharacterRegion r = placeTemplateRegion(region, c.canvas());
        r.states.assign(r.muscles.size(), 1);
        for (int m : r.muscles)
            r.samples.push_back(placeholderSample(c, r, m, 1));
        c.regions.push_back(std::move(r));
    }
    return c;
}

namespace {

/// `image` (laid out on `from`) cut to `to`, canvas coordinates: what the two rectangles share is copied, the
/// rest comes from `fill` (`to`-sized).
cv::Mat recut(const cv::Mat& image, const cv::Rect& from, const cv::Rect& to, cv::Mat fill)
{
    const cv::Rect common = from & to;
    if (!common.empty())
        image(common - from.tl()).copyTo(fill(common - to.tl()));
    return fill;
}

} // namespace

void setRegionPlacement(const Character& character, CharacterRegion& region, const cv::Rect& placement,
                        PlacementArt art)
{
    if (placement.empty() || (placement & cv::Rect({0, 0}, character.canvas())) != placement)
        throw Error("region \"" + region.name + "\": the placement lies outside the canvas");
    const cv::Rect from = region.placement;
    const bool resized = placement.size() != from.size();
    const bool scale = resized && art == PlacementArt::Scale;
    if (scale) {
        cv::Mat mask = resizeArt(region.mask, placement.size());
        cv::threshold(mask, region.mask, 127, 255, cv::THRESH_BINARY);
    } else if (resized) {
        region.mask = recut(region.mask, from, placement, cv::Mat1b(placement.size(), 0));
    }
    for (auto& s : region.samples) {
        // A placeholder is the neutral under the placement, wherever it goes.
        if (isPlaceholder(character, region, s))
            s.image = character.neutral(placement).clone();
        else if (scale)
            s.image = resizeArt(s.image, placement.size());
        else if (resized)
            s.image = recut(s.image, from, placement, character.neutral(placement).clone());
    }
    region.placement = placement;
}

void setMouthArea(const Character& character, MouthShapes& mouth, const cv::Rect& area, PlacementArt art)
{
    if (mouth.area.empty())
        throw Error("character \"" + character.name + "\": it has no mouth area to move");
    if (area.empty() || (area & cv::Rect({0, 0}, character.canvas())) != area)
        throw Error("character \"" + character.name + "\": the mouth area lies outside the canvas");
    const cv::Rect from = mouth.area;
    const bool resized = area.size() != from.size();
    const bool scale = resized && art == PlacementArt::Scale;
    if (scale) {
        cv::Mat mask = resizeArt(mouth.mask, area.size());
        cv::threshold(mask, mouth.mask, 127, 255, cv::THRESH_BINARY);
    } else if (resized) {
        mouth.mask = recut(mouth.mask, from, area, cv::Mat1b(area.size(), 0));
    }
    for (MouthDrawing& d : mouth.drawings) {
        if (d.image.empty())
            continue;
        if (scale)
            d.image = resizeArt(d.image, area.size());
        else if (resized)
            d.image = recut(d.image, from, area, character.neutral(area).clone());
    }
    mouth.area = area;
}

void setMuscleStateCount(const Character& character, CharacterRegion& region, int muscle, int states)
{
    const std::size_t slot = muscleSlot(region, muscle);
    if (states < 1)
        throw Error("region \"" + region.name + "\": a muscle needs at least one state");
    std::erase_if(region.samples, [&](const StateSample& s) { return s.muscle == muscle && s.state > states; });
    for (int k = region.states[slot] + 1; k <= states; ++k)
        region.samples.push_back(placeholderSample(character, region, muscle, k));
    region.states[slot] = states;
    sortSamples(region);
}

std::vector<StateSample> muscleSamples(const CharacterRegion& region, int muscle)
{
    std::vector<StateSample> out;
    for (const auto& s : region.samples)
        if (s.muscle == muscle)
            out.push_back(s);
    std::sort(out.begin(), out.end(), [](const StateSample& a, const StateSample& b) { return a.state < b.state; });
    return out;
}

void setMuscleSamples(CharacterRegion& region, int muscle, std::vector<StateSample> samples)
{
    const std::size_t slot = muscleSlot(region, muscle);
    if (samples.empty())
        throw Error("region \"" + region.name + "\": a muscle needs at least one state");
    std::erase_if(region.samples, [&](const StateSample& s) { return s.muscle == muscle; });
    for (std::size_t k = 0; k < samples.size(); ++k) {
        samples[k].muscle = muscle;
        samples[k].state = static_cast<int>(k) + 1;
        region.samples.push_back(std::move(samples[k]));
    }
    region.states[slot] = static_cast<int>(samples.size());
    sortSamples(region);
}

void setStateSample(CharacterRegion& region, StateSample sample)
{
    const std::size_t slot = muscleSlot(region, sample.muscle);
    if (sample.state < 1 || sample.state > region.states[slot])
        throw Error("region \"" + region.name + "\", muscle " + std::to_string(sample.muscle) + ": no state " +
                    std::to_string(sample.state) + " (it has " + std::to_string(region.states[slot]) + ")");
    std::erase_if(region.samples,
                  [&](const StateSample& s) { return s.muscle == sample.muscle && s.state == sample.state; });
    region.samples.push_back(std::move(sample));
    sortSamples(region);
}

std::vector<cv::Point> maskOutline(const cv::Mat1b& mask, double tolerance)
{
    std::vector<std::vector<cv::Point>> contours;
    // Padded by one pixel so a mask touching its element's border still has a closed outline along it.
    cv::Mat1b padded;
    cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
    cv::findContours(padded, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE, {-1, -1});
    if (contours.empty())
        return {};
    const auto largest = std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
        return cv::contourArea(a) < cv::contourArea(b);
    });
    std::vector<cv::Point> polygon;
    cv::approxPolyDP(*largest, polygon, tolerance, true);
    return polygon;
}

cv::Mat1b maskFromPolygon(const std::vector<cv::Point>& polygon, cv::Size size)
{
    cv::Mat1b mask(size, 0);
    if (polygon.size() >= 3)
        cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{polygon}, 255);
    return mask;
}

void paintMask(cv::Mat1b& mask, const std::vector<cv::Point>& points, int radius, bool erase)
{
    const int value = erase ? 0 : 255;
    const int r = std::max(1, radius);
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (i > 0)
            cv::line(mask, points[i - 1], points[i], value, 2 * r, cv::LINE_8);
        cv::circle(mask, points[i], r, value, cv::FILLED, cv::LINE_8);
    }
}

namespace {

const CharacterRegion* findRegion(const Character& c, const std::string& name)
{
    for (const auto& r : c.regions)
        if (r.name == name)
            return &r;
    return nullptr;
}

} // namespace

int drawnStatesReplaced(const Character& before, const Character& after)
{
    int n = 0;
    for (const auto& r : before.regions) {
        const CharacterRegion* other = findRegion(after, r.name);
        for (const auto& s : r.samples) {
            if (isPlaceholder(before, r, s))
                continue;
            const StateSample* o = other ? other->sample(s.muscle, s.state) : nullptr;
            if (!o || !samePixels(o->image, s.image))
                ++n;
        }
    }
    return n;
}

int fillPlaceholderStates(Character& into, const Character& from)
{
    int n = 0;
    for (auto& r : into.regions) {
        const CharacterRegion* other = findRegion(from, r.name);
        if (!other || other->placement != r.placement)
            continue;
        for (auto& s : r.samples) {
            const StateSample* o = other->sample(s.muscle, s.state);
            if (!o || isPlaceholder(from, *other, *o) || !isPlaceholder(into, r, s))
                continue;
            s = *o;
            ++n;
        }
    }
    return n;
}

void setRegionOrder(Character& character, const std::vector<std::string>& order)
{
    const std::set<std::string> names(order.begin(), order.end());
    if (names.size() != order.size() || order.size() != character.regions.size())
        throw Error("character \"" + character.name + "\": the new order must name each of its " +
                    std::to_string(character.regions.size()) + " regions once");
    std::vector<CharacterRegion> regions;
    for (const auto& name : order)
        regions.push_back(regionNamed(character, name));
    character.regions = std::move(regions);
}

} // namespace coart
