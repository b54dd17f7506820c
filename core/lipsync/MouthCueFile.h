#pragma once
// MouthCueFile — mouth cues in Rhubarb Lip Sync's own file formats, so every tool that reads Rhubarb's output
// (Moho, OpenToonz, After Effects scripts, Spine, Godot and Unity importers) reads ours:
// - JSON: {"metadata": {"soundFile": "...", "duration": 6.92}, "mouthCues": [{"start": 0.00, "end": 0.05,
//   "value": "X"}, ...]}
// - TSV: one "start<TAB>value" line per cue, then the end time with Ⓧ (Rhubarb's closing line).
// The format follows the extension (.json, .tsv). Times in seconds with two decimals, as Rhubarb writes them.
#include "core/lipsync/MouthCue.h"

#include <filesystem>
#include <string>

namespace coart {

struct MouthCueMetadata {
    std::string soundFile; ///< the audio the cues were made from, as given
    double duration = 0;   ///< s
};

/// "json" or "tsv" for `path`'s extension; throws coart::Error naming the file for any other.
std::string mouthCueFormat(const std::filesystem::path& path);
/// The file's text.
std::string mouthCuesJson(const MouthCueTrack& cues, const MouthCueMetadata& metadata);
std::string mouthCuesTsv(const MouthCueTrack& cues, double duration);
/// Writes `cues` to `path` (atomically) in the format of its extension. Throws coart::Error naming the file.
void writeMouthCueFile(const std::filesystem::path& path, const MouthCueTrack& cues, const MouthCueMetadata& metadata);
/// Reads a file written by Rhubarb or by writeMouthCueFile (JSON or TSV by extension). Throws coart::Error naming
/// the file and the line or cue that is wrong.
MouthCueTrack readMouthCueFile(const std::filesystem::path& path);

} // namespace coart
