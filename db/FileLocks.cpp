#include "db/FileLocks.h"

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace coart::db {

namespace {

struct FileId {
    unsigned major = 0, minor = 0;
    unsigned long long inode = 0;
};

std::optional<FileId> fileId(const std::filesystem::path& p)
{
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0)
        return std::nullopt;
    return FileId{::major(st.st_dev), ::minor(st.st_dev), static_cast<unsigned long long>(st.st_ino)};
}

// "MAJ:MIN:INODE" as /proc/locks writes it: device numbers in hex, the inode in decimal.
bool sameFile(const std::string& field, const FileId& id)
{
    unsigned major = 0, minor = 0;
    unsigned long long inode = 0;
    return std::sscanf(field.c_str(), "%x:%x:%llu", &major, &minor, &inode) == 3 && major == id.major &&
           minor == id.minor && inode == id.inode;
}

} // namespace

std::optional<LockHolders> lockHolders(const std::filesystem::path& project)
{
    const std::optional<FileId> db = fileId(project);
    if (!db)
        return std::nullopt;
    const std::optional<FileId> shm = fileId(project.string() + "-shm");
    // /proc/locks is read here, never the project: reading it opens no descriptor of the file.
    std::ifstream in("/proc/locks");
    if (!in)
        return std::nullopt;
    const int self = static_cast<int>(::getpid());
    LockHolders holders;
    bool onDatabase = false, onSharedMemory = false;
    std::string line;
    while (std::getline(in, line)) {
        // "1: POSIX  ADVISORY  READ 9424 fe:00:10953105 128 128"; a waiting lock is listed as "1: -> POSIX …".
        std::istringstream fields(line);
        std::string number, kind, mode, access, file;
        int pid = 0;
        if (!(fields >> number >> kind) || kind == "->" || kind != "POSIX")
            continue;
        if (!(fields >> mode >> access >> pid >> file))
            continue;
        const bool database = sameFile(file, *db);
        if (!database && !(shm && sameFile(file, *shm)))
            continue;
        if (pid == self)
            (database ? onDatabase : onSharedMemory) = true;
        else if (std::find(holders.others.begin(), holders.others.end(), pid) == holders.others.end())
            holders.others.push_back(pid);
    }
    holders.self = onDatabase && onSharedMemory;
    return holders;
}

} // namespace coart::db
