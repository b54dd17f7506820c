#pragma once
// TakeRecorder — records a take while frames arrive (`coart analyze --take`, the studio's Record button). Frames
// are queued as they come and written by flush(), one transaction per batch, so a crash or a source that fails
// mid-stream keeps every frame flushed before it. The take's row is created by the first flush.
//
// flush(Wait::No) never waits for the connection: when another thread holds it (the studio's worker importing or
// training over the same connection, db/Sqlite.h), the frames stay queued and a later flush writes them. The
// studio's live preview records on the GUI thread this way, so a long step on the worker never freezes the window
// and never loses a frame (issue 24).
//
// A take may record its sound and mouth cues too (issue 25, db/TakeAudio.h): queueAudio() and queueCues() queue them
// beside the frames, and each flush writes frames, sound and cues in one transaction, so what a crash keeps is one
// consistent take: the frames and the sound up to the last flush.
#include "core/audio/AudioClip.h"
#include "core/lipsync/MouthCue.h"
#include "db/Project.h"
#include "db/TakeStore.h"

#include <optional>
#include <string>
#include <vector>

namespace coart::db {

class TakeRecorder {
public:
    /// Refused (coart::Error naming the project) when a take `name` exists or the name is empty; writes nothing yet.
    /// `model` and `character` are the ids the take is tied to (0: none).
    TakeRecorder(Project& project, const std::string& name, int muscles, double fps, long long model = 0,
                 long long character = 0);

    /// Throws what the constructor throws for `name`, without making a recorder (the studio asks before it
    /// restarts a video to record it).
    static void checkName(const Project& project, const std::string& name);

    /// Queues one analysed frame; nothing touches the file until flush().
    void queue(const CurveFrame& frame);
    /// Queues a chunk of the take's sound (`chunk.start`: seconds on the take's clock, where frame times are);
    /// written with the next flush of frames, in the same transaction (db/TakeAudioStore::append: every chunk at
    /// one rate of 8000..48000 Hz, none starting before the previous one ends). An empty chunk is ignored.
    void queueAudio(const coart::AudioClip& chunk);
    /// Replaces the take's mouth cues (written by the next flush, in the same transaction).
    void queueCues(const std::vector<coart::MouthCue>& cues);
    enum class Wait { No, Yes };
    /// Creates the take if it does not exist yet and writes the queued frames. Wait::No: false, with everything
    /// still queued, when another thread holds the connection. Wait::Yes waits for it as any write does. Throws
    /// coart::Error when a write fails (a full disk): every frame that fitted is committed, the rest are dropped.
    bool flush(Wait wait);
    /// queue() then flush(Wait::Yes): the frame is in the file when this returns.
    void append(const CurveFrame& frame);

    /// 0 until the first flush created the take.
    long long id() const { return id_; }
    const std::string& name() const { return name_; }
    /// Frames committed to the file.
    long long frames() const { return frames_; }
    /// Frames queued, not yet written.
    std::size_t pending() const { return queue_.size(); }
    /// Audio samples committed to the file.
    long long audioSamples() const { return audioSamples_; }

private:
    void write();

    Project& project_;
    Take take_; // the take's row, without frames, until the first flush stores it
    std::string name_;
    long long id_ = 0;
    long long frames_ = 0;
    std::vector<TakeFrame> queue_;
    std::vector<AudioClip> audioQueue_;
    std::optional<MouthCueTrack> cuesQueue_;
    long long audioSamples_ = 0;
};

} // namespace coart::db
