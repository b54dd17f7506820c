#pragma once
// SessionGenerator — a synthetic training session (paper §5, Fig. 3): a neutral clip and one clip per gesture
// of the default template, each going neutral → peak with an ease curve, optionally holding and releasing,
// under small pose, lighting and noise jitter; plus co-articulation gestures on request (e.g. "sad" = centre
// frontalis + corrugator). Writes one lossless video per clip and manifest.json (core/model/SessionManifest.h)
// with per-frame ground truth and the true bounded range of each gesture.
#include "core/model/SessionManifest.h"
#include "core/synth/FaceRenderer.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace coart {

struct SessionOptions {
    int identity = 0;
    std::uint64_t seed = 0;
    cv::Size size{360, 240};
    double fps = 30;
    bool markers = false;
    bool coarticulation = false;
    bool colour = true;
    double noise = 2.0; ///< sensor noise, grey levels
    /// An actor as a camera records one (issue 28): every clip starts and ends with a little time between gestures,
    /// and the actor blinks (now and then half-way) and glances in every clip that does not train the eyes, talks a
    /// little in some of the clips that do not train the mouth or chin, and breathes throughout; the neutral clip
    /// is longer (3 s) and not perfectly still; a last clip, "speech", has the actor read a sentence aloud. The
    /// truth records it all (levels, gaze, pose). Drawn from streams of their own: the gestures of a seed are the
    /// same as in the clean session.
    bool natural = false;
};

/// A gesture the session records: its name and the muscles it actuates.
struct SessionGesture {
    std::string name;
    std::vector<int> muscles;
};

/// The template's gestures (paper Fig. 3), then — with `coarticulation` — the extra co-articulation gestures.
std::vector<SessionGesture> sessionGestures(bool coarticulation);

/// One planned clip: its frames (levels, pose, light, noise seed) and the true bounded range.
struct PlannedClip {
    SessionGesture gesture; ///< name "neutral" with no muscles for the neutral clip
    std::vector<SynthFrame> frames;
    FrameRange bounded;     ///< meaningful for gestures only
};

/// The whole session without rendering (deterministic in identity and seed). Throws coart::Error for bad options.
std::vector<PlannedClip> planSession(const SessionOptions& options);

/// Renders and writes the session into `dir` (created if missing): `<clip>.mkv` per clip and `manifest.json`.
/// Throws coart::Error naming the file when something cannot be written.
SessionManifest generateSession(const SessionOptions& options, const std::filesystem::path& dir);

/// Checks size, fps and noise shared by the generators; throws coart::Error naming the bad parameter.
void validateSynthOutput(cv::Size size, double fps, double noise);

} // namespace coart
