#pragma once
// LayerMapping — a layered drawing (LayeredImage.h) becomes a character by the names of its layers, the
// convention of docs/layered-art.md:
//
//   neutral                         the neutral face (state 0 of every muscle)
//   REGION/MUSCLE/K  or  MUSCLE/K   state K (1, 2, …) of template muscle MUSCLE in region REGION
//   mouth/A … mouth/H, mouth/X      the drawing of that mouth shape (issue 25; core/render/MouthShapes.h)
//
// A layer's path is its groups and its name joined by '/', so a group "mouth-left" holding a group
// "zygomaticus-major-left" holding layers "1", "2", "3" names three states, as does one layer named
// "mouth-left/zygomaticus-major-left/2". Names compare case-insensitively with spaces and underscores read as
// '-'; outer groups that name no region are ignored (a "face" group around everything). Visibility does not
// matter: artists hide the states they are not drawing.
//
// Each layer is placed on the canvas at its offset and the result cropped to the region's placement
// (core/render/SampleArt.h: art of the canvas size). A muscle with layers gets as many states as its highest K;
// a K without a layer keeps the neutral placeholder (and is listed). A mouth shape's layer is cropped to the
// character's mouth area (its default, the mouth regions' union, when it has none yet). Layers that fit no rule
// are returned with
// the reason, for the artist to assign by hand; they never make the import fail.
#include "core/art/LayeredImage.h"
#include "core/lipsync/MouthShape.h"
#include "core/model/FaceTemplate.h"
#include "core/render/Character.h"

#include <optional>
#include <string>
#include <vector>

namespace coart {

/// What a layer's path names under the convention, or why it names nothing.
struct LayerTarget {
    enum class Kind { Neutral, State, Mouth } kind = Kind::State;
    std::string region; ///< State: the template region
    int muscle = -1;    ///< State: template muscle index
    int state = 0;      ///< State: 1..
    MouthShape shape = MouthShape::X; ///< Mouth: the shape drawn
};

/// The target of layer path `path` in `faceTemplate`; nullopt with `why` set when it names none.
std::optional<LayerTarget> layerTarget(const std::string& path, const FaceTemplate& faceTemplate, std::string& why);

struct MappedLayer {
    std::string layer; ///< its path
    LayerTarget target;
};

struct UnmatchedLayer {
    std::string layer; ///< its path
    std::string reason;
};

struct LayeredImport {
    Character character;                 ///< validated
    bool created = false;                ///< a new character (else the existing one changed)
    std::vector<MappedLayer> mapped;     ///< in the file's order
    std::vector<UnmatchedLayer> unmatched;
    std::vector<LayerTarget> placeholders; ///< states below a muscle's highest K that no layer filled
    /// Set when a new character's neutral face is not a layer named "neutral" but what stood in for it (the
    /// file's merged image, else its bottom layer): "FILE: no layer named "neutral": …", for the import's report.
    std::string neutralStandIn;
};

/// A new character `name` on the file's canvas: the neutral layer is its neutral face, the template's regions
/// placed on it (placeTemplateRegion), then every state layer mapped. A file without a layer named neutral (a
/// Photoshop file drawn without the convention in mind) is not refused: its merged image stands in, or, when it
/// has none, its bottom layer that names no state (the bottom layer when all do), and `neutralStandIn` says so.
/// Throws coart::Error naming the file when it has no layer at all or the result does not validate.
LayeredImport importLayeredAsNew(const LayeredImage& art, const std::string& name, const FaceTemplate& faceTemplate);

/// `existing` with the file's layers mapped onto its regions (its placements and masks kept); a neutral layer
/// replaces its neutral face (and the placeholders made from it). The file's canvas must be the character's.
/// Muscles without layers keep their states and samples. Throws coart::Error naming the file and character.
LayeredImport importLayeredInto(const LayeredImage& art, const Character& existing, const FaceTemplate& faceTemplate);

} // namespace coart
