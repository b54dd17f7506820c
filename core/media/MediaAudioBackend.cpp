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
    std::vector<std::uint8_t> encodeFlac(const AudioClip& clip) const override { return encodeFlacWithFfmpeg(clip); }
    AudioClip decodeFlac(const std::uint8_t* data, std::size_t size, const std::string& what) const override
    {
        return decodeFlacWithFfmpeg(data, size, what);
    }
    AudioClip resample(const AudioClip& clip, int rate) const override { return resampleWithFfmpeg(clip, rate); }
    std::unique_ptr<AudioPlayback> play(const AudioClip& clip, double seconds, std::string& problem) const override
    {
        return playWithGst(clip, seconds, problem);
    }
};

} // namespace

} // namespace coart::media

extern "C" __attribute__((visibility("default"))) const coart::media::AudioBackend* coart_media_audio_backend()
{
    static const coart::media::MediaAudioBackend backend;
    return &backend;
}
