#include "core/audio/AudioPlayer.h"

#include "core/Error.h"
#include "core/audio/AudioBackend.h"

namespace coart {

AudioPlayer::AudioPlayer(AudioClip clip) : clip_(std::move(clip))
{
    if (clip_.samples.empty() || clip_.sampleRate <= 0) {
        output_ = false;
        problem_ = "no sound to play";
    }
}

AudioPlayer::~AudioPlayer() = default;

void AudioPlayer::stop() { p_.reset(); }

bool AudioPlayer::play(double seconds)
{
    stop();
    if (clip_.samples.empty() || clip_.sampleRate <= 0)
        return false;
    from_ = seconds;
    std::string problem;
    try {
        p_ = media::audioBackend().play(clip_, seconds, problem); // GStreamer, in the media plugin
    } catch (const Error& e) {
        // Without the plugin there is no output either: the caller plays the pictures on their own clock.
        problem = std::string("no audio output (") + e.what() + ")";
    }
    output_ = p_ != nullptr;
    problem_ = output_ ? std::string() : problem;
    return output_;
}

double AudioPlayer::position() const
{
    if (!p_)
        return -1;
    const double played = p_->position();
    return played < 0 ? -1 : from_ + played;
}

} // namespace coart
