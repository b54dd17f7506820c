#include "core/render/VideoSamples.h"

#include "core/Error.h"
#include "core/render/CharacterEditing.h"
#include "core/render/MouthShapes.h"
#include "core/render/SampleArt.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coart {

std::vector<StateSuggestion> suggestStates(const std::vector<CanonicalFrame>& frames, const Region& region,
                                           int muscle, int states)
{
    const std::string where = "region \"" + region.name + "\"";
    if (frames.empty())
        throw Error(where + ": no frames to choose states from");
    if (states < 1)
        throw Error(where + ": needs at least one state, not " + std::to_string(states));
    if (std::find(region.muscles.begin(), region.muscles.end(), muscle) == region.muscles.end())
        throw Error(where + " does not have muscle " + std::to_string(muscle));
    const auto needs = static_cast<std::size_t>(*std::max_element(region.muscles.begin(), region.muscles.end()));
    for (const auto& f : frames)
        if (f.levels.size() <= needs)
            throw Error(where + ": clip " + std::to_string(f.clip) + " frame " + std::to_string(f.frame) + " has " +
                        std::to_string(f.levels.size()) + " muscle levels, too few for the region's muscles");

    std::vector<StateSuggestion> out;
    for (int k = 1; k <= states; ++k) {
        StateSuggestion best;
        best.state = k;
        best.target = static_cast<double>(k) / states;
        double bestScore = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < frames.size(); ++i) {
            const double level = frames[i].levels[static_cast<std::size_t>(muscle)];
            double others = 0.0;
            for (int o : region.muscles)
                if (o != muscle)
                    others += frames[i].levels[static_cast<std::size_t>(o)];
            const double score = std::abs(level - best.target) + others;
            if (score < bestScore - 1e-12) {
                bestScore = score;
                best.frame = i;
                best.level = level;
                best.others = others;
            }
        }
        out.push_back(best);
    }
    return out;
}

std::size_t mostNeutralFrame(const std::vector<CanonicalFrame>& frames)
{
    if (frames.empty())
        throw Error("no frames to find the neutral face in");
    const auto maxLevel = [](const CanonicalFrame& f) {
        return f.levels.empty() ? 0.0 : *std::max_element(f.levels.begin(), f.levels.end());
    };
    const auto it = std::min_element(frames.begin(), frames.end(), [&](const auto& a, const auto& b) {
        return maxLevel(a) < maxLevel(b);
    });
    return static_cast<std::size_t>(it - frames.begin());
}

double mouthOpening(const CanonicalFrame& frame, const FaceTemplate& faceTemplate)
{
    double o = 0;
    for (std::size_t m = 0; m < faceTemplate.muscles.size() && m < frame.levels.size(); ++m)
        if (isLipsApartMuscle(faceTemplate.muscles[m].name) || isJawDropMuscle(faceTemplate.muscles[m].name))
            o = std::max(o, frame.levels[m]);
    return o;
}

std::size_t suggestMouthFrame(const std::vector<CanonicalFrame>& frames, const FaceTemplate& faceTemplate,
                              MouthShape shape)
{
    if (frames.empty())
        throw Error("no frames to suggest mouth shape " + std::string(1, shapeLetter(shape)) + " from");
    const double target = shapeOpenness(shape);
    const auto it = std::min_element(frames.begin(), frames.end(), [&](const auto& a, const auto& b) {
        return std::abs(mouthOpening(a, faceTemplate) - target) < std::abs(mouthOpening(b, faceTemplate) - target);
    });
    return static_cast<std::size_t>(it - frames.begin());
}

StateSample frameSample(const CanonicalFrame& frame, const Character& character, const CharacterRegion& region,
                        const Region& templateRegion, int muscle, int state)
{
    const std::string what = "clip " + std::to_string(frame.clip) + " frame " + std::to_string(frame.frame);
    StateSample s;
    s.muscle = muscle;
    s.state = state;
    const cv::Mat bgra = toBgra(frame.image, what);
    if (bgra.size() == character.canvas()) {
        s.image = sampleFromArt(bgra, character.canvas(), region.placement, false, what);
    } else {
        const cv::Rect canonical = placeTemplateRegion(templateRegion, bgra.size()).placement;
        s.image = sampleFromArt(bgra(canonical), character.canvas(), region.placement, true, what);
    }
    s.provenance.kind = SampleProvenance::Kind::Clip;
    s.provenance.clip = frame.clip;
    s.provenance.frame = frame.frame;
    return s;
}

MouthDrawing mouthFrameDrawing(const CanonicalFrame& frame, const Character& character, const FaceTemplate& faceTemplate)
{
    const std::string what = "clip " + std::to_string(frame.clip) + " frame " + std::to_string(frame.frame);
    Character c = character;
    ensureMouthArea(c);
    const cv::Mat bgra = toBgra(frame.image, what);
    cv::Mat art = bgra;
    const bool scale = bgra.size() != c.canvas();
    if (scale) {
        cv::Rect onCanvas, onFace;
        for (const Region& r : faceTemplate.regions)
            if (isMouthRegion(r.name)) {
                onFace |= placeTemplateRegion(r, bgra.size()).placement;
                onCanvas |= regionNamed(c, r.name).placement;
            }
        if (onCanvas.empty() || onFace.empty())
            throw Error(what + ": the template has no mouth region to take the mouth from");
        const double sx = static_cast<double>(onFace.width) / onCanvas.width;
        const double sy = static_cast<double>(onFace.height) / onCanvas.height;
        const cv::Rect& a = c.mouth.area;
        const cv::Rect src = cv::Rect(static_cast<int>(std::lround(onFace.x + (a.x - onCanvas.x) * sx)),
                                      static_cast<int>(std::lround(onFace.y + (a.y - onCanvas.y) * sy)),
                                      static_cast<int>(std::lround(a.width * sx)),
                                      static_cast<int>(std::lround(a.height * sy))) &
                             cv::Rect({0, 0}, bgra.size());
        if (src.empty())
            throw Error(what + ": the character's mouth area lies outside the face");
        art = bgra(src);
    }
    MouthDrawing d = mouthDrawingFromArt(art, c, c.mouth, scale, what);
    d.provenance = {};
    d.provenance.kind = SampleProvenance::Kind::Clip;
    d.provenance.clip = frame.clip;
    d.provenance.frame = frame.frame;
    return d;
}

} // namespace coart
