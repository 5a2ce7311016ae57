recto_add_test(quality_effective_dpi_test SOURCES effective_dpi_test.cpp DEPS recto::quality LABELS quality)
target_include_directories(quality_effective_dpi_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../reconstruct)
