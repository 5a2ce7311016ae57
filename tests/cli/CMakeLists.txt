recto_add_test(cli_commands_test SOURCES cli_commands_test.cpp DEPS recto::db nlohmann_json::nlohmann_json LABELS cli)
