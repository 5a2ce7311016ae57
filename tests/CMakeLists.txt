# Helpers shared by every test: temporary folders, generated photographs, child processes.
add_library(recto_testsupport STATIC support/test_support.cpp)
target_include_directories(recto_testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(recto_testsupport PUBLIC recto::core GTest::gtest PRIVATE OpenImageIO::OpenImageIO)
recto_target_defaults(recto_testsupport)

add_subdirectory(core)
add_subdirectory(capture)
add_subdirectory(db)
add_subdirectory(cli)
if(RECTO_BUILD_GUI)
  add_subdirectory(ui)
endif()
