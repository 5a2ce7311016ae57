recto_add_test(quality_effective_dpi_test SOURCES effective_dpi_test.cpp DEPS recto::quality LABELS quality)
target_include_directories(quality_effective_dpi_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../reconstruct)
recto_add_test(quality_cli_test SOURCES quality_cli_test.cpp DEPS recto::quality nlohmann_json::nlohmann_json LABELS quality)
target_include_directories(quality_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../reconstruct)
target_compile_definitions(quality_cli_test PRIVATE RECTO_REVIEW_DIR="${CMAKE_BINARY_DIR}/review")
if(TARGET recto_synth)
  recto_add_test(quality_truth_test SOURCES quality_truth_test.cpp DEPS recto::quality nlohmann_json::nlohmann_json
                 LABELS quality TIMEOUT 600)
endif()
