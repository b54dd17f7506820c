#pragma once
// AudioDecoder — the audio track of any file FFmpeg's libavformat/libavcodec read (MP4/AAC, MKV/Opus, WMV/WMA,
// MP3, WAV, FLAC, OGG/Vorbis, …), downmixed and resampled by libswresample to mono float at one rate (16 kHz by
// default: what PocketSphinx's acoustic model and the phonetic recogniser expect).
//
// The clip's `start` comes from the container's timestamps: the first audio sample's presentation time minus the
// first video frame's (a file without video: minus the container's start), so audio that starts late — a camera
// that opens the microphone after the sensor, `ffmpeg -itsoffset` — lands on the right frame. Audio before the first
// frame (a negative offset) is cut, so the clip always starts at or after the video's 0.
#include "core/audio/AudioClip.h"

#include <filesystem>

namespace coart {

struct AudioDecodeOptions {
    int sampleRate = 16000; ///< Hz of the result (8000..192000)
    /// The source's own rate instead when it is lower than sampleRate (a take stores its sound as it came, up to
    /// 48 kHz, db/TakeAudio.h).
    bool sourceRateUpTo = false;
};

/// Decodes the best audio stream of `file`. Throws coart::Error naming the file when it is missing, is not a
/// media file FFmpeg recognises, has no audio stream, uses a codec this FFmpeg cannot decode, or is damaged
/// beyond the first packets (a truncated tail keeps what decoded before it).
AudioClip decodeAudio(const std::filesystem::path& file, const AudioDecodeOptions& options = {});

} // namespace coart
