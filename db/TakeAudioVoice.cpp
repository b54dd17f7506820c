#include "db/TakeAudioVoice.h"

#include "core/audio/AudioResampler.h"
#include "db/Sqlite.h"
#include "db/TakeAudio.h"

namespace coart::db {

std::optional<AudioClip> takeSoundOnVideoClock(Connection& c, long long id, const Take& take)
{
    const TakeAudioStore audio(c);
    if (!audio.info(id))
        return std::nullopt;
    AudioClip sound = audio.load(id);
    // The video's frame 0 is the take's first frame: a take recorded live may start its clock before it.
    if (!take.frames.empty())
        sound.start -= take.frames.front().time;
    return sound;
}

MouthCueTrack takeVoiceCues(Connection& c, long long id, const LipSyncOptions& options)
{
    const TakeAudioStore audio(c);
    if (MouthCueTrack stored = audio.cues(id); !stored.empty())
        return stored;
    if (!audio.info(id))
        return {};
    return lipSync(resampleAudio(audio.load(id), 16000), options).cues;
}

} // namespace coart::db
