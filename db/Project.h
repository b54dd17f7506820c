#pragma once
// Project — one open CoArt project file (*.coart): SQLite as an application file format. The file is the
// document; every change made through this API (and the stores it hands out) is one transaction, committed when
// the call returns, so nothing lives only in memory and a crash loses at most the change in flight.
//
// Files from other people are untrusted: open() checks that the bytes are an SQLite database, that it is a CoArt
// project (application id), that its schema is not newer than this build, and runs a quick check before anything
// is read; every error is a coart::Error naming the file and the problem.
#include "core/StepProgress.h"
#include "core/model/FaceTemplate.h"
#include "db/ActorStore.h"
#include "db/CharacterStore.h"
#include "db/ClipStore.h"
#include "db/FileLocks.h"
#include "db/ModelStore.h"
#include "db/TakeStore.h"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace coart::db {

class Connection;

/// What `coart info` shows.
struct ProjectInfo {
    std::string path;
    int schemaVersion = 0;
    std::string templateName;
    std::string createdAt, createdBy;
    long long actors = 0, sessions = 0, clips = 0, models = 0, characters = 0, takes = 0;
    long long fileBytes = 0;  ///< the file plus its write-ahead log
    long long mediaBytes = 0; ///< encoded clip media
    long long modelBytes = 0; ///< trained matrices
    long long imageBytes = 0; ///< character art (PNG)
    long long takeFrames = 0;
    long long pageSize = 0, pageCount = 0, freePages = 0;
    std::string integrity;    ///< "ok", or the first problem integrity_check found
};

class Project {
public:
    enum class Access { ReadWrite, ReadOnly };

    /// Creates a new project file with `faceTemplate` (validated); refuses to overwrite an existing file.
    static Project create(const std::filesystem::path& path, const FaceTemplate& faceTemplate = defaultTemplate());
    /// Opens and checks a project. An older schema is migrated forward: in the file (ReadWrite), or in an in-memory
    /// copy of it (ReadOnly: the file is never written; the copy costs memory the size of the file).
    static Project open(const std::filesystem::path& path, Access access = Access::ReadWrite);

    Project(Project&&) noexcept;
    Project& operator=(Project&&) noexcept;
    ~Project();

    const std::filesystem::path& path() const;
    /// The schema version of the file (a read-only look at an older file reads a migrated copy in memory; the
    /// file keeps its version until it is opened read-write).
    int schemaVersion() const;

    /// The project's face template (validated on read: the JSON in the file is untrusted).
    FaceTemplate faceTemplate() const;
    void setFaceTemplate(const FaceTemplate& t);

    std::optional<std::string> setting(const std::string& key) const;
    void setSetting(const std::string& key, const std::string& value);
    void removeSetting(const std::string& key);
    std::map<std::string, std::string> settings() const;

    // The stores. Through a const Project they are const too, so only their reading functions can be called:
    // the studio's views and dialogs get a const project (ui/ProjectDocument), and the compiler keeps them
    // from writing it except through the document's commands.
    const ActorStore actors() const;
    const ClipStore clips() const;
    const ModelStore models() const;
    const CharacterStore characters() const;
    const TakeStore takes() const;
    ActorStore actors();
    ClipStore clips();
    ModelStore models();
    CharacterStore characters();
    TakeStore takes();

    /// "Save a copy": a consistent snapshot of the project written to `dest` with the SQLite backup API
    /// (safe while the project is open and changing). Refuses to overwrite an existing file. `progress` (optional)
    /// sees the pages copied out of the total; when it returns false the copy stops with StepCancelled. A failed
    /// or cancelled copy leaves no file at `dest`.
    void saveCopy(const std::filesystem::path& dest, const StepProgress& progress = {}) const;

    /// Full `PRAGMA integrity_check` plus a foreign key check: "ok" or the first problem found.
    std::string integrityCheck() const;
    ProjectInfo info(bool checkIntegrity = true) const;

    /// Caps the file at about `bytes` (PRAGMA max_page_count) for this connection: a quota, and how the tests
    /// make a "full disk". A change that would exceed it fails with a clear error and is rolled back.
    /// Const: it sets this connection's quota and writes nothing to the file.
    void setSizeLimit(long long bytes) const;

    Connection& connection() const { return *conn_; }

    // --- the file beside other programs (the studio's watch: ui/ProjectDocument)
    /// Who holds SQLite's locks on the file (db/FileLocks.h); nothing for an in-memory copy or where unknown.
    std::optional<LockHolders> lockHolders() const;
    /// Takes SQLite's locks anew after they were cancelled behind its back (Connection::reopen): false while a
    /// statement or transaction is open, or for an in-memory copy.
    bool reacquireLocks();
    /// False once the project's path no longer names the file this connection has open (deleted, moved, or
    /// another file put in its place): the work is still in the open file (saveCopy() writes it out), but the
    /// locks must not be taken anew at that path.
    bool pathStillNamesTheFile() const;
    /// Whether this process may write the file by its permissions now (access(2)): false once someone made it
    /// read-only while it is open. SQLite would go on writing through the descriptor it opened before, so the
    /// studio asks this itself (ui/ProjectDocument). Always true for root, whom permissions do not stop.
    bool fileIsWritable() const;
    /// SQLite's PRAGMA data_version: changes when another connection (another program) commits to the file, not
    /// when this one does. Comparable only between two reads on the same connection (a reopen starts anew).
    long long dataVersion() const;

private:
    explicit Project(std::unique_ptr<Connection> c, int olderFileVersion = -1);
    std::unique_ptr<Connection> conn_;
    int olderFileVersion_ = -1; ///< >= 0: the file's version, older than the in-memory copy conn_ reads
    unsigned long long device_ = 0, inode_ = 0; ///< the file opened (stat after open; 0 for a copy in memory)

};

} // namespace coart::db
