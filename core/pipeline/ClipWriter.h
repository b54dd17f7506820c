#pragma once
// ClipWriter — one training clip as its own lossless video (FFV1 .mkv), from part of a longer video, a folder of
// images or a live source being recorded. The training wizard stores each gesture's clip in the project as soon
// as it is marked or recorded (issue 15): a marked range of a long video becomes a clip of just those frames, so
// the project never holds the long video once per gesture and a clip reads back the same everywhere.
#include "core/io/FrameSource.h"
#include "core/io/VideoProbe.h"
#include "core/model/FrameRange.h"

#include <filesystem>
#include <functional>
#include <optional>

namespace coart {

/// Called with each frame written and its number in the clip; return false to stop (the clip then ends there).
using ClipFrameSink = std::function<bool(const cv::Mat& frame, int written)>;

/// Copies frames `range` (all when unset; for a live source: until `onFrame` says stop or the stream ends) of
/// `source` into `out` (.mkv, FFV1) at `fps` (the source's own when it states one). Recorded sources seek to the
/// range's first frame. Throws coart::Error naming the source or the file: a range past the end, no frame at all,
/// a file that cannot be written. Returns what the written clip is.
VideoInfo writeClip(FrameSource& source, const std::optional<FrameRange>& range, const std::filesystem::path& out,
                    double fps = 30, const ClipFrameSink& onFrame = {});

} // namespace coart
