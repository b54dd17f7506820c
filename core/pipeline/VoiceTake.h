#pragma once
// VoiceTake — the voice of a take being recorded in the live preview (issue 25): the sound LiveVoice hears and the
// cues it makes, from the take's first frame on, on the take's clock (0 = that frame, where the take's frame times
// are), for db::TakeRecorder::queueAudio and queueCues. LiveVoice keeps only its last minute of cues (a stream runs
// for hours); this keeps every cue of the take, merging the voice's newest ones into its own track as they come
// (newer cues replace older ones from where they start: the voice revises its last seconds).
#include "core/audio/AudioClip.h"
#include "core/lipsync/MouthCue.h"

#include <optional>

namespace coart {

class LiveVoice;

class VoiceTake {
public:
    /// Starts keeping the voice's sound (LiveVoice::keepAudio); `voice` must outlive this.
    explicit VoiceTake(LiveVoice& voice);
    /// Stops keeping it.
    ~VoiceTake();
    VoiceTake(const VoiceTake&) = delete;
    VoiceTake& operator=(const VoiceTake&) = delete;

    /// The take's first frame is at `voiceTime` on the voice's clock (LiveVoice::timeOf of its stamp).
    void begin(double voiceTime);
    bool begun() const { return from_.has_value(); }
    /// The sound heard since the last call that lies in the take, on the take's clock (nothing before begin(); then
    /// the sound before the first frame is dropped).
    AudioClip takeAudio();
    /// Merges the voice's newest cues into the take's.
    void update();
    /// The take's cues on its clock from 0 to `end` (s), contiguous (Ⓧ where the voice had none).
    MouthCueTrack cues(double end) const;

private:
    LiveVoice& voice_;
    std::optional<double> from_;
    MouthCueTrack cues_; // on the voice's clock
};

} // namespace coart
