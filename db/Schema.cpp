#include "db/Schema.h"

#include "core/Error.h"
#include "core/io/Base64.h"
#include "db/Sqlite.h"

#include <nlohmann/json.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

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

// Version 5: one codec per type (issue 17). A model is the JSON document and the named blobs of
// db/ActorModelCodec.h, a character those of core/render/CharacterCodec.h — the same an actor pack and a
// character pack hold — in `models.document` + `model_blobs` and `characters.document` + `character_blobs`,
// instead of columns and rows per region, entry and sample that mapped every field a second time; the neutral
// reference face, a base64 PNG inside normalisation_json, becomes a blob of its own. Every model and character is
// converted here, field by field from the version-4 columns (this code is frozen with the version: it never uses
// the codecs, which may change). A sample's clip becomes a plain id in its provenance, read as 0 once the clip is
// gone (it was ON DELETE SET NULL).
constexpr const char* kVersion5 = R"sql(
CREATE TABLE model_blobs (
  model_id INTEGER NOT NULL REFERENCES models(id) ON DELETE CASCADE, name TEXT NOT NULL, data BLOB NOT NULL,
  PRIMARY KEY (model_id, name)) WITHOUT ROWID;
ALTER TABLE models ADD COLUMN document TEXT NOT NULL DEFAULT '{}';
CREATE TABLE character_blobs (
  character_id INTEGER NOT NULL REFERENCES characters(id) ON DELETE CASCADE, name TEXT NOT NULL,
  data BLOB NOT NULL, PRIMARY KEY (character_id, name)) WITHOUT ROWID;
ALTER TABLE characters ADD COLUMN document TEXT NOT NULL DEFAULT '{}';
)sql";

constexpr const char* kVersion5Drop = R"sql(
DROP TABLE model_entries;
DROP TABLE model_regions;
ALTER TABLE models DROP COLUMN basis;
ALTER TABLE models DROP COLUMN template_json;
ALTER TABLE models DROP COLUMN normalisation_json;
ALTER TABLE models DROP COLUMN training_json;
ALTER TABLE models DROP COLUMN report_json;
ALTER TABLE models DROP COLUMN proposed_template_json;
DROP TABLE state_samples;
DROP TABLE character_regions;
ALTER TABLE characters DROP COLUMN width;
ALTER TABLE characters DROP COLUMN height;
ALTER TABLE characters DROP COLUMN feather;
ALTER TABLE characters DROP COLUMN neutral;
)sql";

