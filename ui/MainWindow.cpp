#include "ui/MainWindow.h"

#include "db/SqliteVersion.h"

#include <QAction>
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
