# Turns db/migrations/NNNN_*.sql into a C++ table compiled into recto_db, so the running
# binary always carries exactly the migrations of its source tree.
file(GLOB files "${MIGRATIONS_DIR}/*.sql")
list(SORT files)
set(body "")
foreach(f IN LISTS files)
  get_filename_component(name "${f}" NAME)
  string(REGEX MATCH "^[0-9]+" number "${name}")
  math(EXPR number "${number}")
  file(READ "${f}" sql)
  string(APPEND body "  {${number}, \"${name}\", R\"recto_sql(${sql})recto_sql\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp" "// Generated from db/migrations by cmake_embed_migrations.cmake; do not edit.\n#include \"migrations.h\"\n\nnamespace recto::db {\n\nconst std::vector<Migration>& migrations() {\n  static const std::vector<Migration> all = {\n${body}  };\n  return all;\n}\n\n}  // namespace recto::db\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
