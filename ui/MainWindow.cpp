#include "ui/MainWindow.h"

#include "core/Error.h"
#include "core/io/SizeText.h"
#include "core/io/TextFile.h"
#include "core/render/CharacterEditing.h"
#include "core/render/CharacterFolder.h"
#include "core/Version.h"
#include "db/SqliteVersion.h"
#include "ui/CharacterEditor.h"
#include "ui/CharacterImports.h"
#include "ui/Counted.h"
#include "ui/FileMenu.h"
#include "ui/LivePreview.h"
#include "ui/NoticeBar.h"
#include "ui/RegionEditor.h"
#include "ui/RegionView.h"
#include "ui/wizard/TrainingWizard.h"
#include "ui/ProjectDocument.h"
#include "ui/ProjectTree.h"
#include "ui/ProjectTreeModel.h"
#include "ui/RecentProjects.h"
#include "ui/StartPage.h"
#include "ui/TakePlayer.h"
#include "ui/UnmatchedLayersPanel.h"
#include "core/svg/SvgRasterizer.h"
#include "ui/commands/EntityCommands.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDockWidget>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QScreen>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTreeWidget>
#include <QUndoGroup>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

namespace coart::ui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

QDockWidget* dock(QMainWindow* w, const char* name, const QString& title, QWidget* content, Qt::DockWidgetArea area)
{
    auto* d = new QDockWidget(title, w);
    d->setObjectName(name);
    d->setWidget(content);
    w->addDockWidget(area, d);
    return d;
}

/// What the centre says when no editor or player is in it: how to start, with or without a project open.
QString welcomeText(bool projectOpen)
{
    if (!projectOpen)
        return QObject::tr("<h2>CoArt Studio</h2><p>Open a project (File ▸ Open Project) or start one (File ▸ New "
                           "Project).</p>");
    return QObject::tr("<h2>CoArt Studio</h2><p>Select a character in the project tree to edit it, or make one with "
                       "Character ▸ New Character; select a take to play it.</p><p>Actor ▸ Training Session… trains "
                       "an actor from a camera or footage; View ▸ Live Preview… shows a character driven by a face."
                       "</p>");
}

} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), undoGroup_(new QUndoGroup(this)), prompts_(StudioPrompts::dialogs(this))
{
    setObjectName("mainWindow");
    setWindowTitle(tr("CoArt Studio"));
    setDockNestingEnabled(true);

    auto* centre = new QWidget(this);
    auto* centreLayout = new QVBoxLayout(centre);
    centreLayout->setContentsMargins(0, 0, 0, 0);
    centreLayout->setSpacing(0);
    notice_ = new NoticeBar(centre);
    centreLayout->addWidget(notice_);
    central_ = new QStackedWidget(centre);
    central_->addWidget(new StartPage(*this, welcomeText(false), central_));
    centreLayout->addWidget(central_, 1);
    setCentralWidget(centre);

    projectTree_ = new ProjectTree(this);
    QDockWidget* projectDock = dock(this, "projectDock", tr("Project"), projectTree_, Qt::LeftDockWidgetArea);
    templateView_ = new QTreeWidget(this);
    templateView_->setObjectName("templateView");
    templateView_->setHeaderLabels({tr("Region / muscle"), tr("Effect")});
    templateView_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    QDockWidget* templateDock = dock(this, "templateDock", tr("Template"), templateView_, Qt::LeftDockWidgetArea);
    undoView_ = new QUndoView(undoGroup_, this);
    undoView_->setObjectName("undoView");
    undoView_->setEmptyLabel(tr("<opened>"));
    QDockWidget* undoDock = dock(this, "undoDock", tr("Undo History"), undoView_, Qt::LeftDockWidgetArea);
    log_ = new QPlainTextEdit(this);
    log_->setObjectName("logView");
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(2000);
    QDockWidget* logDock = dock(this, "logDock", tr("Log"), log_, Qt::BottomDockWidgetArea);
    unmatched_ = new UnmatchedLayersPanel(this);
    unmatchedDock_ = dock(this, "unmatchedDock", tr("Unmatched Layers"), unmatched_, Qt::RightDockWidgetArea);
    splitDockWidget(projectDock, undoDock, Qt::Vertical);
    tabifyDockWidget(projectDock, templateDock);
    projectDock->raise();
    resizeDocks({projectDock}, {300}, Qt::Horizontal);
    resizeDocks({projectDock, undoDock}, {520, 180}, Qt::Vertical);
    logDock->hide();
    unmatchedDock_->hide();
    connect(projectTree_, &ProjectTree::entitySelected, this, [this] { showSelection(); });

    fileMenu_ = new FileMenu(*this, menuBar()->addMenu(tr("&File")));
    buildEditMenu();
    buildCharacterMenu();
    buildActorMenu();
    viewMenu_ = menuBar()->addMenu(tr("&View"));
    livePreviewAction_ = viewMenu_->addAction(tr("Live &Preview…"), this, [this] { openLivePreview(); });
    livePreviewAction_->setObjectName("actionLivePreview");
    livePreviewAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    viewMenu_->addSeparator();
    for (QDockWidget* d : {projectDock, templateDock, undoDock, logDock, unmatchedDock_})
        viewMenu_->addAction(d->toggleViewAction());
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&User Guide"), this, [this] { openUserGuide(*this); })->setObjectName("actionUserGuide");
    help->addAction(tr("Open the &Example"), this, [this] { openExampleProject(*this); })->setObjectName("actionOpenExample");
    help->addAction(tr("&About"), this, [this] {
        QMessageBox::about(this, tr("About CoArt Studio"),
                           tr("CoArt Studio %1 — co-articulation region analysis for control of 2D characters.\n"
                              "SQLite %2, Qt %3")
                               .arg(QString::fromUtf8(kFullVersion), QString::fromStdString(db::sqliteVersion()), qVersion()));
    });
    setTemplate(defaultTemplate());
    // 1280x800, or the screen's free area less room for the window manager's frame: at 1280x800 the frame pushed
    // the status bar off a 1280x800 screen.
    const QSize frameRoom(16, 48);
    resize(QSize(1280, 800).boundedTo(screen()->availableGeometry().size() - frameRoom));
    const QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
    updateActions();
}

