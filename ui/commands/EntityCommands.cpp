#include "ui/commands/EntityCommands.h"

#include "core/Error.h"
#include "ui/ProjectDocument.h"

namespace coart::ui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

} // namespace

AddCharacterCommand::AddCharacterCommand(ProjectDocument& document, Character character, const QString& text)
    : DocumentCommand(document, text), character_(std::move(character))
{
}

void AddCharacterCommand::apply()
{
    db::Project& p = project();
    if (removed_) {
        db::restoreEntity(p, *removed_);
        removed_.reset();
    } else {
        if (p.characters().find(character_.name))
            throw Error(p.path().string() + ": a character \"" + character_.name + "\" exists already");
        id_ = p.characters().save(character_);
    }
    document_.entityAdded(db::EntityKind::Character, id_);
}

void AddCharacterCommand::revert()
{
    removed_ = db::removeEntity(project(), db::EntityKind::Character, id_);
    document_.entityRemoved(db::EntityKind::Character, id_);
}

RenameEntityCommand::RenameEntityCommand(ProjectDocument& document, db::EntityKind kind, long long id,
                                         const std::string& name)
    : DocumentCommand(document, QObject::tr("Rename %1 %2 to %3")
                                    .arg(db::entityKindName(kind), q(db::entityName(document.project(), kind, id)), q(name))),
      kind_(kind), id_(id), before_(db::entityName(document.project(), kind, id)), after_(name)
{
}

void RenameEntityCommand::apply()
{
    db::renameEntity(project(), kind_, id_, after_);
    document_.entityRenamed(kind_, id_);
}

void RenameEntityCommand::revert()
{
    db::renameEntity(project(), kind_, id_, before_);
    document_.entityRenamed(kind_, id_);
}

AddedEntityCommand::AddedEntityCommand(ProjectDocument& document, db::EntityKind kind, long long id,
                                       const QString& text)
    : DocumentCommand(document, text), kind_(kind), id_(id)
{
}

void AddedEntityCommand::apply()
{
    if (removed_) {
        db::restoreEntity(project(), *removed_);
        removed_.reset();
    } else {
        db::entityName(project(), kind_, id_); // throws, naming the project, when the step left nothing
    }
    document_.entityAdded(kind_, id_);
}

void AddedEntityCommand::revert()
{
    removed_ = db::removeEntity(project(), kind_, id_);
    document_.entityRemoved(kind_, id_);
}

RemoveEntityCommand::RemoveEntityCommand(ProjectDocument& document, db::EntityKind kind, long long id)
    : DocumentCommand(document,
                      QObject::tr("Delete %1 %2").arg(db::entityKindName(kind), q(db::entityName(document.project(), kind, id)))),
      kind_(kind), id_(id)
{
}

void RemoveEntityCommand::apply()
{
    snapshot_ = db::removeEntity(project(), kind_, id_);
    document_.entityRemoved(kind_, id_);
}

void RemoveEntityCommand::revert()
{
    if (snapshot_)
        db::restoreEntity(project(), *snapshot_);
    snapshot_.reset();
    document_.entityAdded(kind_, id_);
}

} // namespace coart::ui
