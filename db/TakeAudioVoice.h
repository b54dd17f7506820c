#pragma once
// TakeAudioVoice — what a render or a playback of a take makes of its stored sound (db/TakeAudio.h): the sound on
// the rendered video's clock, and the mouth cues that let the voice drive the mouth. Shared by `coart take render`
// and the studio's take player, so both hear and show the same take.
#include "core/audio/AudioClip.h"
#include "core/lipsync/LipSync.h"
#include "core/lipsync/MouthCue.h"
#include "db/TakeStore.h"

#include <optional>

namespace coart::db {

class Connection;

/// The take's stored sound placed on the clock of a video of its frames, whose frame 0 is the take's first frame
/// (`take.frames.front().time`); nullopt when the take has no sound. Throws what TakeAudioStore::load throws.
std::optional<AudioClip> takeSoundOnVideoClock(Connection& c, long long id, const Take& take);

/// The take's mouth cues on its own clock: the stored ones; else, when it has sound, made from it as `coart
/// lipsync` does (resampled to 16 kHz, `options`); else none.
MouthCueTrack takeVoiceCues(Connection& c, long long id, const LipSyncOptions& options);

} // namespace coart::db
