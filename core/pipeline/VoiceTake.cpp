#include "core/pipeline/VoiceTake.h"

#include "core/pipeline/LiveVoice.h"

#include <algorithm>
#include <cmath>

namespace coart {

VoiceTake::VoiceTake(LiveVoice& voice) : voice_(voice) { voice_.keepAudio(true); }

VoiceTake::~VoiceTake() { voice_.keepAudio(false); }

void VoiceTake::begin(double voiceTime) { from_ = voiceTime; }

AudioClip VoiceTake::takeAudio()
{
    if (!from_)
        return {}; // kept until the first frame says where the take starts
    AudioClip a = voice_.takeAudio();
    if (a.samples.empty())
        return {};
    a.start -= *from_;
    if (a.start < 0) {
        // The sound before the take's first frame is not the take's.
        const auto drop = std::min(a.samples.size(), static_cast<std::size_t>(std::ceil(-a.start * a.sampleRate)));
        a.samples.erase(a.samples.begin(), a.samples.begin() + static_cast<std::ptrdiff_t>(drop));
        a.start += static_cast<double>(drop) / a.sampleRate;
    }
    return a;
}

void VoiceTake::update()
{
    const MouthCueTrack newer = voice_.cues();
    if (!newer.empty())
        spliceCues(cues_, newer, newer.front().start);
}

MouthCueTrack VoiceTake::cues(double end) const
{
    MouthCueTrack out;
    if (!from_)
        return out;
    for (MouthCue c : cues_) {
        c.start = std::max(0.0, c.start - *from_);
        c.end = std::min(end, c.end - *from_);
        if (c.end <= c.start)
            continue;
        if (out.empty() && c.start > 0)
            out.push_back({0.0, c.start, MouthShape::X});
        out.push_back(c);
    }
    if (out.empty() && end > 0)
        out.push_back({0.0, end, MouthShape::X});
    else if (!out.empty() && out.back().end < end)
        out.push_back({out.back().end, end, MouthShape::X});
    return out;
}

} // namespace coart
