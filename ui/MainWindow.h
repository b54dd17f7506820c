#pragma once
// MainWindow — the studio's top-level window, in Tiled's shape: the open project's ProjectDocument, docks for the
// project tree, the face template, the undo history and a log, and in the centre the editor of what the tree has
// selected (the character editor for a character). Menus: File (ui/FileMenu.h), Edit (undo, redo, rename,
// delete), Character (new, copy) and View (the docks, the live preview). A take selected in the tree plays in the
// centre (TakePlayer); the live preview is a window of its own beside the main one. Window and dock layout are
// kept in QSettings.
//
// One project is open at a time, read-write (every change is one transaction in the file, db/Project.h), or
// read-only when the file cannot be written. A project that fails to open never replaces the one shown.
#include "core/art/LayerMapping.h"
#include "core/art/LayeredImage.h"
#include "core/model/FaceTemplate.h"
#include "db/Project.h"
#include "db/ProjectEntities.h"
#include "ui/StudioPrompts.h"

#include <QMainWindow>
#include <QPointer>

#include <memory>

class QDockWidget;
class QPlainTextEdit;
class QStackedWidget;
class QTreeWidget;
class QUndoGroup;
class QUndoView;

namespace coart::ui {

class CharacterEditor;
class LivePreview;
class NoticeBar;
class UnmatchedLayersPanel;
class TakePlayer;
class FileMenu;
class ProjectDocument;
class ProjectTree;
class TrainingWizard;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Shows `t` in the template view.
    void setTemplate(const FaceTemplate& t);

    /// Opens a project file, read-write, or read-only when the file (or its folder, where SQLite keeps its
    /// write-ahead log) is not writable; shows it and puts it first in Open Recent. A bad file gets an error
    /// naming it and the problem (through prompts().showError) and the window keeps the project it had.
    bool openProject(const QString& path);
    /// Creates a project at `path` (never over an existing file) and opens it; errors as openProject.
    bool newProject(const QString& path);
    /// Closes the open project (each change is already in the file: there is nothing to save).
    void closeProject();

    /// The open project, or null.
    const db::Project* project() const;
    /// The open project's document (undo stack, change signals), or null.
    ProjectDocument* document() const { return document_.get(); }
    bool isReadOnly() const;
    /// Tells every view that a step outside the undo stack (an import) changed the project.
    void refreshProject();

    /// Tells the user a step failed; `text` is made to name `file` when it does not already. Also logged.
    void reportError(const QString& title, const QString& file, const QString& text);
    /// Adds a line to the log dock.
    void log(const QString& text);
    /// Replaces the dialogs the window asks and reports through (tests install non-interactive ones).
    void setPrompts(StudioPrompts prompts) { prompts_ = std::move(prompts); }
    const StudioPrompts& prompts() const { return prompts_; }

    FileMenu* fileMenu() const { return fileMenu_; }
    const QTreeWidget* templateView() const { return templateView_; }
    ProjectTree* projectTree() const { return projectTree_; }
    CharacterEditor* characterEditor() const { return characterEditor_; }
    QPlainTextEdit* logView() const { return log_; }
    /// The strip above the editors that shows what changed the project outside the studio.
    NoticeBar* noticeBar() const { return notice_; }

    /// After a layered import: its unmatched layers in the Unmatched Layers panel, shown, to drag onto slots.
    void showUnmatchedLayers(const LayeredImage& art, const std::vector<UnmatchedLayer>& unmatched);
    UnmatchedLayersPanel* unmatchedLayers() const { return unmatched_; }

    /// Opens the character in the central editor (and selects it in the tree).
    void editCharacter(long long id);
    /// Plays the take in the centre (and selects it in the tree).
    void playTake(long long id);
    TakePlayer* takePlayer() const { return takePlayer_; }
    /// Opens (or raises) the live preview of the open project; null without one.
    LivePreview* openLivePreview();
    LivePreview* livePreview() const;
    /// Actor ▸ Training Session…: the training wizard over the window (window-modal, deleted when closed), for
    /// `actor` or the actor selected in the tree. Null without a writable project.
    TrainingWizard* openTrainingWizard(const QString& actor = {});

signals:
    /// A project was opened, created, closed or changed.
    void projectChanged();
    /// The training wizard's "Open live preview": show the live preview with model `modelId`.
    void livePreviewRequested(long long modelId);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void showProject(std::unique_ptr<db::Project> project, bool readOnly);
    void buildEditMenu();
    void buildCharacterMenu();
    void buildActorMenu();
    void showSelection();
    /// Selects what an undo or redo changed (ProjectDocument::revisited).
    void showRevisited(db::EntityKind kind, long long id, const QString& region);
    void updateActions();
    /// The open project's path, and [read-only] while it may not be written (opened so, or made so since).
    void updateTitle();
    void newCharacter();
    void copyCharacter();
    void renameSelected();
    void deleteSelected();
    void closeViews();
    /// The views, then the tree's and the undo group's hold on the document, then the document itself.
    void releaseDocument();
    /// The project's contents changed (a command, an import, another program): status line, actions, menus.
    void contentsMoved();
    void updateStatus();

    QTreeWidget* templateView_ = nullptr;
    ProjectTree* projectTree_ = nullptr;
    FileMenu* fileMenu_ = nullptr;
    QStackedWidget* central_ = nullptr;
    NoticeBar* notice_ = nullptr;
    UnmatchedLayersPanel* unmatched_ = nullptr;
    QDockWidget* unmatchedDock_ = nullptr;
    QPlainTextEdit* log_ = nullptr;
    QUndoGroup* undoGroup_ = nullptr;
    QUndoView* undoView_ = nullptr; ///< the Undo History dock
    QMenu* viewMenu_ = nullptr;
    StudioPrompts prompts_;
    std::unique_ptr<ProjectDocument> document_;
    CharacterEditor* characterEditor_ = nullptr;
    TakePlayer* takePlayer_ = nullptr;
    QPointer<LivePreview> livePreview_; // its own window; closed with the project
    QAction* livePreviewAction_ = nullptr;
    QList<QAction*> needWritable_;
    QAction* renameAction_ = nullptr;
    QAction* deleteAction_ = nullptr;
    QAction* copyCharacterAction_ = nullptr;
};

} // namespace coart::ui
