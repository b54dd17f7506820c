#pragma once
// Character — a 2D character of paper §6: a neutral face image plus, per co-articulation region, the region's
// placement and mask on the character, the artist's discretisation (states per muscle) and one reconstruction
// sample per state. State 0 of every muscle is the neutral face itself, so samples exist for states 1..n.
//
// Regions are composited in the order of `regions` (later ones on top where placements overlap); a character
// loaded from a folder keeps its manifest's order, a character built from video keeps the template's.
#include "core/lipsync/MouthShape.h"
#include "core/model/FaceTemplate.h"

#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

namespace coart {

/// Where a state sample came from (kept with it in the project, shown in the studio).
struct SampleProvenance {
    enum class Kind { File, Clip, Generated } kind = Kind::File;
    std::string file;   ///< File: the source file name (PNG or SVG)
    long long clip = 0; ///< Clip: the project's clip id …
    int frame = 0;      ///< … and the frame it was extracted from
};

/// "file", "clip" or "generated": how project files and character packs name a provenance kind.
const char* provenanceKindName(SampleProvenance::Kind kind);
/// The kind named `name` (as provenanceKindName gives); false when it names none.
bool provenanceKindFromName(const std::string& name, SampleProvenance::Kind& kind);

struct StateSample {
    int muscle = 0;      ///< template muscle index
    int state = 1;       ///< 1..states of that muscle
    cv::Mat image;       ///< CV_8UC4 (BGRA), the size of the region's placement
    SampleProvenance provenance;
};

struct CharacterRegion {
    std::string name;          ///< the template region it renders
    cv::Rect placement;        ///< the element's rectangle on the neutral image
    cv::Mat1b mask;            ///< placement-sized, 255 inside
    std::vector<int> muscles;  ///< template muscle indices of the region
    std::vector<int> states;   ///< states per muscle (not counting neutral), parallel to muscles
    std::vector<StateSample> samples;

    /// States of template muscle `muscle` in this region (0 when the region does not have it).
    int statesOf(int muscle) const;
    /// The sample of (muscle, state), state >= 1; nullptr when absent.
    const StateSample* sample(int muscle, int state) const;
};

/// One mouth shape's drawing (core/render/MouthShapes.h).
struct MouthDrawing {
    cv::Mat image; ///< CV_8UC4 (BGRA), the mouth area's size; empty = not drawn
    SampleProvenance provenance;
};

/// The mouth drawings the voice shows while the performer speaks, one per mouth shape over one mouth area
/// (what they mean and how they are used: core/render/MouthShapes.h, which implements these).
struct MouthShapes {
    cv::Rect area;  ///< on the neutral image; empty when the character has no mouth shapes
    cv::Mat1b mask; ///< area-sized, 255 inside
    std::array<MouthDrawing, 9> drawings; ///< indexed by MouthShape

    bool empty() const; ///< no drawing at all
    bool has(MouthShape s) const { return !drawings[static_cast<std::size_t>(s)].image.empty(); }
    /// All of Ⓐ–Ⓕ are drawn: the voice shows the drawings.
    bool talks() const;
    /// The drawing shown for `s` (its fallback when not drawn); nullptr when the character does not talk.
    const cv::Mat* drawingFor(MouthShape s) const;
    /// The drawn shapes' letters in order ("ABCDEFX").
    std::string letters() const;
};

struct Character {
    std::string name;
    cv::Mat neutral;              ///< CV_8UC4 (BGRA) neutral face
    int featherPixels = 10;       ///< alpha ramp width at mask boundaries (§6: 10 pixels)
    std::vector<CharacterRegion> regions;
    MouthShapes mouth;            ///< none by default

    cv::Size canvas() const { return neutral.size(); }
};

/// A region of the template placed on a canvas: its name and muscles, its mask at the canvas size (the
/// template's normalised polygon scaled, or its explicit mask resized) cropped to the mask's bounding box, which
/// becomes the placement. No states or samples yet. Throws coart::Error when the mask is empty.
CharacterRegion placeTemplateRegion(const Region& region, cv::Size canvas);

/// Throws coart::Error naming the character, region, muscle and state of the first problem: a neutral image
/// that is not BGRA, a placement outside the neutral image, a mask of the wrong size or empty, muscles and
/// states not parallel, fewer than one state, a missing, duplicate or wrongly sized sample, a negative feather,
/// and what validateMouthShapes refuses.
void validateCharacter(const Character& c);

} // namespace coart
