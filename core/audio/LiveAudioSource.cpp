#include "core/audio/LiveAudioSource.h"

#include "core/audio/AudioBackend.h"

namespace coart {

// GStreamer does the work, in the media plugin (core/media/GstLiveAudio.cpp).
struct LiveAudioSource::Pipeline {
    std::unique_ptr<media::LiveAudioStream> stream;
};

LiveAudioSource::LiveAudioSource(const std::string& spec, int sampleRate, std::chrono::milliseconds startTimeout)
    : p_(std::make_unique<Pipeline>()), spec_(spec), rate_(sampleRate)
{
    p_->stream = media::audioBackend().live(spec, sampleRate, startTimeout);
}

LiveAudioSource::~LiveAudioSource() = default;

bool LiveAudioSource::read(std::vector<float>& samples, std::chrono::milliseconds timeout)
{
    return p_->stream->read(samples, timeout);
}

} // namespace coart
