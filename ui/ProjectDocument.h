#pragma once
// ProjectDocument — the open project as the studio's views see it (Tiled's Document): it owns the db::Project,
// the undo stack and the read-only flag, and tells every view what changed through typed signals. Views never
// write the project: they build a command (ui/commands/) and push() it; the command changes the file through
// the db/ operations (one transaction per redo or undo) and reports the change back here, which updates the
// character cache and emits the signal every view listens to.
//
// A command whose first redo fails (an invalid character, a taken name, a full disk) is not pushed: the stack
// and the file stay as they were, and failed() carries the message for a dialog.
//
// The file beside other programs: once a second, and before every push, the document checks that SQLite still
// holds its locks on the file (a read of the file by anything else in the process cancels them: db/FileLocks.h)
// and takes them back when lost (without a checkpoint or any other write), and asks SQLite whether another program
// committed to the file (PRAGMA data_version, read on the connection before it is reopened). A change made elsewhere reloads every view and clears the undo stack — its commands hold
// snapshots taken before that change, and undoing one would write over it — and the push that noticed it is
// refused (the user does it again on what the views now show).
#include "core/model/FaceTemplate.h"
#include "core/render/Character.h"
#include "db/Project.h"
#include "db/ProjectEntities.h"

#include <QObject>
#include <QString>

#include <map>
#include <memory>

class QTimer;
class QUndoStack;

namespace coart::ui {

class DocumentCommand;
class FileMenu;
class LivePreview;
class WizardSession;

class ProjectDocument : public QObject {
    Q_OBJECT
public:
    ProjectDocument(std::unique_ptr<db::Project> project, bool readOnly, QObject* parent = nullptr);
    ~ProjectDocument() override;

    /// The project, to read: its stores are const through it (db/Project.h), so a view or dialog cannot write
    /// the file — every change is a command pushed here (or one of the steps below).
    const db::Project& project() const { return *project_; }
    QString path() const;
    bool isReadOnly() const { return readOnly_; }
    /// False while the file, opened for writing, has been made read-only by its permissions (checkFile() looks):
    /// every push is then refused, and the window stops offering undo and redo, until it is writable again.
    bool isFileWritable() const { return fileWritable_; }
    QUndoStack* undoStack() const { return undoStack_; }
    /// The project's template, read once (it changes only through setFaceTemplate in a later issue).
    const FaceTemplate& faceTemplate() const { return template_; }

    /// The stored character `id`, from a cache this document keeps equal to the file (throws coart::Error).
    const Character& character(long long id);

    /// Applies the command and puts it on the undo stack. A command that fails (or any command on a read-only
    /// project) is deleted, failed() is emitted with the reason, and false is returned; nothing changed.
    bool push(DocumentCommand* command);
    /// The message of the last failed push().
    const QString& lastError() const { return lastError_; }

    /// What checkFile() found.
    /// Gone: the file was deleted or moved while open (said once; the work stays in the open file, and File ▸
    /// Save a Copy… writes it out).
    /// Lost: the connection could not be opened again after its locks were lost (said once; every later step
    /// fails with that message; what was written before is in the file).
    enum class FileCheck { Unchanged, LocksRestored, ChangedElsewhere, Busy, Gone, Lost };
    /// Checks the file's locks and whether another program changed it (see the header comment); the timer calls
    /// it once a second. Busy: another thread is using the connection (checked again on the next tick).
    FileCheck checkFile();

    // --- for commands: what they changed (they call these after each successful redo and undo)
    void characterStored(long long id, const Character& character, const QString& region = {});
    void entityAdded(db::EntityKind kind, long long id);
    void entityRemoved(db::EntityKind kind, long long id);
    void entityRenamed(db::EntityKind kind, long long id);
    /// Take `id`'s mouth cues were replaced (ui/commands/SetTakeCuesCommand).
    void takeCuesStored(long long id);
    /// A step outside the undo stack changed the project (an import through the File menu): every view reloads.
    void contentsChanged();
    /// A redo or undo that failed after the first time (the command then drops out of the stack).
    void reportFailure(const QString& title, const QString& text);

signals:
    /// A region of character `id` changed (its name), or the character as a whole (empty region).
    void characterChanged(long long id, const QString& region);
    void added(coart::db::EntityKind kind, long long id);
    void removed(coart::db::EntityKind kind, long long id);
    void renamed(coart::db::EntityKind kind, long long id);
    /// Take `id`'s mouth cues changed.
    void takeCuesChanged(long long id);
    void reset();
    void failed(const QString& title, const QString& text);
    /// An undo or redo changed this entity (`region`: the one region of a character it changed, or empty): the
    /// views select it, so the user sees what the step did, as Tiled and Krita do. Not emitted for a removal
    /// (nothing is left to select) nor for a command's first apply (what it changed is already in view).
    void revisited(coart::db::EntityKind kind, long long id, const QString& region);
    /// The file changed outside this document (another program wrote it, its locks had to be taken again, or it
    /// was moved or deleted):
    /// `text` says what happened and what the studio did, for the status bar and the log.
    void changedOutside(const QString& text);
    /// The file was made read-only while open (false), or writable again (true): see isFileWritable().
    void writableChanged(bool writable);

private:
    FileCheck checkFileNow();
    /// The project, to write: for the commands, and for the steps that store media as it comes and then put
    /// themselves on the stack (a take recorded frame by frame, the wizard's trained model and resume state, an
    /// actor pack read and stored on a worker). Nothing else in the studio can reach it.
    db::Project& writable() const { return *project_; }
    friend class DocumentCommand;
    /// DocumentCommand's undo() and redo() hold one while they run: the changes they report are revisits.
    struct Replay {
        explicit Replay(ProjectDocument& d) : document(d) { document.replaying_ = true; }
        ~Replay() { document.replaying_ = false; }
        ProjectDocument& document;
    };
    friend class LivePreview;   // db::TakeRecorder, then AddedEntityCommand
    friend class WizardSession; // its resume state (outside the stack on purpose), the model, then AddedEntityCommand
    friend class FileMenu;      // an actor pack on the worker, then AddedEntityCommand

    std::unique_ptr<db::Project> project_;
    bool readOnly_;
    QUndoStack* undoStack_;
    FaceTemplate template_;
    std::map<long long, Character> characters_;
    QString lastError_;
    QTimer* watch_;
    long long dataVersion_ = 0;
    bool goneSaid_ = false;
    bool lostSaid_ = false;
    bool fileWritable_ = true;
    bool replaying_ = false;
};

} // namespace coart::ui
