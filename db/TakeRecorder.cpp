#include "db/TakeRecorder.h"

#include "core/Error.h"

namespace coart::db {

TakeRecorder::TakeRecorder(Project& project, const std::string& name, int muscles, double fps, long long model,
                           long long character)
    : project_(project), name_(name)
{
    if (project.takes().find(name))
        throw Error(project.path().string() + ": a take \"" + name + "\" exists already (coart take remove it, or "
                    "choose another name)");
    id_ = project.takes().save({name, model, character, muscles, fps, {}});
}

void TakeRecorder::append(const CurveFrame& frame)
{
    project_.takes().append(id_, {takeFrame(frame)});
    ++frames_;
}

} // namespace coart::db
