#include "db/ProjectEntities.h"

#include "core/Error.h"
#include "db/Sqlite.h"

#include <sqlite3.h>

#include <map>

namespace coart::db {

namespace {

const char* tableOf(EntityKind kind)
{
    switch (kind) {
    case EntityKind::Actor: return "actors";
    case EntityKind::Session: return "sessions";
    case EntityKind::Clip: return "clips";
    case EntityKind::Model: return "models";
    case EntityKind::Character: return "characters";
    case EntityKind::Take: return "takes";
    }
    return "actors";
}

/// The scope a name must be unique in: the parent column, or null for a name unique in its whole table.
const char* nameScopeOf(EntityKind kind)
{
    switch (kind) {
    case EntityKind::Session: return "actor_id";
    case EntityKind::Clip: return "session_id";
    case EntityKind::Model: return "actor_id";
    default: return nullptr;
    }
}

struct ForeignKey {
    std::string child, column, onDelete;
};

/// parent table → the foreign keys that point at it (read from the schema, so new tables are covered).
std::map<std::string, std::vector<ForeignKey>> foreignKeys(Connection& c)
{
    std::map<std::string, std::vector<ForeignKey>> out;
    Statement tables(c, "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE 'sqlite_%'");
    while (tables.step()) {
        const std::string child = tables.getText(0);
        // A pragma takes no bound parameters; the table name comes from sqlite_schema, quoted.
        Statement fk(c, "SELECT \"table\", \"from\", on_delete FROM pragma_foreign_key_list('" + child + "')");
        while (fk.step())
            out[fk.getText(0)].push_back({child, fk.getText(1), fk.getText(2)});
    }
    return out;
}

EntitySnapshot::Value columnValue(sqlite3_stmt* s, int col)
{
    switch (sqlite3_column_type(s, col)) {
    case SQLITE_INTEGER: return static_cast<long long>(sqlite3_column_int64(s, col));
    case SQLITE_FLOAT: return sqlite3_column_double(s, col);
    case SQLITE_TEXT: return std::string(reinterpret_cast<const char*>(sqlite3_column_text(s, col)),
                                         static_cast<std::size_t>(sqlite3_column_bytes(s, col)));
    case SQLITE_BLOB: {
        const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(s, col));
        return std::vector<std::uint8_t>(p, p + sqlite3_column_bytes(s, col));
    }
    default: return std::monostate{};
    }
}

class Snapshotter {
public:
    Snapshotter(Connection& c, EntitySnapshot& out) : c_(c), out_(out), keys_(foreignKeys(c)) {}

    /// Captures the rows of `table` where `column` = `value`, then what they own, depth first.
    void capture(const std::string& table, const std::string& column, long long value)
    {
        sqlite3_stmt* raw = nullptr;
        const std::string sql = "SELECT * FROM \"" + table + "\" WHERE \"" + column + "\" = ?1";
        c_.check(sqlite3_prepare_v2(c_.handle(), sql.c_str(), -1, &raw, nullptr), "reading " + table);
        std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> s(raw, sqlite3_finalize);
        sqlite3_bind_int64(raw, 1, value);
        EntitySnapshot::Rows rows;
        rows.table = table;
        const int n = sqlite3_column_count(raw);
        int idCol = -1;
        for (int i = 0; i < n; ++i) {
            rows.columns.emplace_back(sqlite3_column_name(raw, i));
            if (rows.columns.back() == "id")
                idCol = i;
        }
        std::vector<long long> ids;
        int rc = 0;
        while ((rc = sqlite3_step(raw)) == SQLITE_ROW) {
            std::vector<EntitySnapshot::Value> row;
            for (int i = 0; i < n; ++i)
                row.push_back(columnValue(raw, i));
            if (idCol >= 0)
                ids.push_back(sqlite3_column_int64(raw, idCol));
            rows.rows.push_back(std::move(row));
        }
        c_.check(rc, "reading " + table);
        if (rows.rows.empty())
            return;
        out_.tables.push_back(std::move(rows));
        const auto children = keys_.find(table);
        if (children == keys_.end())
            return;
        for (long long id : ids)
            for (const ForeignKey& fk : children->second) {
                if (fk.onDelete == "CASCADE")
                    capture(fk.child, fk.column, id);
                else if (fk.onDelete == "SET NULL")
                    captureReferences(fk, id);
            }
    }

private:
    void captureReferences(const ForeignKey& fk, long long id)
    {
        Statement s(c_, "SELECT rowid FROM \"" + fk.child + "\" WHERE \"" + fk.column + "\" = ?1");
        s.bind(1, id);
        while (s.step())
            out_.references.push_back({fk.child, fk.column, s.getInt(0), id});
    }

