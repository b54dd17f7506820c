#pragma once
// SessionBuilder — a training session built from one's own footage without writing JSON (issue 15): what
// `coart session new|add|check` and the studio's training wizard call. A session is a folder with manifest.json
// (core/model/SessionManifest.h, docs/session-manifest.md) and the videos it names, relative to the folder; the
// facts training needs about each clip (frames, fps, size) are read from the video itself, never typed in.
//
//   createSession(dir, "ann", t)                               → dir/manifest.json with no clips yet
//   addSessionClip(dir, {"neutral", "me.mp4", {{0, 40}}}, t)  → the video linked (or copied) into dir
//   addSessionClip(dir, {"smile", "me.mp4", {{41, 120}}}, t)  → several gestures may come from one long video
//   checkSession(dir, t)                                       → every video re-read, the manifest rewritten
//
// Every change rewrites manifest.json atomically, so the session on disk is always one that reads back.
#include "core/model/FaceTemplate.h"
#include "core/model/SessionManifest.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace coart {

struct SessionClipRequest {
    /// "neutral", a template gesture ("smile"), or a co-articulation gesture made of template gestures joined by
    /// '+' ("smile+cheek-pinch": the union of their muscles, trained as one pseudo-muscle, paper §5.1.1).
    std::string gesture;
    std::filesystem::path video;
    std::optional<FrameRange> range;   ///< frames of the video to use (default: all)
    std::optional<FrameRange> bounded; ///< the bounded gesture (onset → peak) in frames of the video, within range
};

/// The muscle names a gesture actuates ("neutral": none). Throws coart::Error "unknown gesture …" listing the
/// template's gestures.
std::vector<std::string> sessionGestureMuscles(const FaceTemplate& t, const std::string& gesture);

/// Creates `dir` when missing and writes an empty session for `actor` with the template's muscles (`markers`: the
/// actor wears the four-marker head frame, so training aligns with the markers). Throws coart::Error naming the
/// folder when it already holds a manifest.json, or the actor name is empty.
SessionManifest createSession(const std::filesystem::path& dir, const std::string& actor, const FaceTemplate& t,
                              bool markers = false);

/// Adds one clip: the gesture is checked, the video probed (frames, fps, size), the ranges checked against it, the
/// video linked into `dir` (a hard link, else a copy; a video already inside `dir` or already linked is reused)
/// and the manifest rewritten. The clip is named after the gesture ("smile", then "smile-2" …). Throws
/// coart::Error with one line naming the video, gesture or range that is wrong; the session is then unchanged.
SessionClip addSessionClip(const std::filesystem::path& dir, const SessionClipRequest& request, const FaceTemplate& t);

struct SessionCheckReport {
    SessionManifest manifest;
    std::vector<std::string> notes; ///< one line per clip (gesture, frames used, video), then what was updated
};

/// Re-reads every clip's video and fills in its frames, fps and size, checks every range against them, that the
/// session has a neutral clip and a gesture, then rewrites the manifest atomically. Throws coart::Error with one
/// line naming the clip and what is wrong (a missing or unreadable video, a range past its end, no neutral clip);
/// the manifest is then unchanged.
SessionCheckReport checkSession(const std::filesystem::path& dir, const FaceTemplate& t);

} // namespace coart
