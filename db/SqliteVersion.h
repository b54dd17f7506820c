#pragma once
// The SQLite library the project file layer runs on (shown by `coart --version` and the studio's About box).
#include <string>

namespace coart::db {

std::string sqliteVersion();

} // namespace coart::db
