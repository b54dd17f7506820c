#pragma once
// FileLocks — which processes hold POSIX advisory locks on a project file and its shared-memory index, as the
// kernel lists them (/proc/locks on Linux).
//
// Why: SQLite's locks are POSIX advisory locks, and a POSIX lock belongs to the process, not to the descriptor —
// closing *any* descriptor of the file in the process cancels all of them (SQLite's "How To Corrupt An SQLite
// Database File", §2.2). A file dialog that reads the project to find its icon does exactly that. Without its
// locks the studio is invisible to a second program on the same file, which may then checkpoint and delete the
// write-ahead log the studio is still writing into. The studio never opens the file itself (db::Connection reads
// the header through SQLite's handle; ui/NameOnlyIconProvider keeps the dialogs off it), and checks here that the
// locks are still there before each change and once a second (ProjectDocument), taking them back when lost.
#include <filesystem>
#include <optional>
#include <vector>

namespace coart::db {

struct LockHolders {
    /// This process holds a lock on the database file and one on its -shm: both are needed. Without the first,
    /// another program closing the file takes it exclusively and deletes the write-ahead log; without the
    /// second, it thinks itself the last user of the log's index. (A connection in WAL mode always holds both.)
    bool self = false;
    std::vector<int> others; ///< other processes that hold either (another studio, a running `coart` command)
};

/// The holders of locks on `project` and `project`-shm, or nothing where the kernel does not list them (no
/// /proc/locks: another system) or the file is gone.
std::optional<LockHolders> lockHolders(const std::filesystem::path& project);

} // namespace coart::db
