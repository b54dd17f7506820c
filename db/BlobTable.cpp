#include "db/BlobTable.h"

#include "core/Error.h"
#include "db/Sqlite.h"

namespace coart::db {

BlobTable::BlobTable(Connection& c, std::string table, std::string owner)
    : c_(c), table_(std::move(table)), owner_(std::move(owner))
{
}

BlobTable::~BlobTable() = default;

BlobSource BlobTable::source(long long id, const std::string& who)
{
    read_ = std::make_unique<Statement>(c_, "SELECT data FROM " + table_ + " WHERE " + owner_ + " = ?1 AND name = ?2");
    BlobSource s;
    s.read = [this, id, who](const std::string& name, const std::string& what) {
        read_->reset();
        read_->bind(1, id).bind(2, name);
        if (!read_->step())
            throw Error(who + " " + what + ": \"" + name + "\" is missing");
        return read_->getBlob(0);
    };
    s.where = [who](const std::string& name, const std::string& what) { return who + " " + what + " (" + name + ")"; };
    return s;
}

void BlobTable::write(long long id, const std::vector<NamedBlob>& blobs)
{
    // An upsert, not INSERT OR REPLACE: with foreign keys on, OR REPLACE makes every statement keep a statement
    // journal of the pages it changes, which for blobs over 64 KiB spills to a temporary file (measured: ~1.9 MB
    // written to /var/tmp per BM_SaveModel; the version-4 store used plain INSERTs).
    Statement ins(c_, "INSERT INTO " + table_ + " (" + owner_ + ", name, data) VALUES (?1, ?2, ?3) ON CONFLICT (" +
                          owner_ + ", name) DO UPDATE SET data = excluded.data");
    for (const NamedBlob& b : blobs) {
        ins.reset();
        ins.bind(1, id).bind(2, b.name).bindBlob(3, b.bytes).run();
    }
}

void BlobTable::keepOnly(long long id, const std::set<std::string>& names)
{
    std::vector<std::string> stale;
    {
        Statement s(c_, "SELECT name FROM " + table_ + " WHERE " + owner_ + " = ?1");
        s.bind(1, id);
        while (s.step())
            if (!names.count(s.getText(0)))
                stale.push_back(s.getText(0));
    }
    Statement del(c_, "DELETE FROM " + table_ + " WHERE " + owner_ + " = ?1 AND name = ?2");
    for (const std::string& name : stale) {
        del.reset();
        del.bind(1, id).bind(2, name).run();
    }
}

} // namespace coart::db
