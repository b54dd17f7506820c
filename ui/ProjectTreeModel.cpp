#include "ui/ProjectTreeModel.h"

#include "db/Project.h"
#include "ui/Counted.h"
#include "ui/ProjectDocument.h"
#include "ui/commands/EntityCommands.h"

#include <algorithm>

namespace coart::ui {

struct ProjectTreeModel::Node {
    std::optional<db::EntityKind> kind; ///< nothing: a group heading (or the root)
    long long id = 0;                   ///< the row id, or the Group for a heading
    QString name, detail;
    Node* parent = nullptr;
    std::vector<std::unique_ptr<Node>> children;

    bool sameAs(const Node& o) const { return kind == o.kind && id == o.id; }
    int row() const
    {
        if (!parent)
            return 0;
        for (std::size_t i = 0; i < parent->children.size(); ++i)
            if (parent->children[i].get() == this)
                return static_cast<int>(i);
        return 0;
    }
};

namespace {

using Node = ProjectTreeModel::Node;

QString q(const std::string& s) { return QString::fromStdString(s); }

QString sizeText(long long bytes)
{
    return bytes >= 1 << 20 ? QObject::tr("%1 MB").arg(bytes / double(1 << 20), 0, 'f', 1)
                            : QObject::tr("%1 kB").arg((bytes + 1023) / 1024);
}

std::unique_ptr<Node> entity(db::EntityKind kind, long long id, const QString& name, const QString& detail)
{
    auto n = std::make_unique<Node>();
    n->kind = kind;
    n->id = id;
    n->name = name;
    n->detail = detail;
    return n;
}

std::vector<std::unique_ptr<Node>> actorNodes(const db::Project& p)
{
    std::vector<std::unique_ptr<Node>> out;
    for (const auto& a : p.actors().list()) {
        auto actor = entity(db::EntityKind::Actor, a.id, q(a.name), q(a.notes));
        for (const auto& m : p.models().list(a.id))
            actor->children.push_back(entity(db::EntityKind::Model, m.id, QObject::tr("model %1").arg(q(m.name)),
                                             QObject::tr("%1 regions, %2").arg(m.regions).arg(sizeText(m.bytes))));
        for (const auto& s : p.actors().sessions(a.id)) {
            auto session = entity(db::EntityKind::Session, s.id, QObject::tr("session %1").arg(q(s.name)), q(s.createdAt));
            for (const auto& c : p.clips().list(s.id))
                session->children.push_back(entity(db::EntityKind::Clip, c.id, q(c.name),
                                                   QObject::tr("%1, %2 frames, %3x%4, %5")
                                                       .arg(q(c.gesture))
                                                       .arg(c.video.frameCount)
                                                       .arg(c.video.size.width)
                                                       .arg(c.video.size.height)
                                                       .arg(sizeText(c.mediaBytes))));
            actor->children.push_back(std::move(session));
        }
        out.push_back(std::move(actor));
    }
    return out;
}

std::vector<std::unique_ptr<Node>> characterNodes(const db::Project& p)
{
    std::vector<std::unique_ptr<Node>> out;
    for (const auto& c : p.characters().list())
        out.push_back(entity(db::EntityKind::Character, c.id, q(c.name),
                             QObject::tr("%1x%2, %3 regions, %4 states, %5")
                                 .arg(c.size.width)
                                 .arg(c.size.height)
                                 .arg(c.regions)
                                 .arg(c.samples)
                                 .arg(sizeText(c.bytes))));
    return out;
}

std::vector<std::unique_ptr<Node>> takeNodes(const db::Project& p)
{
    std::vector<std::unique_ptr<Node>> out;
    for (const auto& t : p.takes().list())
        out.push_back(entity(db::EntityKind::Take, t.id, q(t.name),
                             QObject::tr("%1 frames, %2 s").arg(t.frames).arg(t.duration, 0, 'f', 1)));
    return out;
}

ProjectTreeModel::Group groupOf(db::EntityKind kind)
{
    switch (kind) {
    case db::EntityKind::Character: return ProjectTreeModel::Group::Characters;
    case db::EntityKind::Take: return ProjectTreeModel::Group::Takes;
    default: return ProjectTreeModel::Group::Actors;
    }
}

/// What a heading shows: "Actors" with "2 actors".
void labelGroup(Node& n, ProjectTreeModel::Group g)
{
    const int count = static_cast<int>(n.children.size());
    switch (g) {
    case ProjectTreeModel::Group::Actors:
        n.name = QObject::tr("Actors");
        n.detail = counted(count, QObject::tr("%1 actor"), QObject::tr("%1 actors"));
        break;
    case ProjectTreeModel::Group::Characters:
        n.name = QObject::tr("Characters");
        n.detail = counted(count, QObject::tr("%1 character"), QObject::tr("%1 characters"));
        break;
    case ProjectTreeModel::Group::Takes:
        n.name = QObject::tr("Takes");
        n.detail = counted(count, QObject::tr("%1 take"), QObject::tr("%1 takes"));
        break;
    }
}

} // namespace

ProjectTreeModel::ProjectTreeModel(QObject* parent) : QAbstractItemModel(parent), root_(std::make_unique<Node>()) {}

ProjectTreeModel::~ProjectTreeModel() = default;

void ProjectTreeModel::setDocument(ProjectDocument* document)
{
    if (document_)
        disconnect(document_, nullptr, this, nullptr);
    beginResetModel();
    document_ = document;
    root_->children.clear();
    if (document_)
        for (Group g : {Group::Actors, Group::Characters, Group::Takes}) {
            auto heading = std::make_unique<Node>();
            heading->id = static_cast<long long>(g);
            heading->parent = root_.get();
            labelGroup(*heading, g);
            root_->children.push_back(std::move(heading));
        }
    endResetModel();
    if (!document_)
        return;
    syncAll();
    const auto onEntity = [this](db::EntityKind kind, long long) { syncGroup(groupOf(kind)); };
    connect(document_, &ProjectDocument::added, this, onEntity);
    connect(document_, &ProjectDocument::removed, this, onEntity);
    connect(document_, &ProjectDocument::renamed, this, onEntity);
    // A character's edits change its summary (states, bytes).
    connect(document_, &ProjectDocument::characterChanged, this, [this] { syncGroup(Group::Characters); });
    connect(document_, &ProjectDocument::reset, this, &ProjectTreeModel::syncAll);
}

void ProjectTreeModel::syncAll()
{
    for (Group g : {Group::Actors, Group::Characters, Group::Takes})
        syncGroup(g);
}

void ProjectTreeModel::syncGroup(Group group)
{
    if (!document_)
        return;
    const db::Project& p = document_->project();
    Node* heading = root_->children[static_cast<std::size_t>(group)].get();
    switch (group) {
    case Group::Actors: sync(heading, actorNodes(p)); break;
    case Group::Characters: sync(heading, characterNodes(p)); break;
    case Group::Takes: sync(heading, takeNodes(p)); break;
    }
    labelGroup(*heading, group);
    const QModelIndex i = indexOfNode(heading);
    emit dataChanged(i.siblingAtColumn(0), i.siblingAtColumn(1));
}

void ProjectTreeModel::sync(Node* parent, std::vector<std::unique_ptr<Node>> wanted)
{
    const QModelIndex parentIndex = indexOfNode(parent);
    // Rows that are no longer wanted go first …
    for (int i = static_cast<int>(parent->children.size()) - 1; i >= 0; --i) {
        const Node& have = *parent->children[static_cast<std::size_t>(i)];
        const bool keep = std::any_of(wanted.begin(), wanted.end(), [&](const auto& w) { return w->sameAs(have); });
        if (!keep) {
            beginRemoveRows(parentIndex, i, i);
            parent->children.erase(parent->children.begin() + i);
            endRemoveRows();
        }
    }
    // … then each wanted row is updated in place, moved where it belongs, or inserted.
    for (std::size_t i = 0; i < wanted.size(); ++i) {
        auto& want = wanted[i];
        auto it = std::find_if(parent->children.begin() + static_cast<long>(i), parent->children.end(),
                               [&](const auto& h) { return h->sameAs(*want); });
        if (it == parent->children.end()) {
            beginInsertRows(parentIndex, int(i), int(i));
            want->parent = parent;
            std::vector<std::unique_ptr<Node>> grandChildren = std::move(want->children);
            Node* added = want.get();
            parent->children.insert(parent->children.begin() + static_cast<long>(i), std::move(want));
            endInsertRows();
            sync(added, std::move(grandChildren));
            continue;
        }
        const int from = static_cast<int>(it - parent->children.begin());
        if (from != int(i)) {
            beginMoveRows(parentIndex, from, from, parentIndex, int(i));
            auto moved = std::move(*it);
            parent->children.erase(it);
            parent->children.insert(parent->children.begin() + static_cast<long>(i), std::move(moved));
            endMoveRows();
        }
        Node* have = parent->children[i].get();
        if (have->name != want->name || have->detail != want->detail) {
            have->name = want->name;
            have->detail = want->detail;
            const QModelIndex at = index(int(i), 0, parentIndex);
            emit dataChanged(at, at.siblingAtColumn(1));
        }
        sync(have, std::move(want->children));
    }
}

QModelIndex ProjectTreeModel::groupIndex(Group group) const
{
    if (root_->children.empty())
        return {};
    return index(static_cast<int>(group), 0);
}

QModelIndex ProjectTreeModel::indexOf(db::EntityKind kind, long long id) const
{
    std::vector<const Node*> stack{root_.get()};
    while (!stack.empty()) {
        const Node* n = stack.back();
        stack.pop_back();
        if (n->kind == kind && n->id == id)
            return indexOfNode(n);
        for (const auto& c : n->children)
            stack.push_back(c.get());
    }
    return {};
}

std::optional<std::pair<db::EntityKind, long long>> ProjectTreeModel::entityAt(const QModelIndex& index) const
{
    const Node* n = nodeOf(index);
    if (!n || !n->kind)
        return std::nullopt;
    return std::pair(*n->kind, n->id);
}

QStringList ProjectTreeModel::childNames(const QModelIndex& parent) const
{
    QStringList names;
    for (int i = 0; i < rowCount(parent); ++i)
        names << index(i, 0, parent).data().toString();
    return names;
}

ProjectTreeModel::Node* ProjectTreeModel::nodeOf(const QModelIndex& index) const
{
    return index.isValid() ? static_cast<Node*>(index.internalPointer()) : root_.get();
}

QModelIndex ProjectTreeModel::indexOfNode(const Node* node) const
{
    if (!node || node == root_.get())
        return {};
    return createIndex(node->row(), 0, const_cast<Node*>(node));
}

QModelIndex ProjectTreeModel::index(int row, int column, const QModelIndex& parent) const
{
    const Node* p = nodeOf(parent);
    if (row < 0 || column < 0 || column > 1 || row >= static_cast<int>(p->children.size()))
        return {};
    return createIndex(row, column, p->children[static_cast<std::size_t>(row)].get());
}

QModelIndex ProjectTreeModel::parent(const QModelIndex& child) const
{
    const Node* n = nodeOf(child);
    return n == root_.get() ? QModelIndex() : indexOfNode(n->parent);
}

int ProjectTreeModel::rowCount(const QModelIndex& parent) const
{
    if (parent.column() > 0)
        return 0;
    return static_cast<int>(nodeOf(parent)->children.size());
}

int ProjectTreeModel::columnCount(const QModelIndex&) const { return 2; }

QVariant ProjectTreeModel::data(const QModelIndex& index, int role) const
{
    const Node* n = nodeOf(index);
    if (!index.isValid())
        return {};
    switch (role) {
    case Qt::DisplayRole: return index.column() == 0 ? n->name : n->detail;
    case Qt::EditRole: {
        if (index.column() != 0 || !n->kind || !document_)
            return n->name;
        return q(db::entityName(document_->project(), *n->kind, n->id));
    }
    case KindRole: return n->kind ? QVariant(static_cast<int>(*n->kind)) : QVariant();
    case IdRole: return n->id;
    default: return {};
    }
}

bool ProjectTreeModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    const auto e = entityAt(index);
    if (role != Qt::EditRole || !e || !document_ || index.column() != 0)
        return false;
    const std::string name = value.toString().trimmed().toStdString();
    if (name == db::entityName(document_->project(), e->first, e->second))
        return false;
    return document_->push(new RenameEntityCommand(*document_, e->first, e->second, name));
}

Qt::ItemFlags ProjectTreeModel::flags(const QModelIndex& index) const
{
    Qt::ItemFlags f = QAbstractItemModel::flags(index);
    if (entityAt(index) && index.column() == 0 && document_ && !document_->isReadOnly())
        f |= Qt::ItemIsEditable;
    return f;
}

QVariant ProjectTreeModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    return section == 0 ? tr("Project") : tr("Details");
}

} // namespace coart::ui
