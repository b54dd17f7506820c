#include "core/art/LayerMapping.h"

#include "core/Error.h"
#include "core/render/CharacterEditing.h"
#include "core/render/MouthShapes.h"
#include "core/render/SampleArt.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <map>

namespace coart {

namespace {

constexpr int kMaxState = 64; // more states than any discretisation an artist draws

std::string inQuotes(const std::string& s) { return "\"" + s + "\""; }

// Lower case, trimmed, spaces and underscores as '-', a trailing ".png" dropped (GIMP names a layer opened from
// a file after the file).
std::string normalised(std::string part)
{
    for (char& ch : part) {
        ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        if (ch == ' ' || ch == '_')
            ch = '-';
    }
    const auto first = part.find_first_not_of('-'), last = part.find_last_not_of('-');
    part = first == std::string::npos ? std::string() : part.substr(first, last - first + 1);
    if (part.size() > 4 && part.ends_with(".png"))
        part.resize(part.size() - 4);
    return part;
}

std::vector<std::string> parts(const std::string& path)
{
    std::vector<std::string> out;
    std::size_t at = 0;
    for (;;) {
        const auto slash = path.find('/', at);
        std::string p = normalised(path.substr(at, slash == std::string::npos ? std::string::npos : slash - at));
        if (!p.empty())
            out.push_back(std::move(p));
        if (slash == std::string::npos)
            return out;
        at = slash + 1;
    }
}

std::string muscleNames(const FaceTemplate& t, const Region& r)
{
    std::string s;
    for (int m : r.muscles)
        s += (s.empty() ? "" : ", ") + t.muscles[static_cast<std::size_t>(m)].name;
    return s;
}

std::string fileName(const LayeredImage& art) { return std::filesystem::path(art.file).filename().string(); }

// Sorts the layers into the neutral one, the state ones (first of each target wins) and the unmatched ones.
struct Sorted {
    const Layer* neutral = nullptr;
    std::map<std::pair<std::string, int>, std::map<int, const Layer*>> states; // (region, muscle) → K → layer
    std::map<MouthShape, const Layer*> mouth;
    std::vector<MappedLayer> mapped;
    std::vector<UnmatchedLayer> unmatched;
};

Sorted sortLayers(const LayeredImage& art, const FaceTemplate& t, const Character* existing)
{
    Sorted s;
    for (const Layer& layer : art.layers) {
        const std::string path = layer.path();
        std::string why;
        const std::optional<LayerTarget> target = layerTarget(path, t, why);
        if (!target) {
            s.unmatched.push_back({path, why});
            continue;
        }
        if (target->kind == LayerTarget::Kind::Neutral) {
            if (s.neutral) {
                s.unmatched.push_back({path, "a second neutral layer (the first, " + inQuotes(s.neutral->path()) +
                                                 ", is the neutral face)"});
                continue;
            }
            s.neutral = &layer;
        } else if (target->kind == LayerTarget::Kind::Mouth) {
            const Layer*& slot = s.mouth[target->shape];
            if (slot) {
                s.unmatched.push_back({path, "a second layer for that mouth shape (the first is " +
                                                 inQuotes(slot->path()) + ")"});
                continue;
            }
            slot = &layer;
        } else {
            if (existing && std::none_of(existing->regions.begin(), existing->regions.end(),
                                         [&](const CharacterRegion& r) { return r.name == target->region; })) {
                s.unmatched.push_back({path, "character " + inQuotes(existing->name) + " has no region " +
                                                 inQuotes(target->region)});
                continue;
            }
            auto& slot = s.states[{target->region, target->muscle}][target->state];
            if (slot) {
                s.unmatched.push_back({path, "a second layer for that state (the first is " +
                                                 inQuotes(slot->path()) + ")"});
                continue;
            }
            slot = &layer;
        }
        s.mapped.push_back({path, *target});
    }
    return s;
}

void checkCanvas(const LayeredImage& art)
{
    if (art.canvas.width <= 0 || art.canvas.height <= 0)
        throw Error(art.file + ": the layered file has an empty canvas");
}

// Every state layer into its muscle's samples: states 1..highest K, the gaps keeping placeholders.
void mapStates(const LayeredImage& art, const Sorted& s, LayeredImport& out)
{
    Character& c = out.character;
    for (const auto& [key, byState] : s.states) {
        CharacterRegion& region = regionNamed(c, key.first);
        const int muscle = key.second;
        const int states = byState.rbegin()->first;
        std::vector<StateSample> samples;
        for (int k = 1; k <= states; ++k) {
            const auto it = byState.find(k);
            if (it == byState.end()) {
                samples.push_back(placeholderSample(c, region, muscle, k));
                out.placeholders.push_back({LayerTarget::Kind::State, key.first, muscle, k});
                continue;
            }
            const std::string path = it->second->path();
            StateSample sample;
            sample.muscle = muscle;
            sample.state = k;
            sample.image = sampleFromArt(layerOnCanvas(*it->second, art.canvas), c.canvas(), region.placement, false,
                                         art.file + ": layer " + inQuotes(path));
            sample.provenance.kind = SampleProvenance::Kind::File;
            sample.provenance.file = fileName(art) + "#" + path;
            samples.push_back(std::move(sample));
        }
        setMuscleSamples(region, muscle, std::move(samples));
    }
}

// Every mouth layer into its drawing over the character's mouth area (the default one when it has none yet).
void mapMouth(const LayeredImage& art, const Sorted& s, LayeredImport& out)
{
    if (s.mouth.empty())
        return;
    Character& c = out.character;
    try {
        ensureMouthArea(c);
    } catch (const Error& e) {
        throw Error(art.file + ": " + e.what());
    }
    for (const auto& [shape, layer] : s.mouth) {
        MouthDrawing d = mouthDrawingFromArt(layerOnCanvas(*layer, art.canvas), c, c.mouth, false,
                                             art.file + ": layer " + inQuotes(layer->path()));
        d.provenance.file = fileName(art) + "#" + layer->path();
        c.mouth.drawings[static_cast<std::size_t>(shape)] = std::move(d);
    }
}

void finish(const LayeredImage& art, LayeredImport& out)
{
    try {
        validateCharacter(out.character);
    } catch (const Error& e) {
        throw Error(art.file + ": " + e.what());
    }
}

// The neutral face of a new character from a file without a neutral layer (see importLayeredAsNew), noted in
// `out`; the bottom layer that stands in is taken out of the unmatched ones.
cv::Mat standInNeutral(const LayeredImage& art, const Sorted& s, LayeredImport& out)
{
    const std::string none = art.file + ": no layer named \"neutral\": ";
    if (!art.merged.empty() && art.merged.size() == art.canvas) {
        out.neutralStandIn = none + "the file's merged image is the neutral face (name a layer neutral to choose it)";
        return art.merged.clone();
    }
    if (art.layers.empty())
        throw Error(art.file + ": no layer named \"neutral\", and no merged image or layer to stand in for the "
                               "neutral face a new character needs");
    const auto namesState = [&](const Layer& layer) {
        for (const auto& [key, byState] : s.states)
            for (const auto& [k, l] : byState)
                if (l == &layer)
                    return true;
        return false;
    };
    auto bottom = std::find_if(art.layers.rbegin(), art.layers.rend(), [&](const Layer& l) { return !namesState(l); });
    const Layer& chosen = bottom != art.layers.rend() ? *bottom : art.layers.back();
    const std::string path = chosen.path();
    const auto unmatched = std::find_if(out.unmatched.begin(), out.unmatched.end(),
                                        [&](const UnmatchedLayer& u) { return u.layer == path; });
    if (unmatched != out.unmatched.end()) {
        out.unmatched.erase(unmatched);
        out.mapped.push_back({path, LayerTarget{LayerTarget::Kind::Neutral, {}, -1, 0}});
    }
    out.neutralStandIn = none + "the bottom layer " + inQuotes(path) +
                         " is the neutral face (the file has no merged image; name a layer neutral to choose it)";
    return layerOnCanvas(chosen, art.canvas);
}

} // namespace

std::optional<LayerTarget> layerTarget(const std::string& path, const FaceTemplate& t, std::string& why)
{
    const std::vector<std::string> p = parts(path);
    if (p.empty()) {
        why = "the layer has no name";
        return std::nullopt;
    }
    if (p.back() == "neutral")
        return LayerTarget{LayerTarget::Kind::Neutral, {}, -1, 0};
    if (p.size() >= 2 && p[p.size() - 2] == "mouth") {
        const std::string& letter = p.back();
        if (letter.size() != 1 || !((letter[0] >= 'a' && letter[0] <= 'h') || letter[0] == 'x')) {
            why = "mouth shape " + inQuotes(letter) + " is not one of A-H or X";
            return std::nullopt;
        }
        LayerTarget mouth{LayerTarget::Kind::Mouth, {}, -1, 0};
        mouth.shape = shapeFromLetter(static_cast<char>(std::toupper(static_cast<unsigned char>(letter[0]))));
        return mouth;
    }
    int k = 0;
    const std::string& last = p.back();
    const auto r = std::from_chars(last.data(), last.data() + last.size(), k);
    const bool number = r.ec == std::errc() && r.ptr == last.data() + last.size();
    if (!number || p.size() < 2) {
        why = "not named neutral, REGION/MUSCLE/K, MUSCLE/K or mouth/A-H, X";
        return std::nullopt;
    }
    if (k < 1 || k > kMaxState) {
        why = "state " + last + " is not 1.." + std::to_string(kMaxState) +
              (k == 0 ? " (state 0 is the neutral face: name that layer neutral)" : "");
        return std::nullopt;
    }
    const std::string& muscleName = p[p.size() - 2];
    const int muscle = t.muscleIndex(muscleName);
    const int explicitRegion = p.size() >= 3 ? t.regionIndex(p[p.size() - 3]) : -1;
    if (muscle < 0) {
        why = inQuotes(muscleName) + " is not a muscle of template " + inQuotes(t.name);
        if (explicitRegion >= 0)
            why += " (region " + inQuotes(t.regions[static_cast<std::size_t>(explicitRegion)].name) + " has " +
                   muscleNames(t, t.regions[static_cast<std::size_t>(explicitRegion)]) + ")";
        return std::nullopt;
    }
    const int region = t.regionOfMuscle(muscle);
    if (region < 0) {
        why = "muscle " + inQuotes(muscleName) + " is in no region of template " + inQuotes(t.name);
        return std::nullopt;
    }
    if (explicitRegion >= 0 && explicitRegion != region) {
        why = "muscle " + inQuotes(muscleName) + " is not in region " +
              inQuotes(t.regions[static_cast<std::size_t>(explicitRegion)].name) + " (it is in " +
              inQuotes(t.regions[static_cast<std::size_t>(region)].name) + ")";
        return std::nullopt;
    }
    return LayerTarget{LayerTarget::Kind::State, t.regions[static_cast<std::size_t>(region)].name, muscle, k};
}

LayeredImport importLayeredAsNew(const LayeredImage& art, const std::string& name, const FaceTemplate& t)
{
    checkCanvas(art);
    const Sorted s = sortLayers(art, t, nullptr);
    LayeredImport out;
    out.created = true;
    out.mapped = s.mapped;
    out.unmatched = s.unmatched;
    const cv::Mat neutral = s.neutral ? layerOnCanvas(*s.neutral, art.canvas) : standInNeutral(art, s, out);
    out.character = newCharacter(name, neutral, art.canvas, t);
    mapStates(art, s, out);
    mapMouth(art, s, out);
    finish(art, out);
    return out;
}

LayeredImport importLayeredInto(const LayeredImage& art, const Character& existing, const FaceTemplate& t)
{
    checkCanvas(art);
    if (art.canvas != existing.canvas())
        throw Error(art.file + ": the canvas is " + std::to_string(art.canvas.width) + "x" +
                    std::to_string(art.canvas.height) + ", character " + inQuotes(existing.name) + " is " +
                    std::to_string(existing.canvas().width) + "x" + std::to_string(existing.canvas().height));
    const Sorted s = sortLayers(art, t, &existing);
    LayeredImport out;
    out.character = existing;
    out.mapped = s.mapped;
    out.unmatched = s.unmatched;
    if (s.neutral) {
        // The placeholders showed the old neutral face: they follow the new one.
        Character& c = out.character;
        c.neutral = layerOnCanvas(*s.neutral, art.canvas);
        for (auto& region : c.regions)
            for (auto& sample : region.samples)
                if (isPlaceholder(existing, region, sample))
                    sample = placeholderSample(c, region, sample.muscle, sample.state);
    }
    mapStates(art, s, out);
    mapMouth(art, s, out);
    finish(art, out);
    return out;
}

} // namespace coart
