#include "ui/FileMenu.h"

#include "core/analyze/CurvesExport.h"
#include "core/pipeline/CharacterVideo.h"
#include "core/render/CharacterFolder.h"
#include "core/render/CharacterPack.h"
#include "core/svg/SvgRasterizer.h"
#include "db/ActorPack.h"
#include "db/CharacterTransfer.h"
#include "ui/CharacterImports.h"
#include "ui/MainWindow.h"
#include "ui/ProjectDocument.h"
#include "ui/RecentProjects.h"
#include "ui/commands/EntityCommands.h"

#include <QAction>
#include <QFileInfo>
#include <QMenu>
#include <QDir>
#include <QStatusBar>

#include <cmath>

namespace coart::ui {

namespace {

std::string local(const QString& path) { return path.toLocal8Bit().toStdString(); }

/// `path` with `suffix` appended unless it already ends in one of `accepted`.
QString withSuffix(const QString& path, const QString& suffix, const QStringList& accepted = {})
{
    const QString ext = QFileInfo(path).suffix().toLower();
    return ext == suffix || accepted.contains(ext) ? path : path + "." + suffix;
}

// Functions, not globals: tr() must run after the application (and any translator) exists.
QString projectFilter() { return QObject::tr("CoArt projects (*.coart);;All files (*)"); }
QString packFilter() { return QObject::tr("Character packs (*.zip);;All files (*)"); }
QString actorPackFilter() { return QObject::tr("Actor packs (*.zip);;All files (*)"); }

// The actor pack functions report a fraction; the studio's progress counts in steps.
db::ActorPackProgress fractionProgress(const StepProgress& progress, const std::string& what)
{
    return [progress, what](double fraction) { reportStep(progress, std::llround(fraction * 1000), 1000, what); };
}

} // namespace

FileMenu::FileMenu(MainWindow& window, QMenu* menu) : QObject(&window), window_(window), menu_(menu)
{
    add(menu, "actionNewProject", tr("&New Project…"), &FileMenu::newProject)->setShortcut(QKeySequence::New);
    add(menu, "actionOpenProject", tr("&Open Project…"), &FileMenu::openProject)->setShortcut(QKeySequence::Open);
    recent_ = menu->addMenu(tr("Open &Recent"));
    recent_->setObjectName("menuRecentProjects");
    menu->addSeparator();
    QAction* copy = add(menu, "actionSaveCopy", tr("Save a &Copy…"), &FileMenu::saveCopy);
    copy->setShortcut(QKeySequence::SaveAs);
    QAction* close = add(menu, "actionCloseProject", tr("C&lose Project"), &FileMenu::closeProject);
    close->setShortcut(QKeySequence::Close);
    needProject_ << copy << close;

    menu->addSeparator();
    QMenu* import = menu->addMenu(tr("&Import"));
    needWritable_ << add(import, "actionImportCharacterPack", tr("Character &Pack…"), &FileMenu::importCharacterPack)
                  << add(import, "actionImportCharacterFolder", tr("Character &Folder…"),
                         &FileMenu::importCharacterFolder);
    needWritable_ << add(import, "actionImportActor", tr("&Actor…"), &FileMenu::importActor);

    QMenu* exportMenu = menu->addMenu(tr("&Export"));
    needProject_ << add(exportMenu, "actionExportCharacterPack", tr("Character &Pack…"),
                        &FileMenu::exportCharacterPack)
                 << add(exportMenu, "actionExportCurvesVideo", tr("&Curves from a Video…"),
                        &FileMenu::exportCurvesFromVideo)
                 << add(exportMenu, "actionExportCurvesFolder", tr("Curves from an Image &Folder…"),
                        &FileMenu::exportCurvesFromFolder);
    needProject_ << add(exportMenu, "actionExportActor", tr("&Actor…"), &FileMenu::exportActor);
    needCharacterAndActor_ << add(exportMenu, "actionExportCharacterVideo", tr("Character &Video…"),
                                  &FileMenu::exportCharacterVideo);

    menu->addSeparator();
    QAction* quit = menu->addAction(tr("&Quit"), &window_, &QWidget::close);
    quit->setObjectName("actionQuit");
    quit->setShortcut(QKeySequence::Quit);

    connect(&window_, &MainWindow::projectChanged, this, [this] {
        updateActions();
        rebuildRecentMenu();
    });
    updateActions();
    rebuildRecentMenu();
}

QAction* FileMenu::add(QMenu* menu, const char* objectName, const QString& text, void (FileMenu::*slot)())
{
    QAction* a = menu->addAction(text, this, slot);
    a->setObjectName(objectName);
    return a;
}

void FileMenu::updateActions()
{
    const bool open = window_.project() != nullptr;
    for (QAction* a : menu_->findChildren<QAction*>())
        a->setEnabled(!busy_);
    for (QAction* a : needProject_)
        a->setEnabled(!busy_ && open);
    for (QAction* a : needWritable_)
        a->setEnabled(!busy_ && open && !window_.isReadOnly());
    const bool rendersVideo = open && !window_.project()->characters().list().empty() &&
                              !window_.project()->models().list().empty();
    for (QAction* a : needCharacterAndActor_)
        a->setEnabled(!busy_ && rendersVideo);
}

void FileMenu::rebuildRecentMenu()
{
    recent_->clear();
    const QStringList paths = RecentProjects().paths();
    for (int i = 0; i < paths.size(); ++i) {
        const QString path = paths[i];
        QAction* a = recent_->addAction(tr("&%1 %2").arg(i + 1).arg(path));
        connect(a, &QAction::triggered, this, [this, path] {
            // A file that has gone leaves the list; one that is merely bad stays (the user may repair it).
            if (!window_.openProject(path) && !QFileInfo::exists(path)) {
                RecentProjects().remove(path);
                rebuildRecentMenu();
            }
        });
    }
    if (!paths.isEmpty())
        recent_->addSeparator();
    QAction* clear = recent_->addAction(tr("&Clear List"), this, [this] {
        RecentProjects().clear();
        rebuildRecentMenu();
    });
    clear->setObjectName("actionClearRecent");
    clear->setEnabled(!paths.isEmpty());
    recent_->setEnabled(!busy_);
}

void FileMenu::showStatus(const QString& text) { window_.statusBar()->showMessage(text); }

bool FileMenu::runStep(const QString& label, const QString& errorTitle, const QString& file,
                       const ProgressTask::Work& work, bool cancellable)
{
    ProgressTask task(&window_, label, cancellable);
    connect(&task, &ProgressTask::progressed, this, &FileMenu::taskProgress);
    busy_ = true;
    updateActions();
    const ProgressTask::Result r = task.run(work);
    busy_ = false;
    updateActions();
    switch (r.outcome) {
    case ProgressTask::Outcome::Done:
        return true;
    case ProgressTask::Outcome::Cancelled:
        showStatus(tr("%1 cancelled; nothing was changed").arg(label));
        return false;
    case ProgressTask::Outcome::Failed:
        window_.reportError(errorTitle, file, r.error);
        return false;
    }
    return false;
}

void FileMenu::newProject()
{
    const QString path = window_.prompts().saveFile(tr("New Project"), projectFilter(), tr("untitled.coart"));
    if (!path.isEmpty())
        window_.newProject(withSuffix(path, "coart"));
}

void FileMenu::openProject()
{
    const QString path = window_.prompts().openFile(tr("Open Project"), projectFilter());
    if (!path.isEmpty())
        window_.openProject(path);
}

void FileMenu::closeProject() { window_.closeProject(); }

void FileMenu::saveCopy()
{
    const db::Project& project = *window_.project();
    const QFileInfo current(QString::fromStdString(project.path().string()));
    const QString dest = window_.prompts().saveFile(
        tr("Save a Copy"), projectFilter(), current.dir().filePath(current.completeBaseName() + tr("-copy.coart")));
    if (dest.isEmpty())
        return;
    const QString file = withSuffix(dest, "coart");
    if (runStep(tr("Saving a copy to %1").arg(file), tr("Cannot save a copy"), file,
                [&](const StepProgress& progress) { project.saveCopy(local(file), progress); }))
        showStatus(tr("Saved a copy of the project to %1").arg(file));
}

void FileMenu::importCharacterPack()
{
    const QString pack = window_.prompts().openFile(tr("Import Character Pack"), packFilter());
    if (pack.isEmpty())
        return;
    const db::Project& project = *window_.project();
    Character character;
    if (!runStep(tr("Importing %1").arg(pack), tr("Cannot import character pack"), pack,
                 [&](const StepProgress& progress) {
                     character = readCharacterPack(local(pack), project.faceTemplate(), {}, progress);
                 }))
        return;
    storeImported(std::move(character), pack);
}

void FileMenu::importCharacterFolder()
{
    const QString folder = window_.prompts().chooseFolder(tr("Import Character Folder"));
    if (folder.isEmpty())
        return;
    const db::Project& project = *window_.project();
    Character character;
    if (!runStep(tr("Importing %1").arg(folder), tr("Cannot import character folder"), folder,
                 [&](const StepProgress& progress) {
                     reportStep(progress, 0, 0, local(folder));
                     character = loadCharacterFolder(local(folder), svgRasterizer(), project.faceTemplate());
                 }))
        return;
    storeImported(std::move(character), folder);
}

void FileMenu::storeImported(Character character, const QString& from)
{
    // The file was read on the worker; the change itself is a command on the GUI thread, so undo takes the
    // import back whole and the edits made before it can never be undone over it.
    const QString name = QString::fromStdString(character.name);
    long long existing = 0;
    if (const auto found = window_.project()->characters().find(character.name)) {
        existing = found->id;
        if (!window_.prompts().confirm(tr("Replace character"),
                                       tr("The project has a character \"%1\" already. Replace it with the one in "
                                          "%2? (Edit ▸ Undo brings the current one back.)")
                                           .arg(name, from)))
            return;
    }
    const QString text = existing ? tr("Replace character %1 from %2").arg(name, QFileInfo(from).fileName())
                                  : tr("Import character %1 from %2").arg(name, QFileInfo(from).fileName());
    if (!storeAsCommand(window_, std::move(character), existing, text))
        return;
    showStatus(tr("%1 character \"%2\" from %3").arg(existing ? tr("Replaced") : tr("Imported"), name, from));
}

void FileMenu::exportCharacterPack()
{
    const db::Project& project = *window_.project();
    QStringList names;
    for (const auto& c : project.characters().list())
        names << QString::fromStdString(c.name);
    QString name;
    const QString pack = choosePackTarget(tr("Export Character Pack"), tr("Character:"), names, packFilter(),
                                          tr("the project has no characters: import one first (File ▸ Import)"), name);
    if (pack.isEmpty())
        return;
    // libzip writes a temporary file and renames it at the end, so the step cannot stop half-way: no Cancel.
    if (runStep(tr("Exporting \"%1\" to %2").arg(name, pack), tr("Cannot export character pack"), pack,
                [&](const StepProgress&) { db::exportCharacterPack(project, name.toStdString(), local(pack)); },
                false))
        showStatus(tr("Exported character \"%1\" to %2").arg(name, pack));
}

QString FileMenu::choosePackTarget(const QString& title, const QString& label, const QStringList& names,
                                   const QString& filter, const QString& noneMessage, QString& chosenName)
{
    if (names.isEmpty()) {
        window_.reportError(tr("Nothing to export"), QString::fromStdString(window_.project()->path().string()),
                            noneMessage);
        return {};
    }
    chosenName = window_.prompts().chooseItem(title, label, names);
    if (chosenName.isEmpty())
        return {};
    const QString chosen = window_.prompts().saveFile(title, filter, chosenName + ".zip");
    return chosen.isEmpty() ? QString() : withSuffix(chosen, "zip");
}

void FileMenu::importActor()
{
    const QString pack = window_.prompts().openFile(tr("Import Actor"), actorPackFilter());
    if (pack.isEmpty())
        return;
    db::Project& project = window_.document()->writable();
    std::string name;
    // The pack is read whole before the one transaction that writes it: no Cancel, nothing half-imported. The
    // step is then put on the undo stack as done (undo removes the actor with its models, redo restores them).
    if (!runStep(tr("Importing %1").arg(pack), tr("Cannot import actor"), pack,
                 [&](const StepProgress& progress) {
                     db::ActorPackImportOptions o;
                     o.progress = fractionProgress(progress, local(pack));
                     name = db::importActorPack(project, local(pack), o);
                 },
                 false))
        return;
    if (const auto actor = project.actors().find(name))
        window_.document()->push(new AddedEntityCommand(*window_.document(), db::EntityKind::Actor, actor->id,
                                                        tr("Import actor %1").arg(QString::fromStdString(name))));
    showStatus(tr("Imported actor \"%1\" from %2").arg(QString::fromStdString(name), pack));
}

void FileMenu::exportActor()
{
    const db::Project& project = *window_.project();
    QStringList names;
    for (const auto& a : project.actors().list())
        names << QString::fromStdString(a.name);
    QString name;
    const QString pack = choosePackTarget(tr("Export Actor"), tr("Actor:"), names, actorPackFilter(),
                                          tr("the project has no actors: train one first (Actor ▸ Training Session…)"), name);
    if (pack.isEmpty())
        return;
    if (runStep(tr("Exporting actor \"%1\" to %2").arg(name, pack), tr("Cannot export actor"), pack,
                [&](const StepProgress& progress) {
                    db::ActorPackExportOptions o;
                    o.progress = fractionProgress(progress, local(pack));
                    db::exportActorPack(project, name.toStdString(), local(pack), o);
                },
                false))
        showStatus(tr("Exported actor \"%1\" to %2").arg(name, pack));
}

void FileMenu::exportCurvesFromVideo()
{
    const QString input = window_.prompts().openFile(
        tr("Export Curves: the video or image to analyse"),
        tr("Videos and images (*.mp4 *.mkv *.avi *.mov *.webm *.png *.jpg *.jpeg *.bmp *.tif *.tiff);;All files (*)"));
    if (!input.isEmpty())
        exportCurves(input);
}

void FileMenu::exportCurvesFromFolder()
{
    const QString input = window_.prompts().chooseFolder(tr("Export Curves: the folder of images to analyse"));
    if (!input.isEmpty())
        exportCurves(input);
}

void FileMenu::exportCurves(const QString& input)
{
    const db::Project& project = *window_.project();
    const long long modelId = chooseTrainedModel(tr("Export Curves"));
    if (modelId == 0)
        return;
    const QFileInfo in(input);
    const QString chosen = window_.prompts().saveFile(tr("Export Curves"), tr("CSV (*.csv);;JSON (*.json)"),
                                                      in.dir().filePath(in.completeBaseName() + ".csv"));
    if (chosen.isEmpty())
        return;
    const QString out = withSuffix(chosen, "csv", {"json"});
    CurvesExportResult result;
    // No file to add to the message: core's errors name the input or the output, whichever is wrong.
    if (runStep(tr("Analysing %1").arg(input), tr("Cannot export curves"), QString(), [&](const StepProgress& progress) {
            const ActorModel model = project.models().load(modelId);
            result = coart::exportCurves(model, local(input), local(out), {}, progress);
        }))
        showStatus(tr("%1 frames (face found in %2) → %3").arg(result.frames).arg(result.found).arg(out));
}

long long FileMenu::chooseTrainedModel(const QString& title)
{
    const db::Project& project = *window_.project();
    QStringList items;
    std::vector<long long> modelIds;
    for (const auto& a : project.actors().list())
        for (const auto& m : project.models().list(a.id)) {
            items << tr("%1 (%2)").arg(QString::fromStdString(a.name), QString::fromStdString(m.name));
            modelIds.push_back(m.id);
        }
    if (items.isEmpty()) {
        window_.reportError(tr("Nothing to analyse with"), QString::fromStdString(project.path().string()),
                            tr("the project has no trained actor: train one first (Actor ▸ Training Session…)"));
        return 0;
    }
    const QString item = window_.prompts().chooseItem(title, tr("Actor:"), items);
    return item.isEmpty() ? 0 : modelIds[static_cast<std::size_t>(items.indexOf(item))];
}

void FileMenu::exportCharacterVideo()
{
    const db::Project& project = *window_.project();
    const QString title = tr("Export Character Video");
    QStringList names;
    for (const auto& c : project.characters().list())
        names << QString::fromStdString(c.name);
    if (names.isEmpty()) {
        window_.reportError(tr("Nothing to render"), QString::fromStdString(project.path().string()),
                            tr("the project has no characters: import one first (File ▸ Import)"));
        return;
    }
    const QString name = window_.prompts().chooseItem(title, tr("Character:"), names);
    if (name.isEmpty())
        return;
    const long long modelId = chooseTrainedModel(title);
    if (modelId == 0)
        return;
    const QString fromVideo = tr("A video or an image"), fromFolder = tr("A folder of images");
    const QString kind = window_.prompts().chooseItem(title, tr("Analyse:"), {fromVideo, fromFolder});
    if (kind.isEmpty())
        return;
    const QString input =
        kind == fromVideo
            ? window_.prompts().openFile(
                  tr("Export Character Video: the video or image to analyse"),
                  tr("Videos and images (*.mp4 *.mkv *.avi *.mov *.webm *.png *.jpg *.jpeg *.bmp *.tif *.tiff);;All "
                     "files (*)"))
            : window_.prompts().chooseFolder(tr("Export Character Video: the folder of images to analyse"));
    if (input.isEmpty())
        return;
    const QFileInfo in(input);
    // A name ending in .mp4 is a video; one without an extension a folder of PNG frames (core refuses others).
    const QString out = window_.prompts().saveFile(
        title, tr("MP4 video (*.mp4);;Folder of PNG frames (*)"),
        in.dir().filePath(tr("%1-%2.mp4").arg(in.completeBaseName(), name)));
    if (out.isEmpty())
        return;
    CharacterVideoResult result;
    // No file to add to the message: core's errors name the input or the output, whichever is wrong.
    if (runStep(tr("Rendering \"%1\" from %2").arg(name, input), tr("Cannot export character video"), QString(),
                [&](const StepProgress& progress) {
                    const Character character = db::loadProjectCharacter(project, name.toStdString());
                    const ActorModel model = project.models().load(modelId);
                    result = analyzeAndRenderCharacterVideo(character, model, local(input), local(out), {}, progress);
                }))
        showStatus(tr("%1 frames of \"%2\" (%3) → %4")
                       .arg(result.frames)
                       .arg(name, QString::fromStdString(result.codec), out));
}

} // namespace coart::ui
