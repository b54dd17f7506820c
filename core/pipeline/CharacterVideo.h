#pragma once
// Character video — a character driven by muscle curves (paper §6), written as an MP4 or a folder of PNG frames,
// optionally with the input frames beside it. The curves come from a CSV (`coart render --curves`) or from a
// trained actor analysing a video or image folder first (`coart render --actor`, the studio's File ▸ Export ▸
// Character Video); both end in the same rendering.
//
// The output is checked before any frame is analysed, and it appears only when every frame has been written: the
// frames go to a hidden staging file or folder beside the output and are moved into place at the end. A cancel
// (StepCancelled from the progress callback) or any failure leaves the output as it was before — a file or folder
// that did not exist does not exist afterwards, and an existing one is not touched.
#include "core/StepProgress.h"
#include "core/audio/AudioClip.h"
#include "core/analyze/StreamAnalyzer.h"
#include "core/render/Character.h"
#include "core/render/CurvesCsv.h"
#include "core/render/RenderCurves.h"

#include <opencv2/core.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace coart {

struct CharacterVideoOptions {
    RenderOptions render;   ///< an empty size: the character's canvas rounded down to even (H.264 wants even)
    bool sideBySide = false; ///< the input frame, scaled to the character's height, left of the character
    StreamOptions analysis;  ///< for analyzeAndRenderCharacterVideo
    /// Sound for the MP4 (any file core/audio decodes, a video's own track included), muxed as AAC on the frames'
    /// clock (core/audio/AudioMuxer.h); empty: a silent video. Refused with PNG frames.
    std::filesystem::path audio;
    /// The sound itself, when it is not a file (a take's stored sound, db/TakeAudioVoice.h), on the frames' clock;
    /// used when `audio` is empty. Refused with PNG frames too.
    std::optional<AudioClip> sound;
};

struct CharacterVideoResult {
    int frames = 0;
    std::string codec; ///< "avc1" or "mp4v" for an MP4, "PNG" for a folder of frames
    bool video = true; ///< false: PNG frames
    bool audio = false; ///< the MP4 carries options.audio or options.sound
    cv::Size size;     ///< the character's part of each frame (side by side adds the input's width)
};

/// Renders one frame per row of `curves` to `out`: a path ending in .mp4 in an existing, writable folder (H.264), or
/// a folder, existing or not, for frame_00000.png, … (any other extension is refused rather than taken for a
/// folder name). With `options.sideBySide`, `inputs` must hold one input frame (8-bit grey or BGR) per row.
/// `progress` sees the frames rendered out of the row count. Throws coart::Error naming the output file or the character.
CharacterVideoResult renderCharacterVideo(const Character& character, const MuscleCurves& curves,
                                          const std::filesystem::path& out, const CharacterVideoOptions& options,
                                          const StepProgress& progress = {},
                                          const std::vector<cv::Mat>* inputs = nullptr);

/// Analyses `input` (see openFrameSource) with `model`, then renders the curves as renderCharacterVideo does. The
/// frame rate is the input's. `progress` counts the analysed frames, then the rendered ones, out of twice the
/// input's frame count (0 while the container does not say).
CharacterVideoResult analyzeAndRenderCharacterVideo(const Character& character, const ActorModel& model,
                                                    const std::string& input, const std::filesystem::path& out,
                                                    const CharacterVideoOptions& options,
                                                    const StepProgress& progress = {});

} // namespace coart
