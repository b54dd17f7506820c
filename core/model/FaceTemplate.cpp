#include "core/model/FaceTemplate.h"

#include "core/Error.h"
#include "core/io/PrintableText.h"
#include "core/model/CanonicalFace.h"

#include <cmath>
#include <numbers>
#include <set>

namespace coart {

namespace {

template <typename T>
int indexByName(const std::vector<T>& items, const std::string& name)
{
    for (std::size_t i = 0; i < items.size(); ++i)
        if (items[i].name == name)
            return static_cast<int>(i);
    return -1;
}

// An ellipse as a 24-gon in normalised coordinates: the default masks are soft ovals around each feature.
std::vector<cv::Point2d> ellipse(double cx, double cy, double rx, double ry)
{
    constexpr int kVertices = 24;
    std::vector<cv::Point2d> polygon;
    polygon.reserve(kVertices);
    for (int k = 0; k < kVertices; ++k) {
        const double a = 2.0 * std::numbers::pi * k / kVertices;
        polygon.emplace_back(cx + rx * std::cos(a), cy + ry * std::sin(a));
    }
    return polygon;
}

// Names become CSV column headers, OSC addresses, file names in packs and layer names in layered art: letters,
// digits and - _ . + only (a co-articulation gesture is "smile+cheek-pinch"), starting with a letter or digit.
bool safeName(const std::string& name)
{
    const auto alnum = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); };
    if (name.empty() || name.size() > 64 || !alnum(name.front()))
        return false;
    for (char c : name)
        if (!alnum(c) && c != '-' && c != '_' && c != '.' && c != '+')
            return false;
    return true;
}

template <typename T>
void requireUniqueNames(const std::vector<T>& items, const char* kind)
{
    std::set<std::string> seen;
    for (const auto& item : items) {
        if (item.name.empty())
            throw Error(std::string("template: a ") + kind + " has an empty name");
        if (!safeName(item.name))
            throw Error(std::string("template: ") + kind + " name \"" + printableText(item.name) +
                        "\" has characters outside letters, digits and - _ . + (or is over 64 long)");
        if (!seen.insert(item.name).second)
            throw Error(std::string("template: duplicate ") + kind + " name \"" + item.name + "\"");
    }
}

void requireMuscles(const std::vector<int>& muscles, std::size_t count, const std::string& owner)
{
    if (muscles.empty())
        throw Error("template: " + owner + " has no muscles");
    std::set<int> seen;
    for (int m : muscles) {
        if (m < 0 || static_cast<std::size_t>(m) >= count)
            throw Error("template: " + owner + " names unknown muscle index " + std::to_string(m) + " (there are " +
                        std::to_string(count) + " muscles)");
        if (!seen.insert(m).second)
            throw Error("template: " + owner + " names muscle " + std::to_string(m) + " twice");
    }
}

} // namespace

int FaceTemplate::muscleIndex(const std::string& n) const { return indexByName(muscles, n); }
int FaceTemplate::gestureIndex(const std::string& n) const { return indexByName(gestures, n); }
int FaceTemplate::regionIndex(const std::string& n) const { return indexByName(regions, n); }

int FaceTemplate::regionOfMuscle(int muscle) const
{
    for (std::size_t r = 0; r < regions.size(); ++r)
        for (int m : regions[r].muscles)
            if (m == muscle)
                return static_cast<int>(r);
    return -1;
}

// The paper's 16 muscle groups and the 9 gestures of its Fig. 3, then (beyond the paper) the jaw: lips-apart-left /
// -right and jaw-drop (FACS AU25/26/27) in the mouth and chin regions and the mouth-open gesture — 19 muscles, 10
// gestures, 9 regions. Projects and actor packs store the template they were made with, so those made with the
// 16-muscle template keep it.
bool isLipsApartMuscle(const std::string& name) { return name.starts_with("lips-apart"); }

bool isJawDropMuscle(const std::string& name) { return name == "jaw-drop"; }

