#pragma once
// ProjectTree — the studio's project dock: a tree view over ProjectTreeModel (actors with their models, sessions
// and clips; characters; takes). Selecting an entity tells the window which editor to open; F2 or a double
// click renames it in place, and its context menu offers the window's Rename and Delete actions.
#include "db/ProjectEntities.h"

#include <QTreeView>

#include <optional>
#include <utility>

namespace coart::ui {

class ProjectDocument;
class ProjectTreeModel;

class ProjectTree : public QTreeView {
    Q_OBJECT
public:
    explicit ProjectTree(QWidget* parent = nullptr);

    /// Shows `document` (null: nothing open).
    void setDocument(ProjectDocument* document);
    ProjectTreeModel* treeModel() const { return model_; }

    /// The selected entity, if the selection is one.
    std::optional<std::pair<db::EntityKind, long long>> currentEntity() const;
    /// Selects (and scrolls to) an entity.
    void select(db::EntityKind kind, long long id);
    /// Actions the context menu shows (the window's Rename and Delete).
    void setContextActions(const QList<QAction*>& actions) { contextActions_ = actions; }

signals:
    /// The selection moved to an entity (or to nothing, `kind` unset).
    void entitySelected(std::optional<std::pair<coart::db::EntityKind, long long>> entity);

protected:
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    ProjectTreeModel* model_;
    QList<QAction*> contextActions_;
};

} // namespace coart::ui
