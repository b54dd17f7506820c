#pragma once
// TakeRecorder — records a take while frames arrive (`coart analyze --take`, the studio's Record button): the take
// is created empty at once and every frame is appended as it comes, one transaction each, so a crash or a source
// that fails mid-stream keeps every frame recorded before it.
#include "db/Project.h"
#include "db/TakeStore.h"

#include <string>

namespace coart::db {

class TakeRecorder {
public:
    /// Creates the empty take `name` (refused, naming the project, when a take of that name exists or the name is
    /// empty). `model` and `character` are the ids it is tied to (0: none).
    TakeRecorder(Project& project, const std::string& name, int muscles, double fps, long long model = 0,
                 long long character = 0);

    /// Appends one analysed frame (TakeStore::append: its time must not go back).
    void append(const CurveFrame& frame);

    long long id() const { return id_; }
    const std::string& name() const { return name_; }
    long long frames() const { return frames_; }

private:
    Project& project_;
    std::string name_;
    long long id_ = 0;
    long long frames_ = 0;
};

} // namespace coart::db