FaceTemplate defaultTemplate()
{
    FaceTemplate t;
    t.name = "default";
    t.canonicalSize = {canonical::kWidth, canonical::kHeight};
    t.muscles = {
        {"frontalis-left", "brow raise, forehead lines (left)"},
        {"frontalis-centre", "inner brow raise, central forehead lines"},
        {"frontalis-right", "brow raise, forehead lines (right)"},
        {"corrugator-supercilii", "brows pulled together and down, vertical lines between them"},
        {"orbicularis-oculi-left", "squint, crow's feet, lower lid up (left)"},
        {"orbicularis-oculi-right", "squint, crow's feet, lower lid up (right)"},
        {"eyelid-left", "blink (left)"},
        {"eyelid-right", "blink (right)"},
        {"levator-labii-superioris", "snarl: upper lip up, nose wrinkles"},
        {"zygomaticus-major-left", "smile: corner up and out, nasolabial fold, cheek up (left)"},
        {"zygomaticus-major-right", "smile: corner up and out, nasolabial fold, cheek up (right)"},
        {"buccinator-left", "cheek pinch: corner pulled in and tight (left)"},
        {"buccinator-right", "cheek pinch: corner pulled in and tight (right)"},
        {"depressor-anguli-oris-left", "mouth corner down (left)"},
        {"depressor-anguli-oris-right", "mouth corner down (right)"},
        {"mentalis", "chin raised and crinkled"},
        // Beyond the paper (issue 16): speech. The jaw's drop (FACS AU26/27: masseter and temporalis relax, the
        // digastric pulls) and the lips parting with it (AU25: depressor labii inferioris, orbicularis oris
        // relaxing) act on the whole mouth and the chin. A muscle belongs to one co-articulation region, so the
        // group is split like the frontalis: one muscle per region it reaches, all actuated by one gesture.
        // In the mouth regions it competes with the smile, so an open mouth is read as an open mouth.
        {"lips-apart-left", "lips part, lower lip and corner drop with the jaw (left)"},
        {"lips-apart-right", "lips part, lower lip and corner drop with the jaw (right)"},
        {"jaw-drop", "jaw drops: chin down, lower lip away from the upper"},
    };
    // Paper Fig. 3, in its order, then the mouth opening.
    t.gestures = {
        {"forehead-raise", "Raise both eyebrows as high as you can.", {0, 1, 2}},
        {"eye-squint", "Squint both eyes tightly.", {4, 5}},
        {"eye-blink", "Close both eyes slowly.", {6, 7}},
        {"smile", "Smile broadly without opening the mouth.", {9, 10}},
        {"frown-mouth", "Pull both corners of the mouth down.", {13, 14}},
        {"cheek-pinch", "Pull the corners of the mouth in and tight.", {11, 12}},
        {"frown-brow", "Knit your brows together and down.", {3}},
        {"chin-crinkle", "Push your chin up and crinkle it.", {15}},
        {"snarl", "Lift your upper lip and wrinkle your nose.", {8}},
        {"mouth-open", "Let your jaw drop and open your mouth wide, without smiling.", {16, 17, 18}},
    };
    t.regions = {
        {"forehead-left", {0}, ellipse(0.24, 0.15, 0.17, 0.13), {}},
        {"brow-centre", {1, 3}, ellipse(0.50, 0.20, 0.12, 0.14), {}},
        {"forehead-right", {2}, ellipse(0.76, 0.15, 0.17, 0.13), {}},
        {"eye-left", {4, 6}, ellipse(0.29, 0.37, 0.18, 0.10), {}},
        {"eye-right", {5, 7}, ellipse(0.71, 0.37, 0.18, 0.10), {}},
        {"nose", {8}, ellipse(0.50, 0.52, 0.12, 0.13), {}},
        {"mouth-left", {9, 11, 13, 16}, ellipse(0.36, 0.75, 0.15, 0.11), {}},
        {"mouth-right", {10, 12, 14, 17}, ellipse(0.64, 0.75, 0.15, 0.11), {}},
        {"chin", {15, 18}, ellipse(0.50, 0.91, 0.15, 0.08), {}},
    };
    return t;
}

void validateTemplate(const FaceTemplate& t)
{
    if (t.muscles.empty())
        throw Error("template \"" + t.name + "\": no muscles");
    if (t.regions.empty())
        throw Error("template \"" + t.name + "\": no regions");
    if (t.canonicalSize.width < 16 || t.canonicalSize.height < 16 || t.canonicalSize.width > 4096 ||
        t.canonicalSize.height > 4096)
        throw Error("template \"" + t.name + "\": canonical size " + std::to_string(t.canonicalSize.width) + "x" +
                    std::to_string(t.canonicalSize.height) + " is outside 16..4096");
    requireUniqueNames(t.muscles, "muscle");
    requireUniqueNames(t.gestures, "gesture");
    requireUniqueNames(t.regions, "region");
    for (const auto& g : t.gestures)
        requireMuscles(g.muscles, t.muscles.size(), "gesture \"" + g.name + "\"");
    std::set<int> claimed;
    for (const auto& r : t.regions) {
        const std::string owner = "region \"" + r.name + "\"";
        requireMuscles(r.muscles, t.muscles.size(), owner);
        for (int m : r.muscles)
            if (!claimed.insert(m).second)
                throw Error("template: muscle \"" + t.muscles[m].name + "\" is in two regions (second: " + r.name +
                            ")");
        if (!r.mask.empty()) {
            if (r.mask.size() != t.canonicalSize)
                throw Error("template: " + owner + " mask is " + std::to_string(r.mask.cols) + "x" +
                            std::to_string(r.mask.rows) + ", the canonical frame is " +
                            std::to_string(t.canonicalSize.width) + "x" + std::to_string(t.canonicalSize.height));
            if (cv::countNonZero(r.mask) == 0)
                throw Error("template: " + owner + " mask is empty");
            continue;
        }
        if (r.polygon.size() < 3)
            throw Error("template: " + owner + " needs a mask or a polygon of at least 3 points");
        for (const auto& p : r.polygon)
            if (!(p.x >= -0.5 && p.x <= 1.5 && p.y >= -0.5 && p.y <= 1.5))
                throw Error("template: " + owner + " polygon point (" + std::to_string(p.x) + ", " +
                            std::to_string(p.y) + ") is far outside the canonical frame [0,1]");
    }
}

} // namespace coart
