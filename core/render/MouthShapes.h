#pragma once
// MouthShapes — a character's mouth drawings for the voice (issue 25): one drawing per Preston Blair / Rhubarb
// mouth shape (core/lipsync/MouthShape.h) over one mouth area of the neutral image. While the performer speaks,
// the drawing of the cue's shape replaces the blend of the character's mouth regions (Compositor); when silent,
// the face drives those regions as before.
//
// A character talks with its drawings once the basic shapes Ⓐ–Ⓕ are all drawn; Ⓖ, Ⓗ and Ⓧ are optional and fall
// back as Rhubarb documents (G → B, H → C, X → A: MouthShapeSet::map). A partial set is kept (an artist fills the
// slots one at a time) but does not talk: such a character, like one without drawings, opens its mouth regions
// with the voice's loudness instead (core/analyze/VoiceMouth.h). Ⓧ (rest) is what the voice says in silence, and in
// silence the face drives the mouth, so a drawn Ⓧ is carried (packs, other tools reading Rhubarb cues) but not
// composited.
//
// The mouth area is its own rectangle and mask, not the regions': by default the union of the mouth regions
// (defaultMouthArea), and it stays where it was drawn when a region moves, so the drawings keep their size.
#include "core/lipsync/MouthShape.h"
#include "core/render/Character.h"
#include "core/render/StateCrossFade.h"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace coart {

// MouthDrawing and MouthShapes themselves are declared in Character.h (a Character holds them); their members
// are implemented here.

/// A region the mouth drawings replace while the voice speaks: the template's mouth regions, named "mouth" or
/// "mouth-…" (the default template's mouth-left and mouth-right; DESIGN.md's region template).
bool isMouthRegion(const std::string& region);

/// The default mouth area of `character`: the union of its mouth regions' masks on the canvas, cropped to their
/// bounding box (area, mask; no drawings). Throws coart::Error naming the character when it has no mouth region.
MouthShapes defaultMouthArea(const Character& character);

/// The drawing made from `art` for the mouth area (core/render/SampleArt.h: art of the canvas size is cropped,
/// art of the area's size used as it is, any other size scaled when `scale`, else refused); `file` is its
/// provenance. Throws coart::Error naming `file`.
MouthDrawing mouthDrawingFromArt(const cv::Mat& art, const Character& character, const MouthShapes& mouth, bool scale,
                                 const std::string& file);

/// Gives `character` its default mouth area (defaultMouthArea) when it has none; a no-op otherwise.
void ensureMouthArea(Character& character);
/// Puts `drawing` in the slot of `shape` (ensureMouthArea first). Does not validate (the store does).
void setMouthDrawing(Character& character, MouthShape shape, MouthDrawing drawing);
/// Empties the slot of `shape`; the area stays while other drawings use it (they keep their size), and goes with
/// the last one.
void clearMouthDrawing(Character& character, MouthShape shape);

/// Throws coart::Error naming the character and the shape: drawings without an area, an area outside the canvas, a
/// mask of the wrong size or empty, a drawing that is not BGRA of the area's size.
void validateMouthShapes(const Character& character);

/// The voice's mouth in one frame: mouth drawings with their weights, adding up to at most 1; the rest is the
/// face's own mouth (the mouth regions' blend). Empty: the face's mouth alone. One drawing at weight 1 is the cue's.
using MouthMix = std::vector<std::pair<MouthShape, double>>;

/// The mouth of a cue shown at once: its drawing at weight 1, nothing for silence (Ⓧ) or no cue.
MouthMix mouthMixOf(std::optional<MouthShape> voice);

/// Softens the change from one mouth drawing to the next over `frames` frames, as the regions' states cross-fade
/// (StateCrossFade moves the weights: the drawings are the states of one region whose neutral is the face's
/// mouth), so Ⓒ → Ⓓ is a blend of the two drawings and the voice falling silent blends back to the face. A
/// closure is the exception: Ⓐ is drawn whole at once, never faded in — a closure a frame long (M, B, P are short)
/// would otherwise never shut the lips — and from there fades out like any drawing.
class MouthCrossFade {
public:
    /// 0 or 1: no fade. Throws coart::Error when negative.
    explicit MouthCrossFade(int frames);
    /// The mouth to draw this frame for the frame's cue.
    MouthMix step(std::optional<MouthShape> voice);
    void reset() { fade_.reset(); }

private:
    StateCrossFade fade_;
};

} // namespace coart
