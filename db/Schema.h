#pragma once
// The project file's schema and its forward migrations (docs/project-format.md).
//
// `PRAGMA application_id` marks a file as a CoArt project; `PRAGMA user_version` is its schema version. Each
// migration takes a file from version N-1 to N; opening an older file runs the missing ones in one transaction
// (on an in-memory copy when it is opened read-only), a newer file is refused. To change the schema: append a
// migration to the list in Schema.cpp, never edit one, and commit a fixture of the new version
// (tests/data/schema/README.md): test_schema holds every released version to this.
namespace coart::db {

class Connection;

/// "CoAr" — written to the SQLite header by Project::create.
constexpr int kApplicationId = 0x436F4172;

/// The schema version this build writes (the number of migrations).
int currentSchemaVersion();

/// Applies migrations `from`+1 .. `to` inside the caller's transaction and sets user_version to `to`.
void migrate(Connection& c, int from, int to = currentSchemaVersion());

} // namespace coart::db
