#include "ui/commands/TakeCommands.h"

#include "ui/ProjectDocument.h"

namespace coart::ui {

RecordTakeCommand::RecordTakeCommand(ProjectDocument& document, long long take, const QString& text)
    : DocumentCommand(document, text), id_(take)
{
}

void RecordTakeCommand::apply()
{
    if (removed_) {
        db::restoreEntity(document_.project(), *removed_);
        removed_.reset();
    }
    document_.entityAdded(db::EntityKind::Take, id_);
}

void RecordTakeCommand::revert()
{
    removed_ = db::removeEntity(document_.project(), db::EntityKind::Take, id_);
    document_.entityRemoved(db::EntityKind::Take, id_);
}

} // namespace coart::ui
