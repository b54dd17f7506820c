#include "ui/MainWindow.h"

#include "db/ActorStore.h"
#include "db/CharacterStore.h"
#include "db/Project.h"
#include "db/SqliteVersion.h"

#include <QAction>
#include <QFileInfo>
#include <QApplication>
#include <QHeaderView>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QTreeWidget>

namespace coart::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setWindowTitle(tr("CoArt Studio"));
    templateView_ = new QTreeWidget(this);
    templateView_->setObjectName("templateView");
    templateView_->setHeaderLabels({tr("Region / muscle"), tr("Effect")});
    templateView_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    setCentralWidget(templateView_);

    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* quit = file->addAction(tr("&Quit"), qApp, &QApplication::quit);
    quit->setShortcut(QKeySequence::Quit);
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About"), this, [this] {
        QMessageBox::about(this, tr("About CoArt Studio"),
                           tr("CoArt Studio — co-articulation region analysis for control of 2D characters.\n"
                              "SQLite %1, Qt %2")
                               .arg(QString::fromStdString(db::sqliteVersion()), qVersion()));
    });
    setTemplate(defaultTemplate());
    resize(720, 520);
}

bool MainWindow::openProject(const QString& path)
{
    try {
        const db::Project project = db::Project::open(path.toStdString(), db::Project::Access::ReadOnly);
        setTemplate(project.faceTemplate());
        setWindowTitle(tr("CoArt Studio — %1").arg(QFileInfo(path).fileName()));
        statusBar()->showMessage(tr("%1: %2 actors, %3 characters")
                                     .arg(path)
                                     .arg(project.actors().list().size())
                                     .arg(project.characters().list().size()));
        return true;
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Cannot open project"), QString::fromStdString(e.what()));
        return false;
    }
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

} // namespace coart::ui
