#pragma once
// ProjectTreeModel — what the open project holds, as a Qt item model for the studio's project tree: actors (each
// with its trained models and its training sessions' clips), characters and takes. It mirrors the document: on
// each of its change signals it brings only the affected group up to date (rows inserted, removed or changed in
// place, so selection and expansion survive), never rebuilding the tree. Renaming an item (editing its name)
// pushes a RenameEntityCommand; the model itself never writes the project.
#include "db/ProjectEntities.h"

#include <QAbstractItemModel>

#include <memory>
#include <optional>
#include <vector>

namespace coart::ui {

class ProjectDocument;

class ProjectTreeModel : public QAbstractItemModel {
    Q_OBJECT
public:
    enum Role { KindRole = Qt::UserRole + 1, IdRole };
    enum class Group { Actors, Characters, Takes };

    explicit ProjectTreeModel(QObject* parent = nullptr);
    ~ProjectTreeModel() override;

    /// Mirrors `document` (null: empty).
    void setDocument(ProjectDocument* document);

    QModelIndex groupIndex(Group group) const;
    /// The index of an entity, invalid when the tree does not show it.
    QModelIndex indexOf(db::EntityKind kind, long long id) const;
    /// The entity an index shows; nothing for a group heading.
    std::optional<std::pair<db::EntityKind, long long>> entityAt(const QModelIndex& index) const;
    /// The names (column 0) of the children of `parent`.
    QStringList childNames(const QModelIndex& parent) const;

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    struct Node;

private:
    void syncAll();
    void syncGroup(Group group);
    void sync(Node* parent, std::vector<std::unique_ptr<Node>> wanted);
    QModelIndex indexOfNode(const Node* node) const;
    Node* nodeOf(const QModelIndex& index) const;

    ProjectDocument* document_ = nullptr;
    std::unique_ptr<Node> root_;
};

} // namespace coart::ui
