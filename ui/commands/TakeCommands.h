#pragma once
// Take commands — a take recorded in the live preview as one undoable step. Recording itself is not a command:
// its frames are appended to the file as they come (db/TakeRecorder), so a crash keeps them. When recording
// stops, RecordTakeCommand is pushed with the take already in the file: its first apply() only tells the views,
// undo removes the take (keeping a snapshot), redo restores it with the same id.
#include "db/ProjectEntities.h"
#include "ui/commands/DocumentCommand.h"

#include <optional>

namespace coart::ui {

class RecordTakeCommand : public DocumentCommand {
public:
    RecordTakeCommand(ProjectDocument& document, long long take, const QString& text);
    void apply() override;
    void revert() override;

private:
    long long id_;
    std::optional<db::EntitySnapshot> removed_;
};

} // namespace coart::ui
