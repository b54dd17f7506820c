#pragma once
// DocumentCommand — the base of every undoable change of the studio (ui/commands/). A command refers to rows by
// id (never by pointer), does its change in apply() and takes it back in revert(), each one call of a db/
// operation (one transaction), and tells the document what changed. apply() and revert() throw coart::Error on
// failure; ProjectDocument::push() runs the first apply() itself so that a failing command never reaches the
// stack. A later redo or undo that fails is reported and the command drops out of the stack (setObsolete).
#include <QUndoCommand>

namespace coart::db {
class Project;
}

namespace coart::ui {

class ProjectDocument;

/// Merge ids (QUndoCommand::id) of the commands that merge repeated small edits into one step.
enum class MergeId { MoveRegion = 1, EditMask, Feather, MoveMouthArea };

/// A new number for each drag (mouse press to release): commands of one drag merge, of two drags do not.
int nextGesture();

class DocumentCommand : public QUndoCommand {
public:
    DocumentCommand(ProjectDocument& document, const QString& text);

    virtual void apply() = 0;
    virtual void revert() = 0;

    void redo() final;
    void undo() final;
    /// The next redo() is the one QUndoStack::push() makes right after ProjectDocument::push() applied it.
    void skipNextRedo() { skipRedo_ = true; }

protected:
    /// The project to change (only commands, and the steps ProjectDocument names, can write it).
    db::Project& project() const;
    ProjectDocument& document_;

private:
    bool skipRedo_ = false;
};

} // namespace coart::ui
