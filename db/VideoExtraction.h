#pragma once
// VideoExtraction — state samples from one of an actor's stored clips (paper §6, "video rewrite"), the function
// behind `coart character extract` and the studio's "extract from video ▸ Suggest": the clip's media is
// analysed with the actor's model (core/pipeline/ClipFrames.h), and every muscle the clip's gesture actuates gets
// its states from the frames suggestStates picks (core/render/VideoSamples.h), each sample keeping the clip's row
// id and frame as provenance. A new character is made on the actor's canonical face, its neutral the most
// neutral frame of the session's neutral clip. Nothing is written: the caller stores the result (one change).
#include "core/StepProgress.h"
#include "core/render/Character.h"
#include "core/render/VideoSamples.h"
#include "db/Project.h"

#include <string>
#include <vector>

namespace coart::db {

struct VideoExtractionRequest {
    std::string actor;
    std::string clip;                ///< a clip name in the actor's sessions (the latest session holding it)
    std::string character;           ///< the character to fill; "" → "ACTOR-video"; made when absent
    int states = 0;                  ///< states per muscle; 0 → the character's current count (3 for a new one)
    std::string model = "default";   ///< the actor's trained model that analyses the clip
};

struct ExtractedState {
    std::string region;
    int muscle = 0;
    StateSuggestion suggestion;
    int frame = 0; ///< the frame's index in the clip
};

struct VideoExtraction {
    Character character;               ///< validated
    bool created = false;              ///< a new character (else an existing one changed)
    Clip clip;                         ///< the clip the states came from
    std::vector<int> muscles;          ///< template muscles its gesture actuates
    std::vector<ExtractedState> states;
    long long neutralClip = 0;         ///< created: the clip the neutral face came from …
    int neutralFrame = -1;             ///< … and its frame
    int framesAnalysed = 0;            ///< frames of the clip where the face was found
};

/// The stored clip `clip` (a row id) analysed frame by frame with `model` (analyseClipFrames): what the studio's
/// clip frame picker scrubs. Throws coart::Error naming the project and clip; StepCancelled from `progress`.
std::vector<CanonicalFrame> analyseStoredClip(const Project& project, long long clip, const ActorModel& model,
                                              const StepProgress& progress = {});

/// Throws coart::Error naming the project, actor, clip or character: no such actor, model or clip, a clip that
/// records the neutral face (it actuates no muscle), a character whose regions lack the clip's muscles.
/// `progress` sees the frames analysed (the neutral clip's first when a character is made); StepCancelled when it
/// asks to stop.
VideoExtraction extractFromClip(const Project& project, const VideoExtractionRequest& request,
                                const StepProgress& progress = {});

} // namespace coart::db
