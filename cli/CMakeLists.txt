# recto-cli's commands, as a library so app/ stays a thin main and tests can link it.
recto_add_module(cli
  SOURCES src/cli.cpp src/args.cpp src/output.cpp src/book_commands.cpp src/folio_commands.cpp
          src/import_command.cpp src/fsck_command.cpp src/events_command.cpp src/quality_command.cpp src/texture_command.cpp src/seen_mesh.cpp
          src/reconstruct_command.cpp
  PUBLIC_DEPS recto::db recto::quality recto::jobs
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
# Command groups of modules that are built: src/<module>_command.cpp defines <module>Commands().
foreach(module param synth restore)
  if(TARGET recto_${module} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}_command.cpp)
    target_sources(recto_cli PRIVATE src/${module}_command.cpp)
    target_link_libraries(recto_cli PRIVATE recto::${module})
    string(TOUPPER ${module} upper)
    target_compile_definitions(recto_cli PRIVATE RECTO_CLI_HAS_${upper})
  endif()
endforeach()
