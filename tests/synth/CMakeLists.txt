recto_add_test(synth_truth_test SOURCES synth_truth_test.cpp
  DEPS recto::synth recto::capture OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json LABELS synth TIMEOUT 240)
recto_add_test(synth_damage_test SOURCES damage_test.cpp DEPS recto::synth LABELS synth)
recto_add_test(synth_cli_test SOURCES synth_cli_test.cpp DEPS recto::synth recto::capture LABELS synth TIMEOUT 240)
