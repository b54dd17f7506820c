#pragma once
// AudioClip — a mono PCM track in memory, the form every voice step works on (core/lipsync): float samples in
// [-1, 1] at one rate, placed on the clip's clock. `start` is where sample 0 sits on the clock the video frames
// use (core/io/FrameSource: 0 = the first video frame), so a sound at clip time t is heard at frame time t.
#include <cstddef>
#include <string>
#include <vector>

namespace coart {

struct AudioClip {
    std::vector<float> samples; ///< mono, [-1, 1]
    int sampleRate = 16000;     ///< Hz
    double start = 0;           ///< s on the video's clock of samples[0]; > 0 when the audio starts late
    std::string source;         ///< the file it was decoded from (for messages and cue metadata)

    /// Seconds of sound.
    double duration() const { return sampleRate > 0 ? static_cast<double>(samples.size()) / sampleRate : 0.0; }
    /// The clip's end on the video's clock.
    double end() const { return start + duration(); }
};

} // namespace coart
