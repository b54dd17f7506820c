#pragma once
// SessionManifest — a training session on disk: one video per clip (a neutral clip and one per gesture) and the
// facts about each clip that training needs, as written by `coart synth session` and read by `coart train`.
// The JSON form is documented in docs/session-manifest.md. Clip files are relative to the manifest's folder.
//
// Ground truth (per-frame muscle levels, pose, canonical → image transform, and the true bounded range) is
// present for synthetic sessions and optional for recorded ones.
#include "core/model/FrameRange.h"
#include "core/model/HeadPose.h"

#include <opencv2/core.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace coart {


struct SessionClip {
    std::string name;                  ///< unique within the session, e.g. "smile"
    std::string gesture;               ///< a template gesture, a co-articulation gesture ("sad"), or "neutral"
    std::vector<std::string> muscles;  ///< muscle names the gesture actuates (empty for neutral)
    std::string file;                  ///< video, relative to the manifest's folder
    int frames = 0;
    double fps = 30;
    cv::Size size;                     ///< frame width x height
    std::optional<FrameRange> range;   ///< frames of the file to use (default: all)
    /// The true bounded gesture (paper §5): first non-neutral frame → first frame of maximum actuation.
    std::optional<FrameRange> bounded;
    // Ground truth, one entry per frame when present (empty otherwise).
    std::vector<std::vector<double>> levels; ///< per frame, one level in [0,1] per manifest muscle
    std::vector<HeadPose> pose;
    std::vector<cv::Matx23d> transform;      ///< canonical-pixel → image-pixel affine (frame canonicalSize)
    std::vector<cv::Point2d> gaze;           ///< where the eyes look: the irises' offset, canonical pixels
};

struct SessionManifest {
    std::string actor;                 ///< who was recorded, e.g. "synth-identity-3"
    std::string source = "recorded";   ///< "synth" or "recorded"
    int identity = -1;                 ///< synthetic identity (-1 when recorded)
    unsigned long long seed = 0;       ///< synthetic jitter/expression seed
    std::string templateName = "default";
    bool markers = false;              ///< the actor wears the four-marker head frame
    bool natural = false;              ///< synthetic: the actor blinks, glances, breathes and talks in every clip
    cv::Size canonicalSize{160, 200};  ///< the frame the transforms refer to
    std::vector<std::string> muscles;  ///< order of the per-frame levels
    std::vector<SessionClip> clips;
    std::filesystem::path directory;   ///< folder of the manifest file (set by loadSessionManifest, not stored)

    int clipIndex(const std::string& name) const; ///< -1 when absent
    /// The clip's video: `directory / clip.file`.
    std::filesystem::path clipPath(const SessionClip& clip) const { return directory / clip.file; }
};

/// Throws coart::Error naming `source`, the clip and the problem (see docs/session-manifest.md for the rules).
SessionManifest readSessionManifest(const std::string& text, const std::string& source = "<string>");
/// Reads and validates `path`; sets `directory` to its folder.
SessionManifest loadSessionManifest(const std::filesystem::path& path);

std::string writeSessionManifest(const SessionManifest& manifest);
/// Validates, then writes atomically (a temporary file renamed over `path`). Throws coart::Error naming the file.
void saveSessionManifest(const SessionManifest& manifest, const std::filesystem::path& path);

/// The checks readSessionManifest applies, for manifests built in memory.
void validateSessionManifest(const SessionManifest& manifest, const std::string& source);

} // namespace coart
