#include "db/Project.h"

#include "core/Error.h"
#include "core/Version.h"
#include "core/model/TemplateJson.h"
#include "db/Schema.h"
#include "db/Sqlite.h"

#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include <array>
#include <cstring>
#include <sstream>

#include <sys/stat.h>
#include <unistd.h>

namespace coart::db {

namespace fs = std::filesystem;

namespace {

std::uint32_t bigEndian(const unsigned char* p, int n)
{
    std::uint32_t v = 0;
    for (int i = 0; i < n; ++i)
        v = (v << 8) | p[i];
    return v;
}

long long fileSizeOr0(const fs::path& p)
{
    std::error_code ec;
    const auto n = fs::file_size(p, ec);
    return ec ? 0 : static_cast<long long>(n);
}

// A project must be a regular, non-empty file (stat only: no descriptor of it is opened here).
void checkFileBeforeOpen(const fs::path& path)
{
    const std::string name = path.string();
    std::error_code ec;
    if (!fs::exists(path, ec))
        throw Error(name + ": no such file");
    if (!fs::is_regular_file(path, ec))
        throw Error(name + ": not a regular file");
    if (fileSizeOr0(path) == 0)
        throw Error(name + ": the file is empty, not a CoArt project");
}

// Recognise the file by its content before SQLite reads it, so the common wrong inputs get precise messages
// (https://sqlite.org/fileformat2.html §1.3, the database header). The header is read through the connection's
// own file handle: this process may have the project open already (the studio), and closing a descriptor of our
// own would cancel the POSIX locks SQLite holds on the file (docs/project-format.md, "One descriptor").
void checkFileHeader(const Connection& c)
{
    const fs::path& path = c.path();
    const std::string name = path.string();
    const long long size = fileSizeOr0(path);
    std::array<unsigned char, 100> h{};
    if (!c.readFile(h.data(), static_cast<int>(std::min<long long>(size, 100)), 0))
        throw Error(name + ": cannot read the file");
    if (size < 16 || std::memcmp(h.data(), "SQLite format 3", 16) != 0)
        throw Error(name + ": not a CoArt project (the file is not an SQLite database)");
    if (size < 100)
        throw Error(name + ": the file is truncated (" + std::to_string(size) + " bytes, shorter than a database header)");
    long long pageSize = bigEndian(&h[16], 2);
    if (pageSize == 1)
        pageSize = 65536;
    if (pageSize < 512 || pageSize > 65536 || (pageSize & (pageSize - 1)) != 0)
        throw Error(name + ": the project file is corrupt (bad page size in the header)");
    // The in-header page count is valid when "version-valid-for" equals the change counter. A write-ahead log
    // beside the file may still hold pages a checkpoint was moving, so only judge a file without one.
    const std::uint32_t pages = bigEndian(&h[28], 4);
    const bool countValid = bigEndian(&h[24], 4) == bigEndian(&h[92], 4);
    if (countValid && fileSizeOr0(fs::path(name + "-wal")) == 0 && size < pages * pageSize)
        throw Error(name + ": the file is truncated (" + std::to_string(size) + " bytes, the header says " +
                    std::to_string(pages * pageSize) + ")");
}

std::string firstRow(Connection& c, const std::string& pragma)
{
    Statement s(c, pragma);
    return s.step() ? s.getText(0) : std::string();
}

// Copies every page of `from` into `to` with the SQLite backup API (consistent while `from` changes). `progress`
// (optional) sees the pages copied out of the total, naming `what`; when it returns false the copy stops.
void copyPages(const Connection& from, Connection& to, const StepProgress& progress, const std::string& what)
{
    sqlite3_backup* b = sqlite3_backup_init(to.handle(), "main", from.handle(), "main");
    if (!b)
        to.fail(sqlite3_errcode(to.handle()), "starting the copy of " + from.name());
    // Without a progress callback, one step copies everything; with one, a step per chunk of pages so the
    // caller sees it move and can stop it.
    const int chunk = progress ? 64 : -1;
    int rc = SQLITE_OK;
    try {
        do {
            // Each step under the source's thread lock; progress is reported outside it (the studio's progress
            // report waits for the GUI thread, which may itself be waiting for the connection).
            long long total = 0;
            {
                const Connection::Lock l = from.lock();
                rc = sqlite3_backup_step(b, chunk);
                total = sqlite3_backup_pagecount(b);
            }
            if (rc == SQLITE_OK || rc == SQLITE_DONE)
                reportStep(progress, total - sqlite3_backup_remaining(b), total, what);
        } while (rc == SQLITE_OK);
    } catch (...) {
        sqlite3_backup_finish(b);
        throw;
    }
    sqlite3_backup_finish(b);
    if (rc != SQLITE_DONE)
        to.fail(rc, "copying " + from.name());
}

} // namespace

Project::Project(std::unique_ptr<Connection> c, int olderFileVersion)
    : conn_(std::move(c)), olderFileVersion_(olderFileVersion)
{
    struct stat st {};
    if (olderFileVersion_ < 0 && ::stat(conn_->path().c_str(), &st) == 0) {
        device_ = static_cast<unsigned long long>(st.st_dev);
        inode_ = static_cast<unsigned long long>(st.st_ino);
    }
}
Project::Project(Project&&) noexcept = default;
Project& Project::operator=(Project&&) noexcept = default;
Project::~Project() = default;

Project Project::create(const fs::path& path, const FaceTemplate& faceTemplate)
{
    validateTemplate(faceTemplate);
    std::error_code ec;
    if (fs::exists(path, ec))
        throw Error(path.string() + ": already exists (a new project is never written over a file)");
    try {
        auto c = std::make_unique<Connection>(path, Connection::Mode::ReadWriteCreate);
        firstRow(*c, "PRAGMA journal_mode = WAL");
        c->configure("PRAGMA foreign_keys = ON");
        c->configure("PRAGMA synchronous = NORMAL");
        {
            Transaction t(*c);
            c->exec("PRAGMA application_id = " + std::to_string(kApplicationId));
            migrate(*c, 0);
            Statement meta(*c, "INSERT INTO meta (key, value) VALUES (?1, ?2)");
            meta.bind(1, "created_at").bind(2, firstRow(*c, "SELECT strftime('%Y-%m-%dT%H:%M:%SZ', 'now')")).run();
            meta.reset();
            meta.bind(1, "created_by")
                .bind(2, std::string("coart ") + kFullVersion + " (SQLite " + sqlite3_libversion() + ")")
                .run();
            Statement tpl(*c, "INSERT INTO templates (id, name, json) VALUES (1, ?1, ?2)");
            tpl.bind(1, faceTemplate.name).bind(2, writeTemplateJson(faceTemplate)).run();
            t.commit();
        }
        return Project(std::move(c));
    } catch (...) {
        // Leave nothing half-made behind.
        fs::remove(path, ec);
        fs::remove(path.string() + "-wal", ec);
        fs::remove(path.string() + "-shm", ec);
        throw;
    }
}

Project Project::open(const fs::path& path, Access access)
{
    checkFileBeforeOpen(path);
    // Read-only access to a file we could write goes through a read-write connection that refuses every write
    // (query_only): the last connection to close a WAL database removes its -wal and -shm files only when it can
    // write, so a truly read-only one (coart info, analyze, export …) would leave both beside the user's project.
    const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    const bool writable = ::access(path.c_str(), W_OK) == 0 && ::access(folder.c_str(), W_OK) == 0;
    const bool trulyReadOnly = access == Access::ReadOnly && !writable;
    auto c = std::make_unique<Connection>(path, trulyReadOnly ? Connection::Mode::ReadOnly : Connection::Mode::ReadWrite);
    checkFileHeader(*c);
    if (access == Access::ReadOnly && !trulyReadOnly)
        c->configure("PRAGMA query_only = ON");
    const std::string name = path.string();
    const long long appId = c->scalar("PRAGMA application_id");
    if (appId != kApplicationId) {
        std::ostringstream id;
        id << std::hex << appId;
        throw Error(name + ": an SQLite database but not a CoArt project (application id 0x" + id.str() + ")");
    }
    const int version = static_cast<int>(c->scalar("PRAGMA user_version"));
    if (version > currentSchemaVersion())
        throw Error(name + ": written by a newer CoArt Studio (project schema version " + std::to_string(version) +
                    "; this build reads up to " + std::to_string(currentSchemaVersion()) +
                    "): update CoArt Studio to open it");
    const std::string quick = firstRow(*c, "PRAGMA quick_check");
    if (quick != "ok")
        throw Error(name + ": the project file is corrupt (quick_check: " + quick + ")");
    c->configure("PRAGMA foreign_keys = ON");
    if (access == Access::ReadWrite) {
        firstRow(*c, "PRAGMA journal_mode = WAL");
        // WAL + NORMAL: a commit that returned survives a crash or kill of the program (the crash test checks
        // it); a power cut can lose the last commits but never corrupts the file. FULL costs an fsync per edit.
        c->configure("PRAGMA synchronous = NORMAL");
        if (version < currentSchemaVersion()) {
            Transaction t(*c);
            migrate(*c, version);
            t.commit();
        }
    } else if (version < currentSchemaVersion()) {
        // The user's file is never written by a read-only look (coart info, analyze, export …): its pages are
        // copied into memory and the copy is migrated, so every reader sees the current schema. It costs memory
        // the size of the file (clips included), until the file is opened read-write once and upgraded.
        auto copy = std::make_unique<Connection>(path, Connection::Mode::Memory);
        copyPages(*c, *copy, {}, name);
        c.reset();
        copy->exec("PRAGMA foreign_keys = ON");
        {
            Transaction t(*copy);
            migrate(*copy, version);
            t.commit();
        }
        copy->exec("PRAGMA query_only = ON");
        return Project(std::move(copy), version);
    }
    return Project(std::move(c));
}

const fs::path& Project::path() const { return conn_->path(); }

std::optional<LockHolders> Project::lockHolders() const
{
    if (olderFileVersion_ >= 0 || !conn_->takesLocks())
        return std::nullopt;
    return db::lockHolders(conn_->path());
}

bool Project::pathStillNamesTheFile() const
{
    if (inode_ == 0)
        return true;
    struct stat st {};
    return ::stat(conn_->path().c_str(), &st) == 0 && static_cast<unsigned long long>(st.st_dev) == device_ &&
           static_cast<unsigned long long>(st.st_ino) == inode_;
}

bool Project::fileIsWritable() const { return ::access(conn_->path().c_str(), W_OK) == 0; }

bool Project::reacquireLocks() { return olderFileVersion_ < 0 && pathStillNamesTheFile() && conn_->reopen(); }

long long Project::dataVersion() const { return conn_->scalar("PRAGMA data_version"); }

int Project::schemaVersion() const
{
    return olderFileVersion_ >= 0 ? olderFileVersion_ : static_cast<int>(conn_->scalar("PRAGMA user_version"));
}

FaceTemplate Project::faceTemplate() const { return characters().projectTemplate(); }

void Project::setFaceTemplate(const FaceTemplate& t)
{
    validateTemplate(t);
    Transaction tx(*conn_);
    Statement s(*conn_, "INSERT OR REPLACE INTO templates (id, name, json) VALUES (1, ?1, ?2)");
    s.bind(1, t.name).bind(2, writeTemplateJson(t)).run();
    tx.commit();
}

std::optional<std::string> Project::setting(const std::string& key) const
{
    Statement s(*conn_, "SELECT value FROM settings WHERE key = ?1");
    s.bind(1, key);
    if (!s.step())
        return std::nullopt;
    return s.getText(0);
}

void Project::setSetting(const std::string& key, const std::string& value)
{
    if (key.empty())
        throw Error(conn_->name() + ": a setting needs a name");
    Transaction tx(*conn_);
    Statement s(*conn_, "INSERT INTO settings (key, value) VALUES (?1, ?2) ON CONFLICT (key) DO UPDATE SET value = ?2");
    s.bind(1, key).bind(2, value).run();
    tx.commit();
}

void Project::removeSetting(const std::string& key)
{
    Transaction tx(*conn_);
    Statement(*conn_, "DELETE FROM settings WHERE key = ?1").bind(1, key).run();
    tx.commit();
}

std::map<std::string, std::string> Project::settings() const
{
    std::map<std::string, std::string> out;
    Statement s(*conn_, "SELECT key, value FROM settings ORDER BY key");
    while (s.step())
        out[s.getText(0)] = s.getText(1);
    return out;
}

const ActorStore Project::actors() const { return ActorStore(*conn_); }
const ClipStore Project::clips() const { return ClipStore(*conn_); }
const ModelStore Project::models() const { return ModelStore(*conn_); }
const CharacterStore Project::characters() const { return CharacterStore(*conn_); }
const TakeStore Project::takes() const { return TakeStore(*conn_); }
ActorStore Project::actors() { return ActorStore(*conn_); }
ClipStore Project::clips() { return ClipStore(*conn_); }
ModelStore Project::models() { return ModelStore(*conn_); }
CharacterStore Project::characters() { return CharacterStore(*conn_); }
TakeStore Project::takes() { return TakeStore(*conn_); }

void Project::saveCopy(const fs::path& dest, const StepProgress& progress) const
{
    std::error_code ec;
    if (fs::exists(dest, ec))
        throw Error(dest.string() + ": already exists (a copy is never written over a file)");
    try {
        Connection out(dest, Connection::Mode::ReadWriteCreate);
        copyPages(*conn_, out, progress, dest.string());
        // The copy is a project in its own right: same header (application id, version), WAL like the original.
        firstRow(out, "PRAGMA journal_mode = WAL");
    } catch (...) {
        fs::remove(dest, ec);
        fs::remove(dest.string() + "-wal", ec);
        fs::remove(dest.string() + "-shm", ec);
        throw;
    }
}

std::string Project::integrityCheck() const
{
    const std::string result = firstRow(*conn_, "PRAGMA integrity_check");
    if (result != "ok")
        return result;
    Statement fk(*conn_, "PRAGMA foreign_key_check");
    if (fk.step())
        return "a row of table " + fk.getText(0) + " refers to a missing row of " + fk.getText(2);
    return "ok";
}

ProjectInfo Project::info(bool checkIntegrity) const
{
    ProjectInfo i;
    Connection& c = *conn_;
    i.path = c.name();
    i.schemaVersion = schemaVersion();
    {
        Statement s(c, "SELECT name FROM templates WHERE id = 1");
        if (s.step())
            i.templateName = s.getText(0);
    }
    {
        Statement s(c, "SELECT key, value FROM meta WHERE key IN ('created_at', 'created_by')");
        while (s.step())
            (s.getText(0) == "created_at" ? i.createdAt : i.createdBy) = s.getText(1);
    }
    i.actors = c.scalar("SELECT count(*) FROM actors");
    i.sessions = c.scalar("SELECT count(*) FROM sessions");
    i.clips = c.scalar("SELECT count(*) FROM clips");
    i.models = c.scalar("SELECT count(*) FROM models");
    i.characters = c.scalar("SELECT count(*) FROM characters");
    i.takes = c.scalar("SELECT count(*) FROM takes");
    i.takeFrames = c.scalar("SELECT count(*) FROM take_frames");
    i.mediaBytes = c.scalar("SELECT coalesce(sum(media_bytes), 0) FROM clips");
    i.modelBytes = c.scalar("SELECT coalesce(sum(length(data)), 0) FROM model_blobs WHERE name LIKE '%.camx'");
    i.imageBytes = c.scalar("SELECT coalesce(sum(length(data)), 0) FROM character_blobs");
    i.pageSize = c.scalar("PRAGMA page_size");
    i.pageCount = c.scalar("PRAGMA page_count");
    i.freePages = c.scalar("PRAGMA freelist_count");
    i.fileBytes = fileSizeOr0(c.path()) + fileSizeOr0(fs::path(c.name() + "-wal"));
    i.integrity = checkIntegrity ? integrityCheck() : "not checked";
    return i;
}

void Project::setSizeLimit(long long bytes) const
{
    const long long pages = std::max<long long>(1, bytes / conn_->scalar("PRAGMA page_size"));
    conn_->configure("PRAGMA max_page_count = " + std::to_string(pages));
}

} // namespace coart::db
