#pragma once
// FfmpegAudio — the media plugin's audio work (core/audio/AudioBackend.h): FFmpeg's decoding and muxing, and
// GStreamer's live sound. Declared for core/media's own files only.
#include "core/audio/AudioBackend.h"

namespace coart::media {

/// coart::decodeAudio's work (core/audio/AudioDecoder.h): FfmpegAudioDecoder.cpp.
AudioClip decodeAudioWithFfmpeg(const std::filesystem::path& file, const AudioDecodeOptions& options);

/// coart::muxAudioIntoVideo's work (core/audio/AudioMuxer.h): FfmpegAudioMuxer.cpp.
void muxAudioWithFfmpeg(const std::filesystem::path& video, const AudioClip& audio, const std::filesystem::path& out);

/// LiveAudioSource's pipeline (core/audio/LiveAudioSource.h): GstLiveAudio.cpp.
std::unique_ptr<LiveAudioStream> openGstLiveAudio(const std::string& spec, int sampleRate,
                                                  std::chrono::milliseconds startTimeout);

} // namespace coart::media
