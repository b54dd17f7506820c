#pragma once
// GestureCheck — what the training wizard tells an actor right after a gesture was recorded or marked (issue 15):
// did the face stay found, and did the gesture move the regions its muscles act on more than the others? A clip
// that fails says so in one specific line ("the smile barely moved — record again?") before training, when
// recording again costs seconds. Also the bounded range (paper §5: first non-neutral frame → first frame of
// maximum actuation) detected on the clip, for the wizard's review timeline.
//
// Motion is measured per template region as in core/train/BoundedGesture.h: the difference of each frame from
// the clip's first frames, with the neutral clip's drift projected out, in units of the neutral clip's own
// spread of that energy (a z-score: 0 at rest, tens for a clear gesture).
#include "core/model/FaceTemplate.h"
#include "core/train/ActorTrainer.h"

#include <optional>
#include <string>
#include <vector>

namespace coart {

struct GestureCheckOptions {
    double minFoundFraction = 0.9; ///< the face must be found in at least this fraction of the frames
    double minMotion = 8.0;        ///< an expected region must move by at least this many neutral deviations
    /// A gesture is taken for the wrong one when a region it does not act on moved more than this many times as
    /// much as the expected region that moved most. Not 1: a gesture's neighbours move with it, and with dlib's
    /// landmarks the fit of a snarl's raised lip moves the whole alignment — measured on the synthetic actor
    /// (test_actor, identities 1, 3 and 5, markers and landmarks): correct gestures reach 1.8 (the snarl's
    /// mouth-left against its nose, landmarks; "moved the mouth-right more than the nose", issue 27), a blink
    /// recorded for the smile 14-19. A wrong gesture that moves the expected region hard too is beyond this check:
    /// a mouth opening recorded for the chin crinkle moves the chin as well, 1.3-2.3 times less than the mouth.
    double wrongRegionRatio = 2.5;
    BoundedGestureOptions bounded;
};

struct GestureCheckResult {
    int frames = 0, found = 0;
    std::vector<double> motion;         ///< per template region: the clip's peak motion (z-score, see above)
    std::vector<int> expectedRegions;   ///< the regions the gesture's muscles act on
    int mostMoved = -1;                 ///< the region that moved most
    std::optional<FrameRange> bounded;  ///< detected in the most-moved expected region, frames of the clip
    std::vector<double> energy;         ///< per clip frame: that region's energy, 0..1 of its range (for plots)
    bool faceLost = false, weak = false, wrongRegions = false;
    /// One line for the actor, empty when the clip is good.
    std::string warning;
    bool ok() const { return warning.empty(); }
};

/// `neutral` and `gesture` as loadSession gives them (canonical, lighting-normalised; the neutral clip with at
/// least 3 frames with a face). `gestureName` names the gesture in the warning, `muscles` are the template
/// muscles it actuates. Throws coart::Error for frames of the wrong size or type.
GestureCheckResult checkGesture(const FaceTemplate& t, const TrainingClip& neutral, const TrainingClip& gesture,
                                const std::string& gestureName, const GestureCheckOptions& options = {});

} // namespace coart

namespace coart {

/// The actuation curve of a training clip under a trained model: per frame, the mean level the model gives the
/// clip's muscles (0 where the face was not found) — the report's plot of each gesture.
std::vector<double> actuationCurve(const ActorModel& model, const TrainingClip& clip);

} // namespace coart
