#pragma once
// AudioMuxer — gives a silent video its sound: the video's packets are copied as they are (no re-encoding) and the
// audio clip is encoded as AAC (FFmpeg's native encoder) beside them, in an MP4, so a rendered take is a finished
// clip. OpenCV's VideoWriter writes no audio; this runs after it.
//
// The clip is placed on the video's clock: a clip that starts late (AudioClip::start > 0) begins with that much
// silence, and the track is cut or padded with silence to the video's length, so the audio stream is as long as the
// video and a sound at t is heard with the frame shown at t. AAC's encoder delay is recorded in the MP4's edit list
// by FFmpeg's muxer, so players start both streams together.
#include "core/audio/AudioClip.h"

#include <filesystem>

namespace coart {

/// Writes `out` (an .mp4) with the video stream of `video` and `audio` as an AAC track (mono, the clip's rate:
/// decode it at 48000 Hz for a render). Throws coart::Error naming the file when `video` cannot be read or has no
/// video stream, when the clip is empty, or when `out` cannot be written.
void muxAudioIntoVideo(const std::filesystem::path& video, const AudioClip& audio, const std::filesystem::path& out);

} // namespace coart