    Connection& c_;
    EntitySnapshot& out_;
    std::map<std::string, std::vector<ForeignKey>> keys_;
};

void bindValue(Statement& s, int i, const EntitySnapshot::Value& v)
{
    std::visit(
        [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, std::monostate>)
                s.bindNull(i);
            else if constexpr (std::is_same_v<T, std::vector<std::uint8_t>>)
                s.bindBlob(i, x);
            else
                s.bind(i, x);
        },
        v);
}

} // namespace

const char* entityKindName(EntityKind kind)
{
    switch (kind) {
    case EntityKind::Actor: return "actor";
    case EntityKind::Session: return "session";
    case EntityKind::Clip: return "clip";
    case EntityKind::Model: return "model";
    case EntityKind::Character: return "character";
    case EntityKind::Take: return "take";
    }
    return "actor";
}

std::string entityName(const Project& project, EntityKind kind, long long id)
{
    Connection& c = project.connection();
    Statement s(c, std::string("SELECT name FROM ") + tableOf(kind) + " WHERE id = ?1");
    s.bind(1, id);
    if (!s.step())
        throw Error(c.name() + ": no " + entityKindName(kind) + " #" + std::to_string(id));
    return s.getText(0);
}

void renameEntity(Project& project, EntityKind kind, long long id, const std::string& name)
{
    Connection& c = project.connection();
    const std::string old = entityName(project, kind, id);
    const std::string what = c.name() + ": cannot rename " + entityKindName(kind) + " \"" + old + "\"";
    if (name.empty())
        throw Error(what + ": the new name is empty");
    if (name == old)
        return;
    const std::string table = tableOf(kind);
    const char* scope = nameScopeOf(kind);
    Transaction t(c);
    Statement taken(c, "SELECT count(*) FROM " + table + " WHERE name = ?1 AND id <> ?2" +
                           (scope ? std::string(" AND ") + scope + " = (SELECT " + scope + " FROM " + table +
                                        " WHERE id = ?2)"
                                  : std::string()));
    taken.bind(1, name).bind(2, id).step();
    if (taken.getInt(0) > 0)
        throw Error(what + " to \"" + name + "\": that name is taken");
    Statement(c, "UPDATE " + table + " SET name = ?1 WHERE id = ?2").bind(1, name).bind(2, id).run();
    t.commit();
}

long long EntitySnapshot::bytes() const
{
    long long n = 0;
    for (const auto& t : tables)
        for (const auto& row : t.rows)
            for (const auto& v : row) {
                if (const auto* s = std::get_if<std::string>(&v))
                    n += static_cast<long long>(s->size());
                else if (const auto* b = std::get_if<std::vector<std::uint8_t>>(&v))
                    n += static_cast<long long>(b->size());
                else
                    n += 8;
            }
    return n;
}

EntitySnapshot snapshotEntity(const Project& project, EntityKind kind, long long id)
{
    EntitySnapshot snap;
    snap.kind = kind;
    snap.id = id;
    snap.name = entityName(project, kind, id);
    Snapshotter(project.connection(), snap).capture(tableOf(kind), "id", id);
    return snap;
}

EntitySnapshot removeEntity(Project& project, EntityKind kind, long long id)
{
    Connection& c = project.connection();
    Transaction t(c);
    EntitySnapshot snap = snapshotEntity(project, kind, id);
    Statement(c, std::string("DELETE FROM ") + tableOf(kind) + " WHERE id = ?1").bind(1, id).run();
    t.commit();
    return snap;
}

void restoreEntity(Project& project, const EntitySnapshot& snap)
{
    Connection& c = project.connection();
    Transaction t(c);
    for (const auto& rows : snap.tables) {
        std::string cols, params;
        for (std::size_t i = 0; i < rows.columns.size(); ++i) {
            cols += (i ? ", \"" : "\"") + rows.columns[i] + "\"";
            params += (i ? ", ?" : "?") + std::to_string(i + 1);
        }
        Statement ins(c, "INSERT INTO \"" + rows.table + "\" (" + cols + ") VALUES (" + params + ")");
        for (const auto& row : rows.rows) {
            ins.reset();
            for (std::size_t i = 0; i < row.size(); ++i)
                bindValue(ins, static_cast<int>(i) + 1, row[i]);
            ins.run();
        }
    }
    for (const auto& r : snap.references) {
        Statement up(c, "UPDATE \"" + r.table + "\" SET \"" + r.column + "\" = ?1 WHERE rowid = ?2 AND \"" + r.column +
                            "\" IS NULL");
        up.bind(1, r.value).bind(2, r.rowid).run();
    }
    t.commit();
}

} // namespace coart::db