// Writes every model's document and blobs from the version-4 columns and rows.
void convertModelsToDocuments(Connection& c)
{
    using nlohmann::json;
    // The models are read first: the loop below updates their rows, which a running scan must not see.
    struct Row {
        long long id;
        std::string name, basis, templateJson, normalisationJson, trainingJson, reportJson;
        std::optional<std::string> proposedJson;
    };
    std::vector<Row> rows;
    {
        Statement models(c, "SELECT id, name, basis, template_json, normalisation_json, training_json, report_json, "
                            "proposed_template_json FROM models ORDER BY id");
        while (models.step())
            rows.push_back({models.getInt(0), models.getText(1), models.getText(2), models.getText(3), models.getText(4),
                            models.getText(5), models.getText(6),
                            models.isNull(7) ? std::nullopt : std::optional<std::string>(models.getText(7))});
    }
    Statement regions(c, "SELECT id, idx, region, basis, dimension, components, gate_threshold, gate_mean, gate_std, "
                         "neutral_mean, basis_b, back_m, gram FROM model_regions WHERE model_id = ?1 ORDER BY idx");
    Statement entries(c, "SELECT idx, name, muscles, phi, levels, norms FROM model_entries WHERE region_id = ?1 "
                         "ORDER BY idx");
    Statement blob(c, "INSERT INTO model_blobs (model_id, name, data) VALUES (?1, ?2, ?3)");
    Statement update(c, "UPDATE models SET document = ?1 WHERE id = ?2");
    for (const Row& row : rows) {
        const long long id = row.id;
        const std::string who = c.name() + ": model \"" + row.name + "\" (upgrading to schema version 5)";
        const auto put = [&](const std::string& name, const std::vector<std::uint8_t>& bytes) {
            blob.reset();
            blob.bind(1, id).bind(2, name).bindBlob(3, bytes).run();
            return name;
        };
        try {
            json doc = {{"basis", row.basis},
                        {"template", json::parse(row.templateJson)},
                        {"proposed_template", row.proposedJson ? json::parse(*row.proposedJson) : json()},
                        {"normalisation", json::parse(row.normalisationJson)},
                        {"training", json::parse(row.trainingJson)},
                        {"report", json::parse(row.reportJson)}};
            json& norm = doc["normalisation"];
            if (norm.is_object() && norm.contains("neutral_reference_png")) {
                norm["neutral_reference"] =
                    put("neutral_reference.png", decodeBase64(norm.at("neutral_reference_png").get<std::string>()));
                norm.erase("neutral_reference_png");
            }
            // Entries named their muscles by template index; the document names them.
            const json& muscleList = doc["template"].at("muscles");
            json rs = json::array();
            regions.reset();
            regions.bind(1, id);
            while (regions.step()) {
                const std::string rbase = "regions/" + std::to_string(regions.getInt(1)) + "/";
                json es = json::array();
                entries.reset();
                entries.bind(1, regions.getInt(0));
                while (entries.step()) {
                    const std::string ebase = rbase + "entries/" + std::to_string(entries.getInt(0)) + "/";
                    json names = json::array();
                    for (const int m : json::parse(entries.getText(2)).get<std::vector<int>>())
                        names.push_back(muscleList.at(static_cast<std::size_t>(m)).at("name"));
                    const std::vector<std::uint8_t> phi = entries.getBlob(3);
                    // The state count is the column count of Φ, in its MatrixBlob header (db/MatrixBlob.h).
                    if (phi.size() < 20)
                        throw Error("entry \"" + entries.getText(1) + "\": a damaged matrix");
                    const std::uint32_t states = std::uint32_t(phi[12]) | (std::uint32_t(phi[13]) << 8) |
                                                 (std::uint32_t(phi[14]) << 16) | (std::uint32_t(phi[15]) << 24);
                    es.push_back({{"name", entries.getText(1)},
                                  {"muscles", names},
                                  {"states", states},
                                  {"phi", put(ebase + "phi.camx", phi)},
                                  {"levels", put(ebase + "levels.camx", entries.getBlob(4))},
                                  {"norms", entries.isNull(5) ? json() : json(put(ebase + "norms.camx", entries.getBlob(5)))}});
                }
                rs.push_back({{"name", regions.getText(2)},
                              {"basis", regions.getText(3)},
                              {"dimension", regions.getInt(4)},
                              {"components", regions.getInt(5)},
                              {"gate",
                               {{"threshold", regions.getDouble(6)},
                                {"neutral_mean", regions.getDouble(7)},
                                {"neutral_std", regions.getDouble(8)}}},
                              {"matrices",
                               {{"neutral_mean", put(rbase + "neutral_mean.camx", regions.getBlob(9))},
                                {"B", put(rbase + "B.camx", regions.getBlob(10))},
                                {"M", put(rbase + "M.camx", regions.getBlob(11))},
                                {"gram", put(rbase + "gram.camx", regions.getBlob(12))}}},
                              {"entries", es}});
            }
            doc["regions"] = rs;
            update.reset();
            update.bind(1, doc.dump()).bind(2, id).run();
        } catch (const json::exception& e) {
            throw Error(who + ": damaged (" + e.what() + ")");
        } catch (const Error& e) {
            throw Error(who + ": damaged (" + e.what() + ")");
        }
    }
}

