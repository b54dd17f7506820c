#include "db/Schema.h"

#include "db/Sqlite.h"

#include <array>
#include <string>

namespace coart::db {

namespace {

// Version 1: the first schema, exactly as first released (commit fd333fc). Frozen: never edit a version. Child tables carry ON DELETE CASCADE so deleting an actor, clip, model or
// character removes everything that belongs to it in the same transaction; references that are provenance
// only (a sample's source clip, a take's model) become NULL instead.
constexpr const char* kVersion1 = R"sql(
CREATE TABLE meta (key TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL) WITHOUT ROWID;
CREATE TABLE settings (key TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL) WITHOUT ROWID;
CREATE TABLE templates (
  id INTEGER PRIMARY KEY, name TEXT NOT NULL, json TEXT NOT NULL);
CREATE TABLE actors (
  id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, notes TEXT NOT NULL DEFAULT '', created_at TEXT NOT NULL);
CREATE TABLE sessions (
  id INTEGER PRIMARY KEY, actor_id INTEGER NOT NULL REFERENCES actors(id) ON DELETE CASCADE,
  name TEXT NOT NULL, created_at TEXT NOT NULL, UNIQUE (actor_id, name));
CREATE TABLE clips (
  id INTEGER PRIMARY KEY, session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
  name TEXT NOT NULL, gesture TEXT NOT NULL, source_file TEXT NOT NULL,
  frame_count INTEGER NOT NULL CHECK (frame_count >= 0), fps REAL NOT NULL CHECK (fps >= 0),
  width INTEGER NOT NULL CHECK (width >= 0), height INTEGER NOT NULL CHECK (height >= 0),
  media_bytes INTEGER NOT NULL, media_crc32 INTEGER NOT NULL, media BLOB NOT NULL, created_at TEXT NOT NULL,
  UNIQUE (session_id, name));
CREATE TABLE gesture_ranges (
  id INTEGER PRIMARY KEY, clip_id INTEGER NOT NULL REFERENCES clips(id) ON DELETE CASCADE,
  gesture TEXT NOT NULL, kind TEXT NOT NULL CHECK (kind IN ('auto', 'manual')),
  first_frame INTEGER NOT NULL, peak_frame INTEGER NOT NULL, UNIQUE (clip_id, gesture, kind));
CREATE TABLE models (
  id INTEGER PRIMARY KEY, actor_id INTEGER NOT NULL REFERENCES actors(id) ON DELETE CASCADE,
  name TEXT NOT NULL, basis TEXT NOT NULL, template_json TEXT NOT NULL, normalisation_json TEXT NOT NULL,
  training_json TEXT NOT NULL, report_json TEXT NOT NULL, created_at TEXT NOT NULL, UNIQUE (actor_id, name));
CREATE TABLE model_regions (
  id INTEGER PRIMARY KEY, model_id INTEGER NOT NULL REFERENCES models(id) ON DELETE CASCADE,
  idx INTEGER NOT NULL, region TEXT NOT NULL, basis TEXT NOT NULL, dimension INTEGER NOT NULL,
  components INTEGER NOT NULL, gate_threshold REAL NOT NULL, gate_mean REAL NOT NULL, gate_std REAL NOT NULL,
  neutral_mean BLOB NOT NULL, basis_b BLOB NOT NULL, back_m BLOB NOT NULL, gram BLOB NOT NULL,
  UNIQUE (model_id, idx));
CREATE TABLE model_entries (
  id INTEGER PRIMARY KEY, region_id INTEGER NOT NULL REFERENCES model_regions(id) ON DELETE CASCADE,
  idx INTEGER NOT NULL, name TEXT NOT NULL, muscles TEXT NOT NULL, phi BLOB NOT NULL, levels BLOB NOT NULL,
  UNIQUE (region_id, idx));
CREATE TABLE characters (
  id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, width INTEGER NOT NULL, height INTEGER NOT NULL,
  feather INTEGER NOT NULL, neutral BLOB NOT NULL, created_at TEXT NOT NULL);
CREATE TABLE character_regions (
  id INTEGER PRIMARY KEY, character_id INTEGER NOT NULL REFERENCES characters(id) ON DELETE CASCADE,
  idx INTEGER NOT NULL, name TEXT NOT NULL, x INTEGER NOT NULL, y INTEGER NOT NULL, w INTEGER NOT NULL,
  h INTEGER NOT NULL, mask BLOB NOT NULL, muscles TEXT NOT NULL, states TEXT NOT NULL, UNIQUE (character_id, idx));
CREATE TABLE state_samples (
  id INTEGER PRIMARY KEY, region_id INTEGER NOT NULL REFERENCES character_regions(id) ON DELETE CASCADE,
  muscle INTEGER NOT NULL, state INTEGER NOT NULL, image BLOB NOT NULL,
  source_kind TEXT NOT NULL CHECK (source_kind IN ('file', 'clip', 'generated')),
  source_file TEXT NOT NULL DEFAULT '', source_clip INTEGER REFERENCES clips(id) ON DELETE SET NULL,
  source_frame INTEGER NOT NULL DEFAULT 0, UNIQUE (region_id, muscle, state));
CREATE INDEX state_samples_clip ON state_samples(source_clip);
CREATE TABLE takes (
  id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE,
  model_id INTEGER REFERENCES models(id) ON DELETE SET NULL,
  character_id INTEGER REFERENCES characters(id) ON DELETE SET NULL,
  muscles INTEGER NOT NULL CHECK (muscles > 0), fps REAL NOT NULL, created_at TEXT NOT NULL);
CREATE INDEX takes_model ON takes(model_id);
CREATE INDEX takes_character ON takes(character_id);
CREATE TABLE take_frames (
  take_id INTEGER NOT NULL REFERENCES takes(id) ON DELETE CASCADE, frame INTEGER NOT NULL,
  time REAL NOT NULL, levels BLOB NOT NULL, PRIMARY KEY (take_id, frame)) WITHOUT ROWID;
)sql";

bool hasColumn(Connection& c, const std::string& table, const std::string& column)
{
    Statement s(c, "SELECT count(*) FROM pragma_table_info(?1) WHERE name = ?2");
    s.bind(1, table).bind(2, column);
    s.step();
    return s.getInt(0) > 0;
}

void runSql(Connection& c, const char* sql) { c.exec(sql); }

// Version 2: the signature norms of each model entry (LevelRule::Nearest) and the model's proposed template.
// They were first added to version 1 in place (commit 043dcab), so a file that says version 1 may have them
// already; this adds whichever is missing, and every version-2 file has the same columns.
void version2(Connection& c)
{
    if (!hasColumn(c, "models", "proposed_template_json"))
        c.exec("ALTER TABLE models ADD COLUMN proposed_template_json TEXT");
    if (!hasColumn(c, "model_entries", "norms"))
        c.exec("ALTER TABLE model_entries ADD COLUMN norms BLOB");
}

// Version 3: takes keep what analysis said beside the levels, so a take exports the same curves file as
// `coart analyze --out` (issue 14): whether the face was found, and per region its state (RegionState: entry,
// state, level, score, confidence, energy as a regions x 6 MatrixBlob). NULL for takes saved without them.
constexpr const char* kVersion3 = R"sql(
ALTER TABLE take_frames ADD COLUMN found INTEGER CHECK (found IN (0, 1));
ALTER TABLE take_frames ADD COLUMN regions BLOB;
)sql";