MainWindow::~MainWindow()
{
    // The views refer to the document: they go first. Then the document, while the window is whole: ~QWidget
    // closes the window afterwards, and the tree view laying itself out as it hides asked the model about a
    // document already destroyed with the members (AddressSanitizer, heap-use-after-free).
    releaseDocument();
}

void MainWindow::releaseDocument()
{
    notice_->hide();
    unmatched_->clear(); // its layers were another project's art
    closeViews();
    projectTree_->setDocument(nullptr);
    if (document_) {
        undoView_->setGroup(undoGroup_); // it may show the stack itself (a read-only file)
        undoView_->setEnabled(true);
        undoGroup_->removeStack(document_->undoStack());
        log(tr("closed %1").arg(document_->path()));
        document_.reset();
    }
}

void MainWindow::closeViews()
{
    delete livePreview_; // stops its pipeline and finishes a recording
    for (QWidget* w : {static_cast<QWidget*>(characterEditor_), static_cast<QWidget*>(takePlayer_)})
        if (w) {
            central_->removeWidget(w);
            delete w;
        }
    characterEditor_ = nullptr;
    takePlayer_ = nullptr;
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    QMainWindow::closeEvent(event);
}

void MainWindow::buildEditMenu()
{
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = undoGroup_->createUndoAction(this, tr("&Undo"));
    undo->setObjectName("actionUndo");
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = undoGroup_->createRedoAction(this, tr("&Redo"));
    redo->setObjectName("actionRedo");
    redo->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)});
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    renameAction_ = edit->addAction(tr("Re&name"), this, &MainWindow::renameSelected);
    renameAction_->setObjectName("actionRename");
    renameAction_->setShortcut(Qt::Key_F2);
    deleteAction_ = edit->addAction(tr("&Delete…"), this, &MainWindow::deleteSelected);
    deleteAction_->setObjectName("actionDelete");
    deleteAction_->setShortcut(QKeySequence::Delete);
    projectTree_->setContextActions({renameAction_, deleteAction_});
    projectTree_->setEditTriggers(QAbstractItemView::DoubleClicked);
}

