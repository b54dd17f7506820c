#pragma once
// AudioPlayer — plays a clip through the default audio output (GStreamer: appsrc → audioconvert → audioresample →
// autoaudiosink, in the media plugin: core/audio/AudioBackend.h), for the studio's take player. A machine without an audio device gets no error and no hang:
// autoaudiosink then falls back to a fake sink (or fails to start), and the player says so (hasOutput() false,
// problem()) — the caller keeps playing its pictures on its own clock and tells the user once.
#include "core/audio/AudioClip.h"

#include <memory>
#include <string>

namespace coart {

namespace media {
class AudioPlayback; // core/audio/AudioBackend.h
}

class AudioPlayer {
public:
    /// Prepares `clip` for playing; nothing is heard until play().
    explicit AudioPlayer(AudioClip clip);
    ~AudioPlayer();
    AudioPlayer(const AudioPlayer&) = delete;
    AudioPlayer& operator=(const AudioPlayer&) = delete;

    /// Plays from `seconds` on the clip's clock (before clip.start: silence first, so the sound keeps its place);
    /// stops what was playing. Returns hasOutput().
    bool play(double seconds);
    void stop();
    /// False when there is no audio output (no sound card, no sound server): the sound is not heard.
    bool hasOutput() const { return output_; }
    /// Why there is no output ("" when there is).
    const std::string& problem() const { return problem_; }
    /// Seconds on the clip's clock being heard now, from the output's own clock; negative when not playing or the
    /// output does not say yet.
    double position() const;

private:
    std::unique_ptr<media::AudioPlayback> p_; // GStreamer's pipeline, in the media plugin
    AudioClip clip_;
    double from_ = 0;
    bool output_ = true;
    std::string problem_;
};

} // namespace coart
