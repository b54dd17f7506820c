#include "db/ActorStore.h"

#include "core/Error.h"
#include "db/Sqlite.h"

namespace coart::db {

namespace {

constexpr const char* kActorColumns = "SELECT id, name, notes, created_at FROM actors ";
constexpr const char* kSessionColumns = "SELECT id, actor_id, name, created_at FROM sessions ";

Actor actorRow(const Statement& s) { return {s.getInt(0), s.getText(1), s.getText(2), s.getText(3)}; }
Session sessionRow(const Statement& s) { return {s.getInt(0), s.getInt(1), s.getText(2), s.getText(3)}; }

void requireName(const Connection& c, const std::string& what, const std::string& name)
{
    if (name.empty())
        throw Error(c.name() + ": " + what + " name must not be empty");
}

} // namespace

long long ActorStore::add(const std::string& name, const std::string& notes)
{
    requireName(c_, "an actor", name);
    Transaction t(c_);
    if (find(name))
        throw Error(c_.name() + ": an actor named \"" + name + "\" already exists");
    Statement s(c_, "INSERT INTO actors (name, notes, created_at) VALUES (?1, ?2, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))");
    s.bind(1, name).bind(2, notes).run();
    const long long id = c_.lastInsertId();
    t.commit();
    return id;
}

std::vector<Actor> ActorStore::list() const
{
    Statement s(c_, std::string(kActorColumns) + "ORDER BY name");
    return collect(s, actorRow);
}

std::optional<Actor> ActorStore::find(const std::string& name) const
{
    Statement s(c_, std::string(kActorColumns) + "WHERE name = ?1");
    s.bind(1, name);
    return first(s, actorRow);
}

Actor ActorStore::get(long long id) const
{
    Statement s(c_, std::string(kActorColumns) + "WHERE id = ?1");
    s.bind(1, id);
    if (!s.step())
        throw Error(c_.name() + ": no actor #" + std::to_string(id));
    return actorRow(s);
}

void ActorStore::rename(long long id, const std::string& name)
{
    requireName(c_, "an actor", name);
    Transaction t(c_);
    const Actor a = get(id);
    const auto other = find(name);
    if (other && other->id != id)
        throw Error(c_.name() + ": an actor named \"" + name + "\" already exists");
    Statement(c_, "UPDATE actors SET name = ?1 WHERE id = ?2").bind(1, name).bind(2, a.id).run();
    t.commit();
}

void ActorStore::setNotes(long long id, const std::string& notes)
{
    Transaction t(c_);
    get(id);
    Statement(c_, "UPDATE actors SET notes = ?1 WHERE id = ?2").bind(1, notes).bind(2, id).run();
    t.commit();
}

void ActorStore::remove(long long id)
{
    Transaction t(c_);
    get(id);
    Statement(c_, "DELETE FROM actors WHERE id = ?1").bind(1, id).run();
    t.commit();
}

long long ActorStore::addSession(long long actor, const std::string& name)
{
    requireName(c_, "a session", name);
    Transaction t(c_);
    const Actor a = get(actor);
    if (findSession(actor, name))
        throw Error(c_.name() + ": actor \"" + a.name + "\" already has a session \"" + name + "\"");
    Statement s(c_, "INSERT INTO sessions (actor_id, name, created_at) VALUES (?1, ?2, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))");
    s.bind(1, actor).bind(2, name).run();
    const long long id = c_.lastInsertId();
    t.commit();
    return id;
}

std::vector<Session> ActorStore::sessions(long long actor) const
{
    Statement s(c_, std::string(kSessionColumns) + "WHERE actor_id = ?1 ORDER BY id");
    s.bind(1, actor);
    return collect(s, sessionRow);
}

std::optional<Session> ActorStore::findSession(long long actor, const std::string& name) const
{
    Statement s(c_, std::string(kSessionColumns) + "WHERE actor_id = ?1 AND name = ?2");
    s.bind(1, actor).bind(2, name);
    return first(s, sessionRow);
}

Session ActorStore::getSession(long long id) const
{
    Statement s(c_, std::string(kSessionColumns) + "WHERE id = ?1");
    s.bind(1, id);
    if (!s.step())
        throw Error(c_.name() + ": no session #" + std::to_string(id));
    return sessionRow(s);
}

void ActorStore::removeSession(long long id)
{
    Transaction t(c_);
    getSession(id);
    Statement(c_, "DELETE FROM sessions WHERE id = ?1").bind(1, id).run();
    t.commit();
}

} // namespace coart::db
