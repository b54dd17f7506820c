#pragma once
// The undoable changes of the project tree (ui/commands/DocumentCommand.h): adding a character (new, copy,
// import), renaming and deleting any entity the tree shows. A delete keeps the snapshot db::removeEntity took,
// so undo restores every row with its ids, and commands further down the stack that refer to them still work.
#include "core/render/Character.h"
#include "db/ProjectEntities.h"
#include "ui/commands/DocumentCommand.h"

#include <optional>
#include <string>

namespace coart::ui {

/// Stores a new character (its name must be free); undo deletes it, redo restores it with the same id.
class AddCharacterCommand : public DocumentCommand {
public:
    AddCharacterCommand(ProjectDocument& document, Character character, const QString& text);
    void apply() override;
    void revert() override;
    /// The character's id once applied (0 before).
    long long characterId() const { return id_; }

private:
    Character character_;
    long long id_ = 0;
    std::optional<db::EntitySnapshot> removed_;
};

class RenameEntityCommand : public DocumentCommand {
public:
    RenameEntityCommand(ProjectDocument& document, db::EntityKind kind, long long id, const std::string& name);
    void apply() override;
    void revert() override;

private:
    db::EntityKind kind_;
    long long id_;
    std::string before_, after_;
};

/// A step done outside a command that added entity `id` (an actor pack read and stored on a worker, a take
/// recorded frame by frame, the training wizard's actor): pushed once the step is done, it puts that step on the
/// stack. Its first apply checks the entity is there; undo deletes it (keeping db::removeEntity's snapshot) and
/// redo restores it with the same ids. Being on the stack is what matters: an older command can then never be
/// undone over the step, and undoing the step itself takes it back whole.
class AddedEntityCommand : public DocumentCommand {
public:
    AddedEntityCommand(ProjectDocument& document, db::EntityKind kind, long long id, const QString& text);
    void apply() override;
    void revert() override;

private:
    db::EntityKind kind_;
    long long id_;
    std::optional<db::EntitySnapshot> removed_;
};

class RemoveEntityCommand : public DocumentCommand {
public:
    RemoveEntityCommand(ProjectDocument& document, db::EntityKind kind, long long id);
    void apply() override;
    void revert() override;

private:
    db::EntityKind kind_;
    long long id_;
    std::optional<db::EntitySnapshot> snapshot_;
};

} // namespace coart::ui
