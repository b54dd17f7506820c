#include "ui/ProjectDocument.h"

#include "ui/commands/DocumentCommand.h"

#include <QUndoStack>

namespace coart::ui {

ProjectDocument::ProjectDocument(std::unique_ptr<db::Project> project, bool readOnly, QObject* parent)
    : QObject(parent), project_(std::move(project)), readOnly_(readOnly), undoStack_(new QUndoStack(this)),
      template_(project_->faceTemplate())
{
}

ProjectDocument::~ProjectDocument()
{
    // The commands refer to this document: they go before it does.
    undoStack_->clear();
}

QString ProjectDocument::path() const { return QString::fromStdString(project_->path().string()); }

const Character& ProjectDocument::character(long long id)
{
    auto it = characters_.find(id);
    if (it == characters_.end())
        it = characters_.emplace(id, project_->characters().load(id)).first;
    return it->second;
}

bool ProjectDocument::push(DocumentCommand* command)
{
    std::unique_ptr<DocumentCommand> owned(command);
    if (readOnly_) {
        lastError_ = tr("%1 is open read-only: \"%2\" was not done").arg(path(), command->text());
        emit failed(tr("Read-only project"), lastError_);
        return false;
    }
    try {
        command->apply();
    } catch (const std::exception& e) {
        lastError_ = QString::fromStdString(e.what());
        emit failed(tr("Cannot %1").arg(command->text().toLower()), lastError_);
        return false;
    }
    lastError_.clear();
    command->skipNextRedo();
    undoStack_->push(owned.release());
    return true;
}

void ProjectDocument::characterStored(long long id, const Character& character, const QString& region)
{
    characters_[id] = character;
    emit characterChanged(id, region);
}

void ProjectDocument::entityAdded(db::EntityKind kind, long long id) { emit added(kind, id); }

void ProjectDocument::entityRemoved(db::EntityKind kind, long long id)
{
    if (kind == db::EntityKind::Character)
        characters_.erase(id);
    emit removed(kind, id);
}

void ProjectDocument::entityRenamed(db::EntityKind kind, long long id)
{
    if (kind == db::EntityKind::Character)
        characters_.erase(id);
    emit renamed(kind, id);
    if (kind == db::EntityKind::Character)
        emit characterChanged(id, QString());
}

void ProjectDocument::contentsChanged()
{
    characters_.clear();
    emit reset();
}

void ProjectDocument::reportFailure(const QString& title, const QString& text)
{
    lastError_ = text;
    emit failed(title, text);
}

} // namespace coart::ui
