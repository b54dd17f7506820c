#pragma once
// BlobTable — the named blobs of the stored documents (model_blobs, character_blobs: owner id, name, data), as
// the codecs hand them over and read them back (core/io/NamedBlobs.h). Shared by ModelStore and CharacterStore.
#include "core/io/NamedBlobs.h"

#include <memory>
#include <set>
#include <string>
#include <vector>

namespace coart::db {

class Connection;
class Statement;

class BlobTable {
public:
    /// `table` and `owner` (its owner-id column) are this program's constants, never input.
    BlobTable(Connection& c, std::string table, std::string owner);
    ~BlobTable();

    /// The blobs of `id` for a decoder; a missing one is an error beginning with `who`, each blob is named in
    /// errors as `who what (name)`. The source reads through this table object, which must outlive it.
    BlobSource source(long long id, const std::string& who);
    /// Inserts the blobs of `id`, replacing those of the same name.
    void write(long long id, const std::vector<NamedBlob>& blobs);
    /// Removes every blob of `id` whose name is not in `names`.
    void keepOnly(long long id, const std::set<std::string>& names);

private:
    Connection& c_;
    std::string table_, owner_;
    std::unique_ptr<Statement> read_;
};

} // namespace coart::db
