# coart::db — the project file (*.coart, SQLite). All the SQL of the project lives here; no Qt Widgets.
add_library(coart_db STATIC)
add_library(coart::db ALIAS coart_db)
target_link_libraries(coart_db PUBLIC coart::core PRIVATE SQLiteCpp SQLite::SQLite3)
coart_target_warnings(coart_db)
target_sources(coart_db PRIVATE
  SqliteVersion.h SqliteVersion.cpp)
