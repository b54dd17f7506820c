#include "core/audio/AudioResampler.h"

#include "core/Error.h"
#include "core/audio/AudioBackend.h"

#include <string>

namespace coart {

AudioClip resampleAudio(const AudioClip& clip, int rate)
{
    if (rate < 8000 || rate > 192000)
        throw Error(clip.source + ": cannot resample to " + std::to_string(rate) + " Hz (8000..192000)");
    // A clip at that rate already needs no resampler (nor the media plugin that holds libswresample).
    if (clip.sampleRate == rate || clip.samples.empty())
        return AudioClip{clip.samples, rate, clip.start, clip.source};
    return media::audioBackend().resample(clip, rate);
}

} // namespace coart
