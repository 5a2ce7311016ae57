# recto-cli's commands, as a library so app/ stays a thin main and tests can link it.
recto_add_module(cli
  SOURCES src/cli.cpp src/args.cpp src/output.cpp src/book_commands.cpp src/folio_commands.cpp
          src/import_command.cpp src/fsck_command.cpp src/events_command.cpp
  PUBLIC_DEPS recto::db
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