void MainWindow::buildCharacterMenu()
{
    QMenu* menu = menuBar()->addMenu(tr("&Character"));
    QAction* create = menu->addAction(tr("&New Character…"), this, &MainWindow::newCharacter);
    create->setObjectName("actionNewCharacter");
    create->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
    needWritable_ << create;
    copyCharacterAction_ = menu->addAction(tr("&Copy Character…"), this, &MainWindow::copyCharacter);
    copyCharacterAction_->setObjectName("actionCopyCharacter");
    menu->addSeparator();
    QAction* layered = menu->addAction(tr("Import &Layered Art (ORA, PSD)…"), this, [this] { importLayeredArt(*this); });
    layered->setObjectName("actionImportLayered");
    QAction* video = menu->addAction(tr("&Extract States from Video…"), this, [this] { extractStatesFromVideo(*this); });
    video->setObjectName("actionExtractFromVideo");
    needWritable_ << layered << video;
}

void MainWindow::buildActorMenu()
{
    QMenu* menu = menuBar()->addMenu(tr("&Actor"));
    QAction* wizard = menu->addAction(tr("&Training Session…"), this, [this] { openTrainingWizard(); });
    wizard->setObjectName("actionTrainingSession");
    needWritable_ << wizard;
    // On an actor in the project tree it opens for that actor (retrain, extend, resume).
    projectTree_->setContextActions({renameAction_, deleteAction_, wizard});
}

TrainingWizard* MainWindow::openTrainingWizard(const QString& actor)
{
    if (!document_ || document_->isReadOnly())
        return nullptr;
    QString name = actor;
    if (name.isEmpty())
        if (const auto e = projectTree_->currentEntity(); e && e->first == db::EntityKind::Actor)
            name = QString::fromStdString(project()->actors().get(e->second).name);
    auto* wizard = new TrainingWizard(*document_, prompts_, this, name);
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    connect(wizard, &TrainingWizard::openLivePreview, this, &MainWindow::livePreviewRequested);
    // The Report's "Open live preview": the live preview on the model just trained ("actor/model").
    connect(wizard, &TrainingWizard::openLivePreview, this, [this](long long modelId) {
        LivePreview* preview = openLivePreview();
        if (!preview || !project())
            return;
        const db::ModelInfo m = project()->models().get(modelId);
        preview->setModel(QString::fromStdString(project()->actors().get(m.actor).name + "/" + m.name));
    });
    // The project cannot be closed or replaced under the wizard: it is window-modal.
    wizard->setWindowModality(Qt::WindowModal);
    wizard->show();
    return wizard;
}

void MainWindow::updateTitle()
{
    setWindowTitle(tr("%1%2 — CoArt Studio").arg(document_->path(), isReadOnly() ? tr(" [read-only]") : QString()));
}

void MainWindow::updateActions()
{
    const bool writable = document_ && !isReadOnly();
    for (QAction* a : needWritable_)
        a->setEnabled(writable);
    const auto e = projectTree_->currentEntity();
    renameAction_->setEnabled(writable && e.has_value());
    deleteAction_->setEnabled(writable && e.has_value());
    copyCharacterAction_->setEnabled(writable && e && e->first == db::EntityKind::Character);
    livePreviewAction_->setEnabled(document_ != nullptr);
}

