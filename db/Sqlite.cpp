#include "db/Sqlite.h"

#include "core/Error.h"

#include <sqlite3.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>
#include <thread>

namespace coart::db {

namespace {

// Plain words for the result codes a user can meet; SQLite's own message follows in parentheses.
std::string describe(int rc)
{
    switch (rc & 0xff) {
    case SQLITE_FULL: return "the disk is full or the project reached its size limit";
    case SQLITE_CORRUPT: return "the project file is corrupt";
    case SQLITE_NOTADB: return "not a CoArt project (not an SQLite database)";
    case SQLITE_BUSY:
    case SQLITE_LOCKED: return "the project is locked by another program";
    case SQLITE_READONLY: return "the project is read-only";
    case SQLITE_CANTOPEN: return "cannot open the file";
    case SQLITE_IOERR: return "input/output error";
    case SQLITE_CONSTRAINT: return "the change conflicts with the project's contents";
    case SQLITE_TOOBIG: return "a value is too large";
    default: return sqlite3_errstr(rc);
    }
}

// The folder of `path` cannot be written and no -wal file lies beside it.
bool readOnlyWithoutSharedMemory(const std::filesystem::path& path)
{
    const std::filesystem::path folder = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    std::error_code ec;
    return ::access(folder.c_str(), W_OK) != 0 && !std::filesystem::exists(path.string() + "-wal", ec);
}

// `path` for an SQLite URI: '%', '?' and '#' percent-encoded (https://sqlite.org/uri.html).
std::string uriPath(const std::string& path)
{
    std::string out;
    for (const char c : path) {
        if (c == '%' || c == '?' || c == '#') {
            static constexpr char kHex[] = "0123456789ABCDEF";
            out += '%';
            out += kHex[static_cast<unsigned char>(c) >> 4];
            out += kHex[static_cast<unsigned char>(c) & 0xF];
        } else {
            out += c;
        }
    }
    return out;
}

} // namespace

// How long a thread waits for another thread's use of the connection, and SQLite for another process's lock.
constexpr std::chrono::milliseconds kBusyTimeout{5000};

Connection::Connection(const std::filesystem::path& path, Mode mode) : path_(path), mode_(mode) { open(); }

void Connection::open()
{
    // Serialized (FULLMUTEX): the calls on a statement alone (bind, column) are safe beside another thread's step;
    // everything that touches the connection also holds mutex_ (Connection::lock).
    int flags = SQLITE_OPEN_FULLMUTEX;
    switch (mode_) {
    case Mode::ReadWrite: flags |= SQLITE_OPEN_READWRITE; break;
    case Mode::ReadWriteCreate: flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE; break;
    case Mode::ReadOnly: flags |= SQLITE_OPEN_READONLY; break;
    case Mode::Memory: flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_MEMORY; break;
    }
    std::string target = mode_ == Mode::Memory ? std::string(":memory:") : path_.string();
    if (mode_ == Mode::ReadOnly && readOnlyWithoutSharedMemory(path_)) {
        // A WAL database opened read-only needs its -shm file, which SQLite cannot create in a folder it may not
        // write (a read-only mount, another user's folder): "unable to open database file". With no -wal beside
        // it no writer has the file open (a writer keeps its -wal until it closes), so it is opened immutable.
        flags |= SQLITE_OPEN_URI;
        target = "file:" + uriPath(target) + "?mode=ro&immutable=1";
        takesLocks_ = false;
    }
    if (mode_ == Mode::Memory)
        takesLocks_ = false;
    const int rc = sqlite3_open_v2(target.c_str(), &db_, flags, nullptr);
    if (rc != SQLITE_OK) {
        const std::string why = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
        sqlite3_close(db_);
        db_ = nullptr;
        throw Error(name() + ": " + describe(rc) + " (" + why + ")");
    }
    sqlite3_extended_result_codes(db_, 1);
    // Files are passed between people: treat every one as hostile (https://sqlite.org/security.html).
    sqlite3_db_config(db_, SQLITE_DBCONFIG_DEFENSIVE, 1, nullptr);
    sqlite3_db_config(db_, SQLITE_DBCONFIG_TRUSTED_SCHEMA, 0, nullptr);
    sqlite3_db_config(db_, SQLITE_DBCONFIG_ENABLE_LOAD_EXTENSION, 0, nullptr);
    sqlite3_db_config(db_, SQLITE_DBCONFIG_ENABLE_TRIGGER, 0, nullptr); // the schema has none; a file's can't run
    sqlite3_db_config(db_, SQLITE_DBCONFIG_ENABLE_VIEW, 0, nullptr);
    // Bound what a hostile file can make us allocate (largest legitimate value: a clip's media, streamed).
    sqlite3_limit(db_, SQLITE_LIMIT_SQL_LENGTH, 100000);
    sqlite3_busy_timeout(db_, static_cast<int>(kBusyTimeout.count()));
}

Connection::Lock Connection::lock() const
{
    // Not try_lock_for: libstdc++ implements it with pthread_mutex_clocklock, which ThreadSanitizer does not
    // intercept (google/sanitizers#1620), so `make tsan` saw every unlock of this mutex as an unlock of an unlocked
    // mutex and none of the order it gives. A try_lock loop is what TSan sees, and what ships: waiting here is
    // rare (another thread's step), and polling at 0.2–2 ms costs nothing measurable.
    Lock l(mutex_, std::try_to_lock);
    if (!l.owns_lock()) {
        const auto deadline = std::chrono::steady_clock::now() + kBusyTimeout;
        std::chrono::microseconds pause{200};
        while (!l.try_lock()) {
            if (std::chrono::steady_clock::now() >= deadline)
                throw Error(name() + ": the project is busy with another step (waited " +
                            std::to_string(kBusyTimeout.count() / 1000) + " s): try again when it has finished");
            std::this_thread::sleep_for(pause);
            pause = std::min(pause * 2, std::chrono::microseconds{2000});
        }
    }
    checkOpen();
    return l;
}

Connection::Lock Connection::tryLock() const
{
    Lock l(mutex_, std::try_to_lock);
    if (l.owns_lock())
        checkOpen();
    return l;
}

void Connection::checkOpen() const
{
    if (!db_)
        throw Error(name() + ": the file could not be opened again (" + lost_ +
                    "); everything written before is in the file: close the project and open it again");
}

bool Connection::readFile(void* out, int bytes, long long offset) const
{
    const Lock l = lock();
    sqlite3_file* file = nullptr;
    if (sqlite3_file_control(db_, "main", SQLITE_FCNTL_FILE_POINTER, &file) != SQLITE_OK || !file || !file->pMethods)
        return false;
    // SQLITE_IOERR_SHORT_READ fills the rest with zeros: a short file reads as a short header, which the caller
    // judges by the file's size.
    const int rc = file->pMethods->xRead(file, out, bytes, offset);
    return rc == SQLITE_OK || rc == SQLITE_IOERR_SHORT_READ;
}

bool Connection::reopen()
{
    const Lock l = lock();
    // An in-memory database would come back empty.
    if (mode_ == Mode::Memory || sqlite3_next_stmt(db_, nullptr) != nullptr || sqlite3_get_autocommit(db_) == 0)
        return false;
    // Closing a handle that lost its locks would find no other user of the file, checkpoint the log into it and
    // delete the log: a write nobody asked for, beside another program that may be using that log. So no
    // checkpoint on this close. Not a "close if unused" (sqlite3_close_v2 would defer it): nothing is open.
    sqlite3_db_config(db_, SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 1, nullptr);
    sqlite3_close(db_);
    db_ = nullptr;
    try {
        open();
        for (const std::string& pragma : configuration_)
            Statement(*this, pragma).run();
    } catch (const Error& e) {
        // No handle, and every later use says why (checkOpen) instead of reaching a null handle. Nothing is lost:
        // the close wrote nothing, and what was committed is in the file and its log.
        lost_ = e.what();
        if (db_)
            sqlite3_close(db_);
        db_ = nullptr;
        throw;
    }
    return true;
}

void Connection::configure(const std::string& pragma)
{
    Statement(*this, pragma).run();
    configuration_.push_back(pragma);
}

Connection::~Connection() { sqlite3_close_v2(db_); }

void Connection::check(int rc, const std::string& doing) const
{
    if (rc != SQLITE_OK && rc != SQLITE_ROW && rc != SQLITE_DONE)
        fail(rc, doing);
}

void Connection::fail(int rc, const std::string& doing) const
{
    throw Error(name() + ": " + describe(rc) + " while " + doing + " (" + sqlite3_errmsg(db_) + ")");
}

void Connection::exec(const std::string& sql)
{
    const Lock l = lock();
    char* msg = nullptr;
    const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &msg);
    if (rc != SQLITE_OK) {
        const std::string why = msg ? msg : sqlite3_errstr(rc);
        sqlite3_free(msg);
        throw Error(name() + ": " + describe(rc) + " (" + why + ")");
    }
}

