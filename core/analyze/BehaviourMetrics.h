#pragma once
// BehaviourMetrics — what a user of natural footage checks on top of the per-frame errors (issue 28): does every
// blink reach both eyes of the character, and how far; does the character smile while the performer only talks;
// do the lips follow the lips. Predicted muscle curves against ground truth, by the template's gestures: the
// eye-blink gesture's muscles (the lids), the smile gesture's, the speech muscles (speechMuscles()).
#include "core/analyze/Curves.h"
#include "core/model/FaceTemplate.h"

#include <nlohmann/json.hpp>

#include <vector>

namespace coart {

struct BlinkMetrics {
    int blinks = 0;          ///< runs of frames where a true lid level exceeds kBlinkLevel, both lids together
    int full = 0;            ///< of them, closing to kFullBlink or more
    int bothEyes = 0;        ///< blinks in which both predicted lids exceed kPredictedNeutralLevel (Evaluation.h)
    int anyEye = 0;          ///< … one of them at least
    double levelAtClosure = 0; ///< mean predicted lid level at the most-closed true frame of the full blinks
};

struct TalkingMetrics {
    int frames = 0;          ///< frames where a speech muscle's truth is ≥ kTrueNeutralLevel and the smile's is not
    double smileMean = 0;    ///< mean predicted smile level (the stronger side) over those frames
    double smileMax = 0;
    int smileFrames = 0;     ///< of them, frames where a predicted smile muscle exceeds kPredictedNeutralLevel
    int open = 0;            ///< of them, frames where the truth opens the lips to kActiveLevel (Evaluation.h) …
    int openSeen = 0;        ///< … and a predicted speech muscle exceeds kPredictedNeutralLevel: talking read as talking
};

struct BehaviourMetrics {
    BlinkMetrics blinks;
    TalkingMetrics talking;
    /// Pearson r of predicted against true opening over all frames: lips (mean of the speech muscles of the mouth
    /// regions) and jaw (the speech muscle of the chin region); NaN when either curve is constant.
    double lipsApartR = 0, jawDropR = 0;
};

inline constexpr double kBlinkLevel = 0.3; ///< a true lid level above this is (part of) a blink
inline constexpr double kFullBlink = 0.9;

/// `predicted`, `truth`: one vector of template-muscle levels per frame (as evaluateCurves). A template without an
/// eye-blink, smile or mouth-open gesture gives zeros for that part.
BehaviourMetrics evaluateBehaviour(const FaceTemplate& t, const std::vector<std::vector<double>>& predicted,
                                   const std::vector<std::vector<double>>& truth);

/// Lips against the landmarks' inner-lip opening (MouthOpening.h) on any clip, real ones included: over the frames
/// with a measured opening, Pearson r of the mean predicted lips-apart (the speech muscles of the mouth regions)
/// and of jaw-drop (the chin's) against it; NaN when undefined (no frames, a constant curve).
struct OpeningAgreement {
    int frames = 0;
    double lipsR = 0, jawR = 0;
};
OpeningAgreement lipsAgainstOpening(const FaceTemplate& t, const std::vector<CurveFrame>& frames);

/// Pearson's r of two curves of the same length; NaN when either is constant or they are empty.
double pearsonR(const std::vector<double>& a, const std::vector<double>& b);

/// {"blinks": {count, full, both_eyes, any_eye, level_at_closure}, "talking": {frames, smile_mean, smile_max,
/// smile_frames, open_frames, open_seen}, "lips_apart_r", "jaw_drop_r"} (fractions of the blinks, open_seen a
/// fraction of open_frames; r null when undefined).
nlohmann::json behaviourToJson(const BehaviourMetrics& m);

} // namespace coart
