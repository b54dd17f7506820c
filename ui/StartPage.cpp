#include "ui/StartPage.h"

#include "core/Version.h"
#include "core/io/DataPaths.h"
#include "ui/GuideViewer.h"
#include "ui/MainWindow.h"
#include "ui/RecentProjects.h"

#include <QAction>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QStandardPaths>
#include <QVBoxLayout>

namespace coart::ui {

namespace {

QString q(const std::filesystem::path& p) { return QString::fromStdString(p.string()); }

/// A File menu action of the window, by its object name (FileMenu owns them; the start page only triggers them).
void trigger(MainWindow& window, const char* action)
{
    if (auto* a = window.findChild<QAction*>(action))
        a->trigger();
}

} // namespace

StartPage::StartPage(MainWindow& window, const QString& welcomeText, QWidget* parent)
    : QWidget(parent), window_(window), start_(new QWidget(this)), recent_(new QListWidget(start_)),
      example_(new QPushButton(tr("Open the &Example"), start_))
{
    setObjectName("startPage");
    auto* welcome = new QLabel(welcomeText, this);
    welcome->setObjectName("welcome");
    welcome->setAlignment(Qt::AlignCenter);
    welcome->setWordWrap(true);
    welcome->setContentsMargins(48, 0, 48, 0);

    auto* actions = new QVBoxLayout;
    auto* newProject = new QPushButton(tr("&New Project…"), start_);
    newProject->setObjectName("startNewProject");
    auto* openProject = new QPushButton(tr("&Open Project…"), start_);
    openProject->setObjectName("startOpenProject");
    example_->setObjectName("startOpenExample");
    example_->setToolTip(tr("A project with the character pip, a trained synthetic actor and a recorded take: try the "
                            "take player, the character editor and the live preview before training anyone."));
    auto* guide = new QPushButton(tr("User &Guide"), start_);
    guide->setObjectName("startUserGuide");
    for (QPushButton* b : {example_, newProject, openProject, guide})
        actions->addWidget(b);
    actions->addStretch();
    connect(newProject, &QPushButton::clicked, this, [this] { trigger(window_, "actionNewProject"); });
    connect(openProject, &QPushButton::clicked, this, [this] { trigger(window_, "actionOpenProject"); });
    connect(example_, &QPushButton::clicked, this, [this] { openExampleProject(window_); });
    connect(guide, &QPushButton::clicked, this, [this] { openUserGuide(window_); });

    recent_->setObjectName("startRecentProjects");
    recent_->setMinimumWidth(420);
    connect(recent_, &QListWidget::itemActivated, this,
            [this](QListWidgetItem* item) { window_.openProject(item->data(Qt::UserRole).toString()); });
    auto* recentColumn = new QVBoxLayout;
    recentColumn->addWidget(new QLabel(tr("<b>Recent projects</b>"), start_));
    recentColumn->addWidget(recent_);

    auto* columns = new QHBoxLayout(start_);
    columns->addStretch();
    columns->addLayout(actions);
    columns->addSpacing(24);
    columns->addLayout(recentColumn);
    columns->addStretch();

    auto* version = new QLabel(tr("Version %1").arg(QString::fromUtf8(kFullVersion)), this);
    version->setObjectName("startVersion");
    version->setAlignment(Qt::AlignCenter);
    version->setEnabled(false);

    auto* layout = new QVBoxLayout(this);
    layout->addStretch();
    layout->addWidget(welcome);
    layout->addSpacing(16);
    layout->addWidget(start_);
    layout->addStretch();
    layout->addWidget(version);

    connect(&window_, &MainWindow::projectChanged, this, &StartPage::refresh);
    refresh();
}

void StartPage::refresh()
{
    start_->setVisible(!window_.project());
    example_->setEnabled(QFileInfo::exists(q(exampleProjectFile())) || QFileInfo::exists(exampleProjectCopy()));
    recent_->clear();
    for (const QString& path : RecentProjects().paths()) {
        if (!QFileInfo::exists(path))
            continue;
        auto* item = new QListWidgetItem(QFileInfo(path).fileName() + "   —   " + QFileInfo(path).absolutePath(), recent_);
        item->setData(Qt::UserRole, path);
        item->setToolTip(path);
    }
    if (recent_->count() == 0) {
        auto* none = new QListWidgetItem(tr("(none yet)"), recent_);
        none->setFlags(Qt::NoItemFlags);
    }
}

QString exampleProjectCopy()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/example.coart";
}

bool openExampleProject(MainWindow& window)
{
    const QString copy = exampleProjectCopy();
    if (!QFileInfo::exists(copy)) {
        const QString installed = q(exampleProjectFile());
        if (!QFileInfo::exists(installed)) {
            window.prompts().showError(QObject::tr("Open the Example"),
                                       QObject::tr("%1: the example project is not installed").arg(installed));
            return false;
        }
        // Copied to a temporary name, then renamed: an interrupted copy is never taken for the example.
        const QString part = copy + ".part";
        QFile::remove(part);
        if (!QDir().mkpath(QFileInfo(copy).absolutePath()) || !QFile::copy(installed, part) ||
            !QFile::setPermissions(part, QFile::ReadOwner | QFile::WriteOwner | QFile::ReadGroup | QFile::ReadOther) ||
            !QFile::rename(part, copy)) {
            QFile::remove(part);
            window.prompts().showError(QObject::tr("Open the Example"), QObject::tr("%1: cannot copy the example project there").arg(copy));
            return false;
        }
    }
    return window.openProject(copy);
}

bool openUserGuide(MainWindow& window)
{
    const QString guide = q(docDir() / "user-guide.md");
    if (!QFileInfo::exists(guide)) {
        window.prompts().showError(QObject::tr("User Guide"), QObject::tr("%1: the user guide is not installed").arg(guide));
        return false;
    }
    // One viewer per window, raised again when it is asked for again.
    auto* viewer = window.findChild<GuideViewer*>("guideViewer");
    if (!viewer)
        viewer = new GuideViewer(&window);
    if (!viewer->showPage(guide)) {
        window.prompts().showError(QObject::tr("User Guide"), QObject::tr("%1: cannot be read").arg(guide));
        return false;
    }
    viewer->show();
    viewer->raise();
    viewer->activateWindow();
    return true;
}

} // namespace coart::ui
