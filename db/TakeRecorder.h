#pragma once
// TakeRecorder — records a take while frames arrive (`coart analyze --take`, the studio's Record button). Frames
// are queued as they come and written by flush(), one transaction per batch, so a crash or a source that fails
// mid-stream keeps every frame flushed before it. The take's row is created by the first flush.
//
// flush(Wait::No) never waits for the connection: when another thread holds it (the studio's worker importing or
// training over the same connection, db/Sqlite.h), the frames stay queued and a later flush writes them. The
// studio's live preview records on the GUI thread this way, so a long step on the worker never freezes the window
// and never loses a frame (issue 24).
#include "db/Project.h"
#include "db/TakeStore.h"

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

private:
    void write();

    Project& project_;
    Take take_; // the take's row, without frames, until the first flush stores it
    std::string name_;
    long long id_ = 0;
    long long frames_ = 0;
    std::vector<TakeFrame> queue_;
};

} // namespace coart::db
