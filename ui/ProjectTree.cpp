#include "ui/ProjectTree.h"

#include "ui/ProjectTreeModel.h"

#include <QContextMenuEvent>
#include <QHeaderView>
#include <QMenu>

namespace coart::ui {

ProjectTree::ProjectTree(QWidget* parent) : QTreeView(parent), model_(new ProjectTreeModel(this))
{
    setObjectName("projectTree");
    setModel(model_);
    header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::DoubleClicked);
    setSelectionMode(QAbstractItemView::SingleSelection);
    connect(selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this](const QModelIndex& current) { emit entitySelected(model_->entityAt(current)); });
    // New rows (a new character, a restored actor) show their children at once.
    connect(model_, &QAbstractItemModel::rowsInserted, this, [this](const QModelIndex& parent, int first, int last) {
        expand(parent);
        for (int r = first; r <= last; ++r)
            expandRecursively(model_->index(r, 0, parent));
    });
    connect(model_, &QAbstractItemModel::modelReset, this, &QTreeView::expandAll);
}

void ProjectTree::setDocument(ProjectDocument* document)
{
    model_->setDocument(document);
    expandAll();
}

std::optional<std::pair<db::EntityKind, long long>> ProjectTree::currentEntity() const
{
    return model_->entityAt(currentIndex());
}

void ProjectTree::select(db::EntityKind kind, long long id)
{
    const QModelIndex i = model_->indexOf(kind, id);
    if (!i.isValid())
        return;
    setCurrentIndex(i);
    scrollTo(i);
}

void ProjectTree::contextMenuEvent(QContextMenuEvent* event)
{
    const QModelIndex at = indexAt(event->pos());
    if (!model_->entityAt(at))
        return;
    setCurrentIndex(at);
    QMenu menu(this);
    menu.addActions(contextActions_);
    menu.exec(event->globalPos());
}

} // namespace coart::ui
