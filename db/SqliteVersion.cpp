#include "db/SqliteVersion.h"

#include <sqlite3.h>

namespace coart::db {

std::string sqliteVersion() { return sqlite3_libversion(); }

} // namespace coart::db
