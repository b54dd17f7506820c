#pragma once
// OpeningFusion — the lips follow the lips (issue 28): with a model whose training calibrated the actor's mouth
// opening (core/model/MouthCalibration.h) and a frame with landmarks, the levels of the muscles that open the mouth
// (lips apart, jaw drop) are read from the landmarks' inner-lip opening instead of from the region's appearance.
//
// Why the observation replaces the appearance's level rather than being averaged with it: the appearance level of
// these muscles is the paper's §5.1.1 state of the whole region, a region that also smiles, frowns and pinches;
// on real talking footage it hardly follows the lips (Pexels clip: r 0.11 against the opening, jaw-drop never
// above its gate), while the opening measures exactly the one quantity these muscles stand for. An average
// weighted by reliability would give the appearance almost no weight, and it cannot be weighted honestly: training
// has no held-out frames to measure the appearance's error on (its own frames are read back almost exactly).
//
// The opening measured is not all the lips': a smile stretches the inner lips apart, a snarl lifts the upper one.
// Training keeps, per such muscle, the opening of its gesture at full actuation; the part of a frame's opening that
// the appearance's active muscles explain (rest + level · (that opening − rest), the largest) is the base the lips'
// level is read above (MouthCalibration::explainedOpening) — the additive model of co-articulation
// (CoarticulationSeparation.h), with one member measured.
//
// What the appearance keeps: the region's choice among its other muscles. Per region holding a calibrated muscle:
// - the region's winner is one of the other muscles (a smile, a pinch): it stays as classified, and the calibrated
//   muscles get the opening's levels beside it — a laugh is a smile with open lips, the co-articulation the single
//   active muscle of §5.1.1 cannot hold; the character shows the stronger (core/render/StateMapping.h);
// - the winner opens the mouth (lips apart, the mouth-open gesture, speech) or the region is neutral: the region's
//   state becomes the opening's — neutral when the lips are measured at rest, else the region's entry for that
//   muscle at the training state nearest the measured level.
// Frames without landmarks (a lost face, the markers aligner) and models without the calibration are unchanged.
//
// StreamAnalyzer applies it after the temporal filter, so the measured muscles follow the lips frame by frame: the
// mouth's smoothing (half the new level each frame) and its two-frame switch exist for the appearance's jitter
// between muscles, and on the synthetic talker (5 syllables a second, 6 frames each) they cut lips-apart against
// the truth from r 0.69 to 0.56. The opening needs no such filter: inside the rest's noise band it reads 0.
#include "core/analyze/FrameAnalyzer.h"

namespace coart {

/// Applies the opening (core/face/MouthOpening.h; NaN: not measured) to one frame's analysis by `model`.
void followMouthOpening(const ActorModel& model, double opening, FrameAnalysis& analysis);

} // namespace coart