// Writes every character's document and blobs from the version-4 rows; muscles are named by the project's
// template, as the character codec names them.
void convertCharactersToDocuments(Connection& c)
{
    using nlohmann::json;
    std::vector<std::string> muscleNames;
    {
        Statement t(c, "SELECT json FROM templates WHERE id = 1");
        if (t.step())
            try {
                const json tpl = json::parse(t.getText(0)); // kept alive: the loop iterates inside it
                for (const json& m : tpl.at("muscles"))
                    muscleNames.push_back(m.at("name").get<std::string>());
            } catch (const json::exception& e) {
                throw Error(c.name() + ": the face template is damaged (" + e.what() + ")");
            }
    }
    struct Row {
        long long id;
        std::string name;
        long long width, height, feather;
        std::vector<std::uint8_t> neutral;
    };
    std::vector<Row> rows;
    {
        Statement s(c, "SELECT id, name, width, height, feather, neutral FROM characters ORDER BY id");
        while (s.step())
            rows.push_back({s.getInt(0), s.getText(1), s.getInt(2), s.getInt(3), s.getInt(4), s.getBlob(5)});
    }
    Statement regions(c, "SELECT id, name, x, y, w, h, mask, muscles, states FROM character_regions "
                         "WHERE character_id = ?1 ORDER BY idx");
    Statement samples(c, "SELECT muscle, state, image, source_kind, source_file, coalesce(source_clip, 0), "
                         "source_frame FROM state_samples WHERE region_id = ?1 ORDER BY muscle, state");
    Statement blob(c, "INSERT INTO character_blobs (character_id, name, data) VALUES (?1, ?2, ?3)");
    Statement update(c, "UPDATE characters SET document = ?1 WHERE id = ?2");
    for (const Row& row : rows) {
        const auto put = [&](const std::string& name, const std::vector<std::uint8_t>& bytes) {
            blob.reset();
            blob.bind(1, row.id).bind(2, name).bindBlob(3, bytes).run();
            return name;
        };
        try {
            json rs = json::array();
            regions.reset();
            regions.bind(1, row.id);
            while (regions.step()) {
                const std::string region = regions.getText(1);
                const auto muscles = json::parse(regions.getText(7)).get<std::vector<int>>();
                const auto states = json::parse(regions.getText(8)).get<std::vector<int>>();
                json ms = json::array();
                for (std::size_t i = 0; i < muscles.size(); ++i) {
                    const std::string muscle = muscleNames.at(static_cast<std::size_t>(muscles[i]));
                    json ss = json::array();
                    samples.reset();
                    samples.bind(1, regions.getInt(0));
                    while (samples.step()) {
                        if (samples.getInt(0) != muscles[i])
                            continue;
                        const long long state = samples.getInt(1);
                        const std::string kind = samples.getText(3);
                        json provenance = {{"kind", kind == "clip" || kind == "generated" ? kind : "file"}};
                        if (kind == "clip")
                            provenance.update({{"clip", samples.getInt(5)}, {"frame", samples.getInt(6)}});
                        else if (!samples.getText(4).empty())
                            provenance["file"] = samples.getText(4);
                        ss.push_back({{"state", state},
                                      {"image", put("states/" + region + "/" + muscle + "-" + std::to_string(state) + ".png",
                                                    samples.getBlob(2))},
                                      {"provenance", provenance}});
                    }
                    ms.push_back({{"muscle", muscle}, {"states", states.at(i)}, {"samples", ss}});
                }
                rs.push_back({{"name", region},
                              {"placement", {regions.getInt(2), regions.getInt(3), regions.getInt(4), regions.getInt(5)}},
                              {"mask", put("masks/" + region + ".png", regions.getBlob(6))},
                              {"muscles", ms}});
            }
            const json doc = {{"name", row.name},
                              {"canvas", {row.width, row.height}},
                              {"feather", row.feather},
                              {"neutral", put("neutral.png", row.neutral)},
                              {"regions", rs}};
            update.reset();
            update.bind(1, doc.dump()).bind(2, row.id).run();
        } catch (const std::exception& e) {
            throw Error(c.name() + ": character \"" + row.name + "\" (upgrading to schema version 5): damaged (" +
                        e.what() + ")");
        }
    }
}

void version5(Connection& c)
{
    runSql(c, kVersion5);
    // Their statements are finalised when they return: the tables they read can go.
    convertModelsToDocuments(c);
    convertCharactersToDocuments(c);
    runSql(c, kVersion5Drop);
}

