#include "db/TakeRecorder.h"

#include "core/Error.h"
#include "db/Sqlite.h"

namespace coart::db {

TakeRecorder::TakeRecorder(Project& project, const std::string& name, int muscles, double fps, long long model,
                           long long character)
    : project_(project), take_{name, model, character, muscles, fps, {}}, name_(name)
{
    checkName(project, name);
}

void TakeRecorder::checkName(const Project& project, const std::string& name)
{
    if (name.empty())
        throw Error(project.path().string() + ": a take needs a name");
    if (project.takes().find(name))
        throw Error(project.path().string() + ": a take \"" + name + "\" exists already (coart take remove it, or "
                    "choose another name)");
}

void TakeRecorder::queue(const CurveFrame& frame) { queue_.push_back(takeFrame(frame)); }

bool TakeRecorder::flush(Wait wait)
{
    const Connection::Lock lock = wait == Wait::Yes ? project_.connection().lock() : project_.connection().tryLock();
    if (!lock.owns_lock())
        return false;
    write();
    return true;
}

void TakeRecorder::append(const CurveFrame& frame)
{
    queue(frame);
    flush(Wait::Yes);
}

void TakeRecorder::write()
{
    if (!id_)
        id_ = project_.takes().save(take_);
    if (queue_.empty())
        return;
    std::vector<TakeFrame> batch;
    batch.swap(queue_);
    try {
        project_.takes().append(id_, batch); // one transaction for the batch: the usual case
        frames_ += static_cast<long long>(batch.size());
        return;
    } catch (const Error&) {
        if (batch.size() == 1)
            throw;
    }
    // The batch did not fit (a full disk): frame by frame, so every frame that fits is kept; the first that does
    // not ends the take with its error.
    for (const TakeFrame& f : batch) {
        project_.takes().append(id_, {f});
        ++frames_;
    }
}

} // namespace coart::db
