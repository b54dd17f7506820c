#pragma once
// ProjectEntities — what the studio's project tree can rename and delete, by kind and row id: actors, their
// training sessions and clips, trained models, characters and takes. Deleting is undoable: removeEntity() takes
// a snapshot of every row the entity owns (the rows ON DELETE CASCADE would remove, found from the schema's own
// foreign keys, so a table added later is covered) and of the references ON DELETE SET NULL clears (a sample's
// source clip, a take's model or character); restoreEntity() puts all of it back with the same ids, so undo
// commands that refer to those ids stay valid. Each call is one transaction.
#include "db/Project.h"

#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace coart::db {

enum class EntityKind { Actor, Session, Clip, Model, Character, Take };

/// "actor", "session", "clip", "model", "character", "take".
const char* entityKindName(EntityKind kind);

/// The entity's name; coart::Error naming the project when there is no such row.
std::string entityName(const Project& project, EntityKind kind, long long id);

/// Renames the entity. Names are unique where the schema says so (an actor's, a character's, a take's; a
/// model's within its actor; a clip's within its session): a taken or empty name is refused naming both.
void renameEntity(Project& project, EntityKind kind, long long id, const std::string& name);

/// Every row an entity owns, as removeEntity() found it (opaque outside db/).
struct EntitySnapshot {
    using Value = std::variant<std::monostate, long long, double, std::string, std::vector<std::uint8_t>>;
    struct Rows {
        std::string table;
        std::vector<std::string> columns;
        std::vector<std::vector<Value>> rows;
    };
    struct Reference { ///< a column that ON DELETE SET NULL cleared
        std::string table, column;
        long long rowid = 0;
        long long value = 0;
    };
    EntityKind kind = EntityKind::Actor;
    long long id = 0;
    std::string name;
    std::vector<Rows> tables;            ///< parents before children
    std::vector<Reference> references;
    long long bytes() const;             ///< the size of what the snapshot holds (blobs and text)
};

/// Deletes the entity and everything it owns; returns what restoreEntity() needs to undo it.
EntitySnapshot removeEntity(Project& project, EntityKind kind, long long id);
/// The rows removeEntity would take, without removing them: the state to put back after a step that rewrites the
/// entity in place (a model trained again under its name keeps its id and every take's reference to it).
EntitySnapshot snapshotEntity(const Project& project, EntityKind kind, long long id);
/// Restores a removed entity with its ids (fails, changing nothing, when a row of those ids exists again).
void restoreEntity(Project& project, const EntitySnapshot& snapshot);

} // namespace coart::db
