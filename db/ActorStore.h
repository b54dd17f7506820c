#pragma once
// ActorStore — the actors of a project and their training sessions (a session groups the clips recorded in one
// sitting: a neutral clip and one bounded-gesture clip per gesture). Each mutating call is one transaction.
#include <optional>
#include <string>
#include <vector>

namespace coart::db {

class Connection;

struct Actor {
    long long id = 0;
    std::string name;
    std::string notes;
    std::string createdAt; ///< ISO 8601, UTC
};

struct Session {
    long long id = 0;
    long long actor = 0;
    std::string name;
    std::string createdAt;
};

class ActorStore {
public:
    explicit ActorStore(Connection& c) : c_(c) {}

    /// Throws coart::Error when the name is empty or already taken.
    long long add(const std::string& name, const std::string& notes = {});
    std::vector<Actor> list() const;
    std::optional<Actor> find(const std::string& name) const;
    Actor get(long long id) const; ///< throws coart::Error when there is no such actor
    void rename(long long id, const std::string& name);
    void setNotes(long long id, const std::string& notes);
    /// Deletes the actor with its sessions, clips and trained models.
    void remove(long long id);

    long long addSession(long long actor, const std::string& name);
    std::vector<Session> sessions(long long actor) const;
    std::optional<Session> findSession(long long actor, const std::string& name) const;
    Session getSession(long long id) const;
    /// Deletes the session with its clips.
    void removeSession(long long id);

private:
    Connection& c_;
};

} // namespace coart::db
