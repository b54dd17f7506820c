#pragma once
// AudioBackend — what core/audio needs of FFmpeg and GStreamer, behind an interface that the media plugin
// implements (core/io/MediaPlugin.h: those libraries are loaded on first use, not at start-up). AudioDecoder,
// AudioMuxer, LiveAudioSource, FlacCodec, AudioResampler and AudioPlayer forward to it; nothing else includes this
// header.
#include "core/audio/AudioClip.h"
#include "core/audio/AudioDecoder.h"

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace coart::media {

/// A live sound stream (LiveAudioSource's pipeline).
class LiveAudioStream {
public:
    virtual ~LiveAudioStream() = default;
    /// LiveAudioSource::read.
    virtual bool read(std::vector<float>& samples, std::chrono::milliseconds timeout) = 0;
};

/// A clip playing through the default audio output (AudioPlayer's pipeline): stopped and released when it goes.
class AudioPlayback {
public:
    virtual ~AudioPlayback() = default;
    /// Seconds of the sound heard so far, from the output's own clock; negative when it does not say yet.
    virtual double position() const = 0;
};

class AudioBackend {
public:
    virtual ~AudioBackend() = default;
    /// coart::decodeAudio.
    virtual AudioClip decode(const std::filesystem::path& file, const AudioDecodeOptions& options) const = 0;
    /// coart::muxAudioIntoVideo.
    virtual void mux(const std::filesystem::path& video, const AudioClip& audio,
                     const std::filesystem::path& out) const = 0;
    /// LiveAudioSource's constructor.
    virtual std::unique_ptr<LiveAudioStream> live(const std::string& spec, int sampleRate,
                                                  std::chrono::milliseconds startTimeout) const = 0;
    /// coart::encodeFlac.
    virtual std::vector<std::uint8_t> encodeFlac(const AudioClip& clip) const = 0;
    /// coart::decodeFlac.
    virtual AudioClip decodeFlac(const std::uint8_t* data, std::size_t size, const std::string& what) const = 0;
    /// coart::resampleAudio's work, for a non-empty clip and a rate in 8000..192000 other than the clip's.
    virtual AudioClip resample(const AudioClip& clip, int rate) const = 0;
    /// AudioPlayer::play's pipeline: `clip` from `seconds` on its clock (silence first before clip.start). Null,
    /// with `problem` saying why, when there is no audio output.
    virtual std::unique_ptr<AudioPlayback> play(const AudioClip& clip, double seconds, std::string& problem) const = 0;
};

/// The plugin's backend, loading the plugin on the first call. Throws coart::Error when it cannot be loaded.
const AudioBackend& audioBackend();

/// The name of the plugin's entry point: `extern "C" const coart::media::AudioBackend* coart_media_audio_backend()`.
inline constexpr const char* kAudioBackendSymbol = "coart_media_audio_backend";

} // namespace coart::media
