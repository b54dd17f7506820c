#pragma once
// TakeAudio — a take's sound and its mouth cues (schema version 8, docs/project-format.md). The sound is stored as
// chunks, each a whole FLAC stream (core/audio/FlacCodec) with where its first sample sits on the take's clock, its
// rate and sample count and a CRC-32 of the bytes, so a recording appends a chunk with each batch of frames
// (db/TakeRecorder) and a take killed mid-recording keeps every chunk flushed before. The cues are Rhubarb's
// (core/lipsync/MouthCue), replaced as a whole.
#include "core/audio/AudioClip.h"
#include "core/lipsync/MouthCue.h"

#include <optional>
#include <string>

namespace coart::db {

class Connection;

/// What `coart take show/list --json` report of a take's sound.
struct TakeAudioInfo {
    int chunks = 0;
    int sampleRate = 0;
    long long samples = 0; ///< in all chunks
    double start = 0;      ///< take seconds of the first chunk's first sample
    double end = 0;        ///< take seconds just after the last sample
    long long bytes = 0;   ///< stored (compressed)
    std::string codec;     ///< "flac"
    double duration() const { return sampleRate > 0 ? static_cast<double>(samples) / sampleRate : 0.0; }
};

class TakeAudioStore {
public:
    explicit TakeAudioStore(Connection& c) : c_(c) {}

    /// Appends a chunk (`chunk.start`: take seconds of its first sample). Every chunk of a take has one rate; a
    /// chunk must not start before the previous one ends (by more than a sample). Throws coart::Error naming the
    /// take otherwise, or when the chunk is empty or its rate is outside 8000..48000 Hz.
    void append(long long take, const AudioClip& chunk);
    /// Replaces the take's sound by `clip` (stored as chunks of ten seconds), in one transaction.
    void replace(long long take, const AudioClip& clip);
    void removeAudio(long long take);
    /// The take's sound, or nullopt when it has none.
    std::optional<TakeAudioInfo> info(long long take) const;
    /// The whole sound as one clip on the take's clock (`start` of the first chunk; a gap between chunks is
    /// silence). Throws coart::Error naming the take and chunk when a chunk is damaged (its CRC, its FLAC, or its
    /// sample count differs from the row's) or when the take has no sound.
    AudioClip load(long long take) const;

    /// Replaces the take's cues (an empty track removes them). Throws coart::Error when a cue ends before it starts
    /// or the cues go back in time.
    void setCues(long long take, const MouthCueTrack& cues);
    MouthCueTrack cues(long long take) const;
    long long cueCount(long long take) const;

private:
    std::string who(long long take) const;
    Connection& c_;
};

} // namespace coart::db