long long Connection::scalar(const std::string& sql)
{
    Statement s(*this, sql);
    return s.step() ? s.getInt(0) : 0;
}

long long Connection::lastInsertId() const { return sqlite3_last_insert_rowid(db_); }
int Connection::changes() const { return sqlite3_changes(db_); }

Statement::Statement(Connection& c, const std::string& sql) : c_(c), sql_(sql)
{
    const Connection::Lock l = c_.lock();
    c_.check(sqlite3_prepare_v3(c_.handle(), sql.c_str(), static_cast<int>(sql.size()), 0, &stmt_, nullptr),
             "preparing a query");
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

Statement& Statement::bind(int i, long long v)
{
    c_.check(sqlite3_bind_int64(stmt_, i, v), "binding a value");
    return *this;
}

Statement& Statement::bind(int i, double v)
{
    c_.check(sqlite3_bind_double(stmt_, i, v), "binding a value");
    return *this;
}

Statement& Statement::bind(int i, const std::string& v)
{
    c_.check(sqlite3_bind_text64(stmt_, i, v.data(), v.size(), SQLITE_TRANSIENT, SQLITE_UTF8), "binding a value");
    return *this;
}

Statement& Statement::bindBlob(int i, const void* data, std::size_t size)
{
    // A zero-length blob is still a blob (not NULL): sqlite3_bind_blob64 with a null pointer would bind NULL.
    static const char empty = 0;
    c_.check(sqlite3_bind_blob64(stmt_, i, size ? data : &empty, size, SQLITE_TRANSIENT), "binding a value");
    return *this;
}

Statement& Statement::bindZeroBlob(int i, long long size)
{
    c_.check(sqlite3_bind_zeroblob64(stmt_, i, static_cast<sqlite3_uint64>(size)), "reserving space for media");
    return *this;
}

Statement& Statement::bindNull(int i)
{
    c_.check(sqlite3_bind_null(stmt_, i), "binding a value");
    return *this;
}

bool Statement::step()
{
    const Connection::Lock l = c_.lock();
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW)
        return true;
    if (rc == SQLITE_DONE)
        return false;
    c_.fail(rc, "running \"" + sql_.substr(0, sql_.find_first_of("(\n")) + "\"");
}