// Version 4: a session the studio's training wizard is still filling keeps the wizard's state (JSON: the source
// chosen, the long video being marked, the aligner) so an unfinished session is offered for resume (issue 15).
// NULL for sessions made by `coart train` and for finished wizard sessions.
constexpr const char* kVersion4 = R"sql(
ALTER TABLE sessions ADD COLUMN wizard_state TEXT;
)sql";

using Migration = void (*)(Connection&);

// Migration N takes a file from version N-1 to N. Append only: a released version is never edited (the
// fixtures of tests/data/schema/ and test_db's migration tests hold every version to that).
const std::array<Migration, 4> kMigrations = {
    [](Connection& c) { runSql(c, kVersion1); },
    version2,
    [](Connection& c) { runSql(c, kVersion3); },
    [](Connection& c) { runSql(c, kVersion4); },
};

} // namespace

int currentSchemaVersion() { return static_cast<int>(kMigrations.size()); }

void migrate(Connection& c, int from, int to)
{
    for (int v = from + 1; v <= to && v <= currentSchemaVersion(); ++v) {
        kMigrations[static_cast<std::size_t>(v - 1)](c);
        // A pragma takes no bound parameters; v is our own integer, never input.
        c.exec("PRAGMA user_version = " + std::to_string(v));
    }
}

} // namespace coart::db
