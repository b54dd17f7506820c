#pragma once
// AudioBackend — what core/audio needs of FFmpeg and GStreamer, behind an interface that the media plugin
// implements (core/io/MediaPlugin.h: those libraries are loaded on first use, not at start-up). AudioDecoder,
// AudioMuxer and LiveAudioSource forward to it; nothing else includes this header.
#include "core/audio/AudioClip.h"
#include "core/audio/AudioDecoder.h"

#include <chrono>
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
};

/// The plugin's backend, loading the plugin on the first call. Throws coart::Error when it cannot be loaded.
const AudioBackend& audioBackend();

/// The name of the plugin's entry point: `extern "C" const coart::media::AudioBackend* coart_media_audio_backend()`.
inline constexpr const char* kAudioBackendSymbol = "coart_media_audio_backend";

} // namespace coart::media
