#pragma once
// OpeningCalibration — training's calibration of the actor's mouth opening (core/model/MouthCalibration.h): the
// landmarks' inner-lip opening (core/face/MouthOpening.h) of every training frame against what the session says
// the mouth does there. At rest: the neutral clip's frames (their median, and their robust spread as the noise).
// At full actuation of each muscle that opens the mouth (lips apart, jaw drop): the widest frame of the bounded
// gestures trained for it (paper §5: a bounded gesture ends at the first frame of maximum actuation, the frame
// whose level is 1), its openings median-filtered over 3 frames so one misplaced landmark does not set it; a
// muscle trained only from speech takes the speech clip's 95th percentile (speech is levelled against its widest
// frame then, core/train/SpeechSamples.h). Every other muscle of the lips' and the jaw's regions whose trained
// gesture opens the inner lips past the rest's noise band (a smile) is kept with the widest opening of its gesture:
// what it explains of a frame's opening when the appearance reads it.
#include "core/model/FaceTemplate.h"
#include "core/model/FrameRange.h"
#include "core/model/MouthCalibration.h"
#include "core/train/ActorTrainer.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <vector>

namespace coart {

/// The frames one entry was trained on: clip `clip` of the session, its frames `range`, actuating `muscles`.
struct TrainedFrames {
    std::size_t clip = 0;
    FrameRange range;
    std::vector<int> muscles;
};

struct OpeningCalibrationResult {
    MouthCalibration calibration; ///< empty when the clips carry no openings or the mouth never opens past rest
    nlohmann::json report; ///< {"rest", "noise", "muscles"/"explained": [{"muscle", "full", "clip"}], "not_calibrated"}
};

/// The lips at rest, from the neutral clip alone: its median opening and the robust spread of its openings
/// (1.4826 × their median absolute deviation, at least the landmarks' own noise on a still face).
struct OpeningRest {
    double rest = std::numeric_limits<double>::quiet_NaN(); ///< NaN: fewer than 3 neutral frames carry an opening
    double noise = 0;
    bool measured() const { return std::isfinite(rest); }
    /// The widest opening that is still the lips at rest (kRestBand noise spreads above the rest).
    double closed() const { return rest + kRestBand * noise; }
};
OpeningRest openingAtRest(const std::vector<TrainingClip>& clips);

/// Frame f's opening in clip c, NaN where it is not measured (no landmarks, a lost face, the markers aligner).
double clipOpening(const TrainingClip& c, std::size_t f);

/// Whether muscle m opens the mouth (a lips-apart, the jaw drop): the muscles the opening calibrates.
bool opensTheMouth(const FaceTemplate& t, int m);

/// `trained`: every entry training made (bounded gestures and speech alike); only those of lips-apart-* and
/// jaw-drop muscles count. A clip's `mouthOpening` (TrainingClip) gives the openings; without them (the markers
/// aligner) the result is empty, and its report says why.
OpeningCalibrationResult calibrateOpening(const FaceTemplate& t, const std::vector<TrainingClip>& clips,
                                          const std::vector<TrainedFrames>& trained);

} // namespace coart
