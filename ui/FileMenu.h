#pragma once
// FileMenu — the studio's File menu: New / Open / Open Recent / Save a Copy / Close for projects, Import and
// Export of character packs and character folders, Export Curves (a trained actor's analysis of a video or an
// image folder, as CSV or JSON), Export Character Video (a project character driven by a trained actor's analysis
// of a video or an image folder, as an MP4 or PNG frames), and Quit. Long steps run through ProgressTask (off the GUI thread, with a
// working Cancel); a cancelled or failed step leaves the project and the output files as they were.
//
// Every action has an object name ("actionNewProject", …) so tests find and trigger it; the files and choices it
// asks for come from the window's StudioPrompts.
#include "core/render/Character.h"
#include "ui/ProgressTask.h"

#include <QObject>

class QAction;
class QMenu;
#include <QProgressDialog> // complete: a signal argument (moc)

namespace coart::ui {

class MainWindow;

class FileMenu : public QObject {
    Q_OBJECT
public:
    FileMenu(MainWindow& window, QMenu* menu);

    QMenu* menu() const { return menu_; }
    QMenu* recentMenu() const { return recent_; }
    /// Rebuilds Open Recent from the settings (done whenever the open project changes).
    void rebuildRecentMenu();
    /// Enables the menu's actions for the open project, whether it may be written and whether a step runs
    /// (done whenever the project changes, or its file was made read-only or writable again).
    void updateActions();

signals:
    /// Forwarded from the running step's ProgressTask (see ProgressTask::progressed).
    void taskProgress(qint64 done, qint64 total, QProgressDialog* dialog);

private:
    QAction* add(QMenu* menu, const char* objectName, const QString& text, void (FileMenu::*slot)());

    void newProject();
    void openProject();
    void closeProject();
    void saveCopy();
    void importCharacterPack();
    void importCharacterFolder();
    /// Puts a character read from `from` into the project as one undoable command (asking before a replace).
    void storeImported(Character character, const QString& from);
    void exportCharacterPack();
    void importActor();
    void exportActor();
    /// Asks which of `names` to export (`chosenName`) and where; reports `noneMessage` when there is nothing.
    /// Returns the pack path with its .zip suffix, or empty when there is nothing or the user cancelled.
    QString choosePackTarget(const QString& title, const QString& label, const QStringList& names,
                             const QString& filter, const QString& noneMessage, QString& chosenName);
    void exportCurvesFromVideo();
    void exportCurvesFromFolder();
    void exportCurves(const QString& input);
    void exportCharacterVideo();
    /// Asks for one of the project's trained models, listed as "actor (model)"; reports `title` naming the
    /// project when there is none. Returns the model's id, or 0 when there is none or the user cancelled.
    long long chooseTrainedModel(const QString& title);

    /// Runs `work` behind a progress dialog (the File menu is disabled meanwhile); a failure is reported as
    /// `errorTitle` naming `file`. Returns whether the step completed.
    bool runStep(const QString& label, const QString& errorTitle, const QString& file, const ProgressTask::Work& work,
                 bool cancellable = true);
    void showStatus(const QString& text);

    MainWindow& window_;
    QMenu* menu_;
    QMenu* recent_ = nullptr;
    QList<QAction*> needProject_;  ///< enabled when a project is open
    QList<QAction*> needWritable_; ///< enabled when a project is open read-write
    QList<QAction*> needCharacterAndActor_; ///< enabled when the open project has a character and a trained actor
    bool busy_ = false;
};

} // namespace coart::ui
