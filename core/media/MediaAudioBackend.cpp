// The media plugin's audio backend (core/audio/AudioBackend.h): FFmpeg and GStreamer.
#include "core/media/FfmpegAudio.h"

namespace coart::media {

namespace {

class MediaAudioBackend final : public AudioBackend {
public:
    AudioClip decode(const std::filesystem::path& file, const AudioDecodeOptions& options) const override
    {
        return decodeAudioWithFfmpeg(file, options);
    }
    void mux(const std::filesystem::path& video, const AudioClip& audio, const std::filesystem::path& out) const override
    {
        muxAudioWithFfmpeg(video, audio, out);
    }
    std::unique_ptr<LiveAudioStream> live(const std::string& spec, int sampleRate,
                                          std::chrono::milliseconds startTimeout) const override
    {
        return openGstLiveAudio(spec, sampleRate, startTimeout);
    }
};

} // namespace

} // namespace coart::media

extern "C" __attribute__((visibility("default"))) const coart::media::AudioBackend* coart_media_audio_backend()
{
    static const coart::media::MediaAudioBackend backend;
    return &backend;
}