// Version 6: the blob tables of version 5 become ordinary rowid tables with UNIQUE (owner, name) (issue 17). A
// WITHOUT ROWID table is one b-tree keyed by its primary key whose cells, interior ones included, carry the whole
// row, so a blob of a few KB is mostly overflow pages that lookups, listings and page splits go through; SQLite
// advises WITHOUT ROWID only for rows under about 1/20 of a page (https://sqlite.org/withoutrowid.html, "When To
// Use WITHOUT ROWID"). The rows move unchanged. The measured effect is in docs/project-format.md.
constexpr const char* kVersion6 = R"sql(
CREATE TABLE model_blobs_v6 (
  model_id INTEGER NOT NULL REFERENCES models(id) ON DELETE CASCADE, name TEXT NOT NULL, data BLOB NOT NULL,
  UNIQUE (model_id, name));
INSERT INTO model_blobs_v6 (model_id, name, data) SELECT model_id, name, data FROM model_blobs ORDER BY model_id, name;
DROP TABLE model_blobs;
ALTER TABLE model_blobs_v6 RENAME TO model_blobs;
CREATE TABLE character_blobs_v6 (
  character_id INTEGER NOT NULL REFERENCES characters(id) ON DELETE CASCADE, name TEXT NOT NULL,
  data BLOB NOT NULL, UNIQUE (character_id, name));
INSERT INTO character_blobs_v6 (character_id, name, data)
  SELECT character_id, name, data FROM character_blobs ORDER BY character_id, name;
DROP TABLE character_blobs;
ALTER TABLE character_blobs_v6 RENAME TO character_blobs;
)sql";

// Version 7: a character may carry mouth shapes (issue 25): the drawings the voice shows, `"mouth"` in
// `characters.document` and the blobs `mouth/mask.png`, `mouth/A.png` … `mouth/X.png` in `character_blobs`. No
// table changes and no row is rewritten (a character without mouth shapes has the same document as before); the
// version exists so that an older build refuses the file instead of opening it: it would read a character without
// its mouth and, on the next edit of that character, delete the blobs its document no longer names.
void version7(Connection&) {}

// Version 8: a take may carry its sound and its mouth cues (issue 25, db/TakeAudio.h). The sound is a list of
// chunks, each a whole FLAC stream at the take's rate with where its first sample sits on the take's clock
// (`start`, seconds), its sample count and a CRC-32 of `data`: a recording appends one with each batch of frames,
// so a take killed mid-recording keeps its sound up to the last flush. A rowid table, as the blob tables of
// version 6: a chunk is KBs. The cues are Rhubarb's (start, end, shape letter), replaced as a whole.
constexpr const char* kVersion8 = R"sql(
CREATE TABLE take_audio (
  take_id INTEGER NOT NULL REFERENCES takes(id) ON DELETE CASCADE, chunk INTEGER NOT NULL CHECK (chunk >= 0),
  start REAL NOT NULL, sample_rate INTEGER NOT NULL CHECK (sample_rate > 0),
  samples INTEGER NOT NULL CHECK (samples > 0), codec TEXT NOT NULL, crc32 INTEGER NOT NULL, data BLOB NOT NULL,
  UNIQUE (take_id, chunk));
CREATE TABLE take_cues (
  take_id INTEGER NOT NULL REFERENCES takes(id) ON DELETE CASCADE, idx INTEGER NOT NULL, start REAL NOT NULL,
  end REAL NOT NULL, shape TEXT NOT NULL CHECK (shape IN ('A', 'B', 'C', 'D', 'E', 'F', 'G', 'H', 'X')),
  PRIMARY KEY (take_id, idx)) WITHOUT ROWID;
)sql";

using Migration = void (*)(Connection&);

// Migration N takes a file from version N-1 to N. Append only: a released version is never edited (the
// fixtures of tests/data/schema/ and test_db's migration tests hold every version to that).
const std::array<Migration, 8> kMigrations = {
    [](Connection& c) { runSql(c, kVersion1); },
    version2,
    [](Connection& c) { runSql(c, kVersion3); },
    [](Connection& c) { runSql(c, kVersion4); },
    version5,
    [](Connection& c) { runSql(c, kVersion6); },
    version7,
    [](Connection& c) { runSql(c, kVersion8); },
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
