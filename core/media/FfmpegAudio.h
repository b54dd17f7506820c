#pragma once
// FfmpegAudio — the media plugin's audio work (core/audio/AudioBackend.h): FFmpeg's decoding, muxing, FLAC and
// resampling, and GStreamer's live sound and playing. Declared for core/media's own files only.
#include "core/audio/AudioBackend.h"

namespace coart::media {

/// coart::decodeAudio's work (core/audio/AudioDecoder.h): FfmpegAudioDecoder.cpp.
AudioClip decodeAudioWithFfmpeg(const std::filesystem::path& file, const AudioDecodeOptions& options);

/// coart::muxAudioIntoVideo's work (core/audio/AudioMuxer.h): FfmpegAudioMuxer.cpp.
void muxAudioWithFfmpeg(const std::filesystem::path& video, const AudioClip& audio, const std::filesystem::path& out);

/// LiveAudioSource's pipeline (core/audio/LiveAudioSource.h): GstLiveAudio.cpp.
std::unique_ptr<LiveAudioStream> openGstLiveAudio(const std::string& spec, int sampleRate,
                                                  std::chrono::milliseconds startTimeout);

/// coart::encodeFlac's and coart::decodeFlac's work (core/audio/FlacCodec.h): FfmpegFlacCodec.cpp.
std::vector<std::uint8_t> encodeFlacWithFfmpeg(const AudioClip& clip);
AudioClip decodeFlacWithFfmpeg(const std::uint8_t* data, std::size_t size, const std::string& what);

/// coart::resampleAudio's work (core/audio/AudioResampler.h): FfmpegAudioResampler.cpp.
AudioClip resampleWithFfmpeg(const AudioClip& clip, int rate);

/// AudioPlayer's pipeline (core/audio/AudioPlayer.h): GstAudioPlayer.cpp.
std::unique_ptr<AudioPlayback> playWithGst(const AudioClip& clip, double seconds, std::string& problem);

} // namespace coart::media
