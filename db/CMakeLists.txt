# The catalogue library: SQLite schema (migrations/*.sql, embedded at build time) and its API.
file(GLOB RECTO_MIGRATION_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/migrations/*.sql)
set(RECTO_MIGRATIONS_CPP ${CMAKE_CURRENT_BINARY_DIR}/migrations.cpp)
add_custom_command(
  OUTPUT ${RECTO_MIGRATIONS_CPP}
  COMMAND ${CMAKE_COMMAND} -DMIGRATIONS_DIR=${CMAKE_CURRENT_SOURCE_DIR}/migrations
          -DOUTPUT=${RECTO_MIGRATIONS_CPP} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake_embed_migrations.cmake
  DEPENDS ${RECTO_MIGRATION_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake_embed_migrations.cmake
  COMMENT "Embedding catalogue migrations")

recto_add_module(db
  SOURCES src/sqlite.cpp src/records.cpp src/catalogue.cpp src/catalogue_processing.cpp src/book_lock.cpp src/book.cpp
          src/master_import.cpp src/fsck.cpp ${RECTO_MIGRATIONS_CPP}
  PUBLIC_DEPS recto::core recto::capture
  PRIVATE_DEPS SQLite::SQLite3 nlohmann_json::nlohmann_json)
