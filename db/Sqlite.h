#pragma once
// A small RAII layer over the SQLite C API: the only place that calls sqlite3_* directly (besides the backup in
// Project.cpp). Every failure becomes a coart::Error naming the project file and saying what went wrong, with
// the common SQLite result codes (full disk, corrupt file, not a database, busy) turned into plain words.
//
// Prepared statements only: values are always bound, never spliced into SQL text.
#include <cstdint>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;
struct sqlite3_blob;

namespace coart::db {

/// An open SQLite connection configured for untrusted files: defensive mode, untrusted schema, no extension
/// loading (the SQLite docs' "Defense against dark arts" list).
///
/// One thread at a time, by construction: the studio runs imports and training on a worker thread while the live
/// preview records on the GUI thread, over the same connection. Every use of the connection (a prepare, a step,
/// an exec) holds its recursive mutex, and a Transaction holds it from BEGIN to COMMIT or ROLLBACK, so another
/// thread's write can never be folded into this thread's transaction (nor rolled back with it): it waits until
/// the transaction ends. The handle is opened in SQLite's serialized mode as well, for the calls that touch only
/// a statement (bind, column) while another thread steps. A thread that would wait longer than the busy timeout
/// gets a coart::Error ("busy with another step") instead of a hang.
class Connection {
public:
    /// Memory: a new, empty in-memory database that names itself `path` in messages (a read-only look at an
    /// older project migrates a copy of it there: db/Project.h).
    enum class Mode { ReadWrite, ReadWriteCreate, ReadOnly, Memory };
    Connection(const std::filesystem::path& path, Mode mode);
    ~Connection();
    Connection(const Connection&) = delete;
    Connection& operator=(const Connection&) = delete;

    sqlite3* handle() const { return db_; }
    const std::filesystem::path& path() const { return path_; }

    /// The connection's thread lock (see the class comment). lock() waits up to the busy timeout, then throws;
    /// tryLock() never waits (the GUI thread's periodic checks and the take recorder use it).
    using Lock = std::unique_lock<std::recursive_mutex>;
    Lock lock() const;
    Lock tryLock() const;

    /// Reads `bytes` bytes at `offset` of the database file through SQLite's own file handle (the header checks):
    /// a second descriptor of the file, once closed, would cancel every POSIX lock SQLite holds on it.
    bool readFile(void* out, int bytes, long long offset) const;
    /// Closes and opens the connection again, configured as before. SQLite's locks are taken anew, so this is how a
    /// process whose locks were cancelled behind SQLite's back (db/FileLocks.h) gets them back. Refused (false)
    /// while a statement or a transaction is open on it. When the file cannot be opened again (coart::Error),
    /// the connection is left closed: every later use throws coart::Error saying so, never touching a null handle.
    bool reopen();
    /// False for a connection that takes no locks by design: an in-memory database, or a file opened immutable
    /// (read-only in a folder it may not write, with no writer: see the constructor).
    bool takesLocks() const { return takesLocks_; }
    /// The file name as error messages show it.
    std::string name() const { return path_.string(); }

    /// Runs SQL without parameters (schema statements, pragmas). Never used with values from outside.
    void exec(const std::string& sql);
    /// Runs a pragma that configures this connection (foreign keys, synchronous, query_only, a size limit) and
    /// runs it again after every reopen(), which would otherwise lose it.
    void configure(const std::string& pragma);
    /// The first column of the first row of a parameterless query as an integer (pragmas, counts).
    long long scalar(const std::string& sql);
    long long lastInsertId() const;
    int changes() const;

    /// Throws coart::Error for result code `rc` (a no-op for SQLITE_OK/ROW/DONE); `doing` says what failed.
    void check(int rc, const std::string& doing) const;
    [[noreturn]] void fail(int rc, const std::string& doing) const;

private:
    void open();
    /// Throws coart::Error once a failed reopen() left the connection closed.
    void checkOpen() const;

    std::filesystem::path path_;
    Mode mode_;
    std::vector<std::string> configuration_; ///< configure()'s pragmas, in order
    bool takesLocks_ = true;
    sqlite3* db_ = nullptr;
    std::string lost_; ///< why the last reopen() failed
    mutable std::recursive_mutex mutex_;
};

/// A prepared statement. Bind by 1-based index, step, read columns by 0-based index.
class Statement {
public:
    Statement(Connection& c, const std::string& sql);
    ~Statement();
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    Statement& bind(int i, long long v);
    Statement& bind(int i, int v) { return bind(i, static_cast<long long>(v)); }
    Statement& bind(int i, double v);
    Statement& bind(int i, const std::string& v);
    Statement& bind(int i, const char* v) { return bind(i, std::string(v)); }
    Statement& bindBlob(int i, const void* data, std::size_t size);
    Statement& bindBlob(int i, const std::vector<std::uint8_t>& data) { return bindBlob(i, data.data(), data.size()); }
    Statement& bindZeroBlob(int i, long long size);
    Statement& bindNull(int i);

    /// true while a row is available; false when the statement is done.
    bool step();
    /// Steps a statement that returns no rows.
    void run();
    void reset();

    bool isNull(int col) const;
    long long getInt(int col) const;
    double getDouble(int col) const;
    std::string getText(int col) const;
    std::vector<std::uint8_t> getBlob(int col) const;
    long long getBytes(int col) const;

private:
    Connection& c_;
    sqlite3_stmt* stmt_ = nullptr;
    std::string sql_;
};

/// Every row of a stepped statement, each read by `row(statement)`.
template <typename Row>
auto collect(Statement& s, Row row)
{
    std::vector<decltype(row(s))> out;
    while (s.step())
        out.push_back(row(s));
    return out;
}

/// The first row of a statement read by `row(statement)`, or nothing.
template <typename Row>
auto first(Statement& s, Row row) -> std::optional<decltype(row(s))>
{
    if (!s.step())
        return std::nullopt;
    return row(s);
}

/// One transaction = one user-visible change. Rolled back unless commit() is called (an exception unwinds it).
/// BEGIN IMMEDIATE takes the write lock up front, so a change never fails half-way on a busy database. Inside an
/// open transaction it becomes a savepoint, so a caller can group several store calls into one change.
class Transaction {
public:
    explicit Transaction(Connection& c);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    void commit();

private:
    Connection& c_;
    Connection::Lock lock_; ///< held from BEGIN to COMMIT/ROLLBACK: no other thread's statement runs inside it
    bool nested_;
    bool open_ = true;
};

/// Incremental blob I/O (sqlite3_blob_open) for large media: streams to and from a blob column in chunks so a
/// clip never has to be held twice in memory.
class Blob {
public:
    Blob(Connection& c, const char* table, const char* column, long long rowid, bool write);
    ~Blob();
    Blob(const Blob&) = delete;
    Blob& operator=(const Blob&) = delete;
    long long size() const;
    void read(void* out, int bytes, long long offset);
    void write(const void* in, int bytes, long long offset);

private:
    Connection& c_;
    sqlite3_blob* blob_ = nullptr;
};

} // namespace coart::db
