#pragma once
// SessionLoader — a session manifest on disk → training clips in canonical form: every clip's video decoded,
// aligned (landmarks or markers) and lighting-normalised exactly as analysis will do it later.
#include "core/face/FaceAligner.h"
#include "core/model/SessionManifest.h"
#include "core/train/ActorTrainer.h"

#include <optional>
#include <string>
#include <vector>

namespace coart {

struct SessionLoadOptions {
    std::string aligner = "landmarks";
    AlignerOptions alignment;      ///< lighting, canonical size (set from the template), model path …
    bool useManifestBounded = true; ///< a bounded range in the manifest overrides automatic detection
    bool keepCanonical = false;     ///< also keep the 8-bit canonical frames (TrainingClip::canonical)
    /// Register every frame onto the session's mean neutral face (core/face/NeutralReference.h); unset: for the
    /// landmarks aligner, not for the markers (refineByDefault()).
    std::optional<bool> refine;
};

/// Whether training with the aligner named refines onto the neutral face unless told otherwise: the landmarks yes
/// (synthetic actor, identity 3: active-muscle accuracy 0.35 → 0.97; the real clip's smile unchanged), the markers no
/// (their pose is already as precise).
bool refineByDefault(const std::string& aligner);

/// The normalisation a model trained on clips loaded with `options` records, so analysis repeats it exactly (the
/// neutral reference, when refining, comes from loadSession). A refined transform is not filtered by default:
/// measured, filtering only adds lag to it (synthetic actor 0.973 → 0.947 active; real clip's smile 0.87 → 0.65).
NormalisationSettings normalisationOf(const SessionLoadOptions& options);

/// Per clip: how many frames were read and how many had a face.
struct ClipLoadReport {
    std::string clip;
    int frames = 0;
    int found = 0;
};

/// Throws coart::Error naming the clip: a missing or unreadable video, a muscle the template does not know,
/// a clip where the face is never found. When refining, the neutral clip is aligned first, its mean canonical face
/// becomes the reference every clip is then registered onto, and `reference` receives it for the model's
/// NormalisationSettings (required then: without it the model could not repeat the registration).
std::vector<TrainingClip> loadSession(const SessionManifest& manifest, const FaceTemplate& t,
                                      const SessionLoadOptions& options, std::vector<ClipLoadReport>* report = nullptr,
                                      const TrainingProgress& progress = {}, cv::Mat* reference = nullptr);

} // namespace coart
