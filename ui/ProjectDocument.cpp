#include "ui/ProjectDocument.h"

#include "ui/commands/DocumentCommand.h"

#include "db/Sqlite.h"

#include <QTimer>
#include <QUndoStack>

namespace coart::ui {

namespace {
// How often the document looks at the file (a /proc/locks read and a pragma: microseconds).
constexpr int kWatchMs = 1000;
} // namespace

ProjectDocument::ProjectDocument(std::unique_ptr<db::Project> project, bool readOnly, QObject* parent)
    : QObject(parent), project_(std::move(project)), readOnly_(readOnly), undoStack_(new QUndoStack(this)),
      template_(project_->faceTemplate()), watch_(new QTimer(this)), dataVersion_(project_->dataVersion())
{
    watch_->setInterval(kWatchMs);
    connect(watch_, &QTimer::timeout, this, [this] { checkFile(); });
    watch_->start();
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

ProjectDocument::FileCheck ProjectDocument::checkFile()
{
    // Called from a timer: nothing may escape. An Error here is a connection that could not be opened again.
    try {
        return checkFileNow();
    } catch (const std::exception& e) {
        if (!lostSaid_) {
            lostSaid_ = true;
            const QString text = QString::fromStdString(e.what());
            emit failed(tr("Project file lost"), text);
            emit changedOutside(text);
        }
        return FileCheck::Lost;
    }
}

ProjectDocument::FileCheck ProjectDocument::checkFileNow()
{
    // Never wait for a worker's step on the GUI thread: the worker may itself be waiting for the GUI (progress).
    const db::Connection::Lock lock = project_->connection().tryLock();
    if (!lock.owns_lock())
        return FileCheck::Busy;
    if (!project_->pathStillNamesTheFile()) {
        if (!goneSaid_) {
            goneSaid_ = true;
            const QString text = tr("%1 was moved or deleted while open. Your work is safe in the file the studio "
                                    "has open: use File ▸ Save a Copy… to write it out before closing the project.")
                                     .arg(path());
            emit failed(tr("Project file moved or deleted"), text);
            emit changedOutside(text);
        }
        return FileCheck::Gone;
    }
    goneSaid_ = false;
    // Made read-only while open: SQLite would go on writing through the descriptor it opened before (permissions
    // are checked when a file is opened), so the studio itself stops, and says so once each way. (A file that is
    // gone is said above, not as read-only.)
    if (const bool writable = readOnly_ || project_->fileIsWritable(); writable != fileWritable_) {
        fileWritable_ = writable;
        const QString text =
            writable ? tr("%1 is writable again: the studio saves your changes into it as before").arg(path())
                     : tr("%1 was made read-only while open: the studio makes no more changes to it, and everything "
                          "done before is in the file. Make it writable again to go on, or use File ▸ Save a Copy… "
                          "to go on in a copy.")
                           .arg(path());
        if (!writable)
            emit failed(tr("Project made read-only"), text);
        emit changedOutside(text);
        emit writableChanged(writable);
    }
    // Another program's commits show in data_version, read on this connection even while its locks are gone.
    const long long version = project_->dataVersion();
    const bool changed = version != dataVersion_;
    bool restored = false;
    if (const auto holders = project_->lockHolders(); holders && !holders->self) {
        if (!project_->reacquireLocks())
            return FileCheck::Busy;
        restored = true;
        emit changedOutside(tr("%1: the studio had lost its locks on the file (something read it behind SQLite's "
                               "back) and has taken them again")
                                .arg(path()));
    }
    dataVersion_ = restored ? project_->dataVersion() : version; // a new connection counts anew
    if (!changed)
        return restored ? FileCheck::LocksRestored : FileCheck::Unchanged;
    undoStack_->clear();
    template_ = project_->faceTemplate();
    contentsChanged();
    emit changedOutside(tr("%1 was changed by another program: the views were reloaded and the undo history cleared "
                           "(undoing an older step would have written over that change)")
                            .arg(path()));
    return FileCheck::ChangedElsewhere;
}

bool ProjectDocument::push(DocumentCommand* command)
{
    std::unique_ptr<DocumentCommand> owned(command);
    // The command was made from what the views show: if the file changed under them, it is not done.
    if (checkFile() == FileCheck::ChangedElsewhere) {
        lastError_ = tr("%1 changed outside the studio just before \"%2\": the views now show the file as it is; "
                        "do it again")
                         .arg(path(), command->text());
        emit failed(tr("Project changed"), lastError_);
        return false;
    }
    if (readOnly_ || !fileWritable_) {
        lastError_ = (readOnly_ ? tr("%1 is open read-only: \"%2\" was not done")
                                : tr("%1 was made read-only while open: \"%2\" was not done"))
                         .arg(path(), command->text());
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
    if (replaying_)
        emit revisited(db::EntityKind::Character, id, region);
}

void ProjectDocument::takeCuesStored(long long id)
{
    emit takeCuesChanged(id);
    if (replaying_)
        emit revisited(db::EntityKind::Take, id, {});
}

void ProjectDocument::entityAdded(db::EntityKind kind, long long id)
{
    emit added(kind, id);
    if (replaying_)
        emit revisited(kind, id, QString());
}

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
    if (replaying_)
        emit revisited(kind, id, QString());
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
