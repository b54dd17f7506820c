#pragma once
// CharacterEditing — the changes an artist makes to a character, as plain functions on core/render/Character.h
// values: what the studio's undo commands and `coart character …` apply before the project stores the result
// (db/CharacterEdits.h). None of them validates; the store validates the whole character after every change.
//
// A state with no drawing yet holds a *placeholder*: the neutral face under the placement (provenance
// "generated"). So a character is valid at every step of its authoring (every state has a sample) and an
// unfinished state simply looks neutral in the preview.
#include "core/model/FaceTemplate.h"
#include "core/render/Character.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace coart {

/// The region named `name`; coart::Error naming the character and listing its regions when absent.
CharacterRegion& regionNamed(Character& character, const std::string& name);
const CharacterRegion& regionNamed(const Character& character, const std::string& name);

/// The neutral face under the region's placement as the sample of (muscle, state), provenance Generated.
StateSample placeholderSample(const Character& character, const CharacterRegion& region, int muscle, int state);
/// True when `sample` is a placeholder (generated, and pixel for pixel the neutral under the placement).
bool isPlaceholder(const Character& character, const CharacterRegion& region, const StateSample& sample);

/// A new character: `neutral` (8-bit, any channels) scaled to `canvas` when its size differs (an empty canvas
/// keeps the image's size), every region of the template placed on it (placeTemplateRegion) with one state per
/// muscle holding its placeholder. Throws coart::Error for an empty name or image.
Character newCharacter(const std::string& name, const cv::Mat& neutral, cv::Size canvas, const FaceTemplate& t);

/// What a new placement of another size does to the region's mask and drawings.
enum class PlacementArt {
    Keep,  ///< they stay where they are on the canvas, cut to the new rectangle: where it grows, the mask is out
           ///< and each drawing shows the neutral face there (as a placeholder does), so art that meets the art
           ///< of a neighbouring region still meets it
    Scale, ///< they are scaled to the new rectangle (premultiplied: core/render/AlphaResize.h), the mask
           ///< re-thresholded — only when the artist asks for it
};

/// Moves or resizes the region's placement (inside the canvas, else coart::Error). A move (same size) carries
/// the mask and drawings with it; a new size keeps or scales them as `art` says. Placeholders always show the
/// neutral under the new placement.
void setRegionPlacement(const Character& character, CharacterRegion& region, const cv::Rect& placement,
                        PlacementArt art);

/// Moves or resizes the mouth area of `mouth` (a copy of `character`'s, which gives the neutral face) as a region's
/// placement moves (setRegionPlacement): a move carries the mask and the drawings with it; a new size keeps them
/// where they are on the canvas (cut: where the area grows the mask is out and the drawings show the neutral face)
/// or scales them. Throws coart::Error when the area leaves the canvas or the character has no mouth area.
void setMouthArea(const Character& character, MouthShapes& mouth, const cv::Rect& area, PlacementArt art);

/// Sets the number of states of `muscle` (>= 1): new states get placeholders, states above `states` lose their
/// samples. Throws coart::Error when the region has no such muscle or `states` < 1.
void setMuscleStateCount(const Character& character, CharacterRegion& region, int muscle, int states);

/// The samples of `muscle`, states 1..n in order (what a discretisation row shows).
std::vector<StateSample> muscleSamples(const CharacterRegion& region, int muscle);
/// Replaces every sample of `muscle` by `samples` (states 1..samples.size(), renumbered in order) and sets its
/// state count to their number. Throws coart::Error when the region has no such muscle or `samples` is empty.
void setMuscleSamples(CharacterRegion& region, int muscle, std::vector<StateSample> samples);

/// Puts `sample` in its (muscle, state) slot, replacing what was there. Throws coart::Error when the region has
/// no such muscle or state.
void setStateSample(CharacterRegion& region, StateSample sample);

/// The outline of the mask as a polygon in placement coordinates (the largest outer contour, simplified to
/// within `tolerance` pixels), for vertex editing. Empty for an empty mask.
std::vector<cv::Point> maskOutline(const cv::Mat1b& mask, double tolerance = 1.0);
/// `polygon` (placement coordinates) filled into a mask of `size`.
cv::Mat1b maskFromPolygon(const std::vector<cv::Point>& polygon, cv::Size size);
/// Paints (255) or erases (0) a stroke through `points` (placement coordinates) with a round brush of `radius`.
void paintMask(cv::Mat1b& mask, const std::vector<cv::Point>& points, int radius, bool erase);

/// The states of `before` that hold art (not placeholders) and that `after` gives another drawing: what storing
/// `after` in place of `before` would overwrite (regions, muscles and states matched by name and number).
int drawnStatesReplaced(const Character& before, const Character& after);
/// Each placeholder state of `into` for which `from` has art (same region, muscle and state, same placement)
/// takes it from `from`; states holding art keep theirs. Returns how many states were filled.
int fillPlaceholderStates(Character& into, const Character& from);

/// Reorders the regions to `order` (every region name exactly once). Throws coart::Error otherwise.
void setRegionOrder(Character& character, const std::vector<std::string>& order);

} // namespace coart