bool MainWindow::openProject(const QString& path)
{
    const QFileInfo file(path);
    // SQLite needs to write the file and, in WAL mode, create files beside it: either missing → read-only.
    const bool writable = !file.exists() || (file.isWritable() && QFileInfo(file.absolutePath()).isWritable());
    try {
        auto project = std::make_unique<db::Project>(db::Project::open(
            path.toStdString(), writable ? db::Project::Access::ReadWrite : db::Project::Access::ReadOnly));
        bool readOnly = !writable;
        // Another studio (or a `coart` command still running) holds the file: say so before the two write it.
        if (const auto holders = project->lockHolders(); writable && holders && !holders->others.empty()) {
            QStringList pids;
            for (int pid : holders->others)
                pids << QString::number(pid);
            readOnly = prompts_.confirm(
                tr("Project already open"),
                tr("%1 is open in another program (process %2).\n\nOpen it read-only? (No: open it for writing "
                   "too; each program then sees the other's changes, and undo never writes over them.)")
                    .arg(path, pids.join(", ")));
            if (readOnly) // a connection that refuses every write (query_only), not only a window that does
                project = std::make_unique<db::Project>(db::Project::open(path.toStdString(), db::Project::Access::ReadOnly));
        }
        showProject(std::move(project), readOnly);
        return true;
    } catch (const std::exception& e) {
        reportError(tr("Cannot open project"), path, QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::newProject(const QString& path)
{
    try {
        auto project = std::make_unique<db::Project>(db::Project::create(path.toStdString()));
        showProject(std::move(project), false);
        return true;
    } catch (const std::exception& e) {
        reportError(tr("Cannot create project"), path, QString::fromStdString(e.what()));
        return false;
    }
}

void MainWindow::showProject(std::unique_ptr<db::Project> project, bool readOnly)
{
    closeProject();
    document_ = std::make_unique<ProjectDocument>(std::move(project), readOnly);
    undoGroup_->addStack(document_->undoStack());
    undoGroup_->setActiveStack(document_->undoStack());
    connect(document_.get(), &ProjectDocument::failed, this,
            [this](const QString& title, const QString& text) { reportError(title, QString(), text); });
    connect(document_.get(), &ProjectDocument::removed, this, [this](db::EntityKind kind, long long id) {
        if (kind == db::EntityKind::Character && characterEditor_ && characterEditor_->character() == id) {
            characterEditor_->setCharacter(0);
            central_->setCurrentIndex(0);
        }
        if (kind == db::EntityKind::Take && takePlayer_ && takePlayer_->take() == id &&
            central_->currentWidget() == takePlayer_)
            central_->setCurrentIndex(0);
        contentsMoved();
    });
    // Every change the document reports updates the status line and every menu's actions at once (Export ▸
    // Character Video needs a character and an actor; it stayed greyed until a reopen when only the File menu's
    // own steps refreshed it).
    connect(document_.get(), &ProjectDocument::added, this, [this] { contentsMoved(); });
    connect(document_.get(), &ProjectDocument::renamed, this, [this] { contentsMoved(); });
    connect(document_.get(), &ProjectDocument::reset, this, [this] { contentsMoved(); });
    connect(document_->undoStack(), &QUndoStack::indexChanged, this, [this] { updateStatus(); });
    connect(document_.get(), &ProjectDocument::changedOutside, this, [this](const QString& text) {
        log(text);
        notice_->showNotice(text);
    });
    connect(document_.get(), &ProjectDocument::revisited, this, &MainWindow::showRevisited);
    // A file made read-only while open: no undo or redo either (each would write it), and the title says so. The
    // history stays in view, greyed: the steps are still there and come back when the file is writable again (with
    // no active stack the view showed an empty history, as if the work were gone).
    connect(document_.get(), &ProjectDocument::writableChanged, this, [this](bool writable) {
        undoGroup_->setActiveStack(writable ? document_->undoStack() : nullptr);
        if (writable)
            undoView_->setGroup(undoGroup_);
        else
            undoView_->setStack(document_->undoStack());
        undoView_->setEnabled(writable);
        updateTitle();
        updateActions();
        fileMenu_->updateActions();
    });
    characterEditor_ = new CharacterEditor(*document_, &prompts_, central_);
    central_->addWidget(characterEditor_);
    takePlayer_ = new TakePlayer(*document_, &prompts_, central_);
    central_->addWidget(takePlayer_);
    projectTree_->setDocument(document_.get());
    const QString path = document_->path();
    RecentProjects().add(path);
    updateTitle();
    setTemplate(document_->faceTemplate());
    central_->findChild<QLabel*>("welcome")->setText(welcomeText(true));
    log(tr("opened %1%2").arg(path, readOnly ? tr(" read-only") : QString()));
    updateStatus();
    updateActions();
    emit projectChanged();
}

void MainWindow::closeProject()
{
    releaseDocument();
    central_->setCurrentIndex(0);
    setWindowTitle(tr("CoArt Studio"));
    setTemplate(defaultTemplate());
    central_->findChild<QLabel*>("welcome")->setText(welcomeText(false));
    updateActions();
    emit projectChanged();
}

const db::Project* MainWindow::project() const { return document_ ? &document_->project() : nullptr; }

bool MainWindow::isReadOnly() const { return document_ && (document_->isReadOnly() || !document_->isFileWritable()); }

void MainWindow::refreshProject()
{
    if (document_)
        document_->contentsChanged();
    contentsMoved();
}

void MainWindow::contentsMoved()
{
    updateStatus();
    updateActions();
    emit projectChanged();
}

void MainWindow::updateStatus()
{
    if (!document_)
        return;
    const db::Project& p = document_->project();
    statusBar()->showMessage(
        tr("%1: %2, %3, %4, %5")
            .arg(document_->path(),
                 counted(static_cast<qint64>(p.actors().list().size()), tr("%1 actor"), tr("%1 actors")),
                 counted(static_cast<qint64>(p.clips().listAll().size()), tr("%1 clip"), tr("%1 clips")),
                 counted(static_cast<qint64>(p.characters().list().size()), tr("%1 character"), tr("%1 characters")),
                 counted(static_cast<qint64>(p.takes().list().size()), tr("%1 take"), tr("%1 takes"))));
}

void MainWindow::reportError(const QString& title, const QString& file, const QString& text)
{
    const QString message = file.isEmpty() || text.contains(file) ? text : file + ": " + text;
    log(title + ": " + message);
    prompts_.showError(title, message);
}

void MainWindow::log(const QString& text)
{
    log_->appendPlainText(QDateTime::currentDateTime().toString("HH:mm:ss ") + text);
}

void MainWindow::setTemplate(const FaceTemplate& t)
{
    templateView_->clear();
    for (const auto& region : t.regions) {
        auto* item = new QTreeWidgetItem(templateView_, {QString::fromStdString(region.name), QString()});
        for (int m : region.muscles)
            new QTreeWidgetItem(item, {QString::fromStdString(t.muscles[static_cast<std::size_t>(m)].name),
                                       QString::fromStdString(t.muscles[static_cast<std::size_t>(m)].effect)});
    }
    templateView_->expandAll();
    statusBar()->showMessage(tr("Template \"%1\": %2 muscles, %3 gestures, %4 regions")
                                 .arg(QString::fromStdString(t.name))
                                 .arg(t.muscles.size())
                                 .arg(t.gestures.size())
                                 .arg(t.regions.size()));
}

void MainWindow::showSelection()
{
    updateActions();
    const auto e = projectTree_->currentEntity();
    if (e && e->first == db::EntityKind::Character && characterEditor_) {
        if (characterEditor_->character() != e->second)
            characterEditor_->setCharacter(e->second);
        central_->setCurrentWidget(characterEditor_);
    }
    if (e && e->first == db::EntityKind::Take && takePlayer_) {
        if (takePlayer_->take() != e->second)
            takePlayer_->setTake(e->second);
        central_->setCurrentWidget(takePlayer_);
    }
}

void MainWindow::showRevisited(db::EntityKind kind, long long id, const QString& region)
{
    projectTree_->select(kind, id);
    showSelection();
    if (kind == db::EntityKind::Character && !region.isEmpty() && characterEditor_ &&
        characterEditor_->character() == id)
        characterEditor_->regionEditor()->view()->selectRegion(region);
}

void MainWindow::showUnmatchedLayers(const LayeredImage& art, const std::vector<UnmatchedLayer>& unmatched)
{
    if (unmatched_->showLayers(art, unmatched) == 0)
        return;
    unmatchedDock_->show();
    unmatchedDock_->raise();
}

void MainWindow::playTake(long long id)
{
    projectTree_->select(db::EntityKind::Take, id);
    showSelection();
}

LivePreview* MainWindow::livePreview() const { return livePreview_.data(); }

LivePreview* MainWindow::openLivePreview()
{
    if (!document_)
        return nullptr;
    if (!livePreview_) {
        livePreview_ = new LivePreview(*document_, this);
        livePreview_->setWindowFlag(Qt::Window); // a window of its own, over the main one, closed with the project
        livePreview_->setAttribute(Qt::WA_DeleteOnClose);
        connect(livePreview_, &LivePreview::failed, this,
                [this](const QString& title, const QString& text) { reportError(title, QString(), text); });
        connect(livePreview_, &LivePreview::takeRecorded, this, [this](long long id) {
            log(tr("take recorded"));
            playTake(id);
        });
    }
    livePreview_->show();
    livePreview_->raise();
    livePreview_->activateWindow();
    return livePreview_;
}

void MainWindow::editCharacter(long long id)
{
    projectTree_->select(db::EntityKind::Character, id);
    showSelection();
}

void MainWindow::newCharacter()
{
    if (!document_)
        return;
    const QString name = prompts_.askText(tr("New character"), tr("Name:"), QString());
    if (name.isEmpty())
        return;
    const QString file = prompts_.openFile(tr("Neutral face of %1").arg(name), tr("Art (*.png *.svg)"));
    if (file.isEmpty())
        return;
    // The file is read before anything else is asked: a file that cannot be used is said at once. Its own size
    // is the default canvas (a pre-filled 512x512 stretched a 400x480 face): a PNG's pixels, an SVG's declared
    // width and height (512x512 when it declares none).
    const std::string what = "the neutral face of \"" + name.toStdString() + "\"";
    cv::Size own(512, 512);
    cv::Mat neutral;
    try {
        if (QFileInfo(file).suffix().compare("svg", Qt::CaseInsensitive) == 0) {
            const cv::Size declared = svgDeclaredSize(readTextFile(file.toStdString(), what));
            if (!declared.empty() && declared.width <= int(kMaxArtSide) && declared.height <= int(kMaxArtSide))
                own = declared;
        }
        neutral = loadArt(file.toStdString(), own, svgRasterizer(), what);
        own = neutral.size();
    } catch (const std::exception& e) {
        reportError(tr("Cannot create the character"), file, q(e.what()));
        return;
    }
    const QString canvasText = prompts_.askText(
        tr("Canvas size"), tr("Width x height in pixels (empty: the art's own size, %1x%2):").arg(own.width).arg(own.height),
        QString());
    try {
        const cv::Size canvas =
            canvasText.isEmpty() ? own : parseSizeText(canvasText.toStdString(), "canvas", 1, int(kMaxArtSide));
        // Read again only for another canvas (an SVG is drawn anew at that size rather than scaled).
        if (canvas != own)
            neutral = loadArt(file.toStdString(), canvas, svgRasterizer(), what);
        auto* command = new AddCharacterCommand(
            *document_, coart::newCharacter(name.toStdString(), neutral, canvas, document_->faceTemplate()),
            tr("New character %1").arg(name));
        if (document_->push(command))
            editCharacter(command->characterId());
    } catch (const std::exception& e) {
        reportError(tr("Cannot create the character"), file, q(e.what()));
    }
}

void MainWindow::copyCharacter()
{
    const auto e = projectTree_->currentEntity();
    if (!document_ || !e || e->first != db::EntityKind::Character)
        return;
    Character copy = document_->character(e->second);
    const QString name = prompts_.askText(tr("Copy character"), tr("Name of the copy:"), q(copy.name) + tr(" copy"));
    if (name.isEmpty())
        return;
    copy.name = name.toStdString();
    auto* command = new AddCharacterCommand(*document_, std::move(copy), tr("Copy character as %1").arg(name));
    if (document_->push(command))
        editCharacter(command->characterId());
}

void MainWindow::renameSelected()
{
    const QModelIndex i = projectTree_->currentIndex();
    if (document_ && projectTree_->currentEntity())
        projectTree_->edit(i.siblingAtColumn(0));
}

void MainWindow::deleteSelected()
{
    const auto e = projectTree_->currentEntity();
    if (!document_ || !e)
        return;
    const QString what = tr("%1 \"%2\"").arg(db::entityKindName(e->first),
                                             q(db::entityName(document_->project(), e->first, e->second)));
    const QString owns = e->first == db::EntityKind::Actor     ? tr(" with its sessions, clips and trained models")
                         : e->first == db::EntityKind::Session ? tr(" with its clips")
                         : e->first == db::EntityKind::Character ? tr(" with all its art")
                                                                  : QString();
    if (!prompts_.confirm(tr("Delete"), tr("Delete %1%2? Edit ▸ Undo brings it back.").arg(what, owns)))
        return;
    document_->push(new RemoveEntityCommand(*document_, e->first, e->second));
}

} // namespace coart::ui