void Statement::run()
{
    while (step()) {
    }
}

void Statement::reset()
{
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
}

bool Statement::isNull(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }
long long Statement::getInt(int col) const { return sqlite3_column_int64(stmt_, col); }
double Statement::getDouble(int col) const { return sqlite3_column_double(stmt_, col); }

std::string Statement::getText(int col) const
{
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, col));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col))) : std::string();
}

std::vector<std::uint8_t> Statement::getBlob(int col) const
{
    const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt_, col));
    const int n = sqlite3_column_bytes(stmt_, col);
    return p ? std::vector<std::uint8_t>(p, p + n) : std::vector<std::uint8_t>();
}

long long Statement::getBytes(int col) const { return sqlite3_column_bytes(stmt_, col); }

// The lock first: whether this is a nested change depends on this thread's transactions alone.
Transaction::Transaction(Connection& c) : c_(c), lock_(c.lock()), nested_(sqlite3_get_autocommit(c.handle()) == 0)
{
    c_.exec(nested_ ? "SAVEPOINT coart_change" : "BEGIN IMMEDIATE");
}

Transaction::~Transaction()
{
    if (!open_)
        return;
    if (nested_)
        sqlite3_exec(c_.handle(), "ROLLBACK TO coart_change; RELEASE coart_change", nullptr, nullptr, nullptr);
    else
        sqlite3_exec(c_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit()
{
    c_.exec(nested_ ? "RELEASE coart_change" : "COMMIT");
    open_ = false;
    lock_.unlock();
}

Blob::Blob(Connection& c, const char* table, const char* column, long long rowid, bool write) : c_(c)
{
    const Connection::Lock l = c_.lock();
    c_.check(sqlite3_blob_open(c_.handle(), "main", table, column, rowid, write ? 1 : 0, &blob_),
             std::string("opening ") + table + "." + column + " #" + std::to_string(rowid));
}

Blob::~Blob() { sqlite3_blob_close(blob_); }

long long Blob::size() const { return sqlite3_blob_bytes(blob_); }

void Blob::read(void* out, int bytes, long long offset)
{
    const Connection::Lock l = c_.lock();
    c_.check(sqlite3_blob_read(blob_, out, bytes, static_cast<int>(offset)), "reading media");
}

void Blob::write(const void* in, int bytes, long long offset)
{
    const Connection::Lock l = c_.lock();
    c_.check(sqlite3_blob_write(blob_, in, bytes, static_cast<int>(offset)), "writing media");
}

} // namespace coart::db
